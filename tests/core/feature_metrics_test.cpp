// FID, diversity and multimodality against values computed by hand.
#include "core/feature_metrics.h"

#include <catch2/catch.hpp>

using namespace reactgan;

TEST_CASE("Frechet distance: 0 for one set, the mean shift and the spread by hand",
          "[core][metrics]") {
  const FeatureSet a = {{0, 0}, {2, 0}, {0, 4}, {2, 4}};
  CHECK(frechet_distance(a, a) == Approx(0).margin(1e-9));
  // Shifted by (1, 1): only the means differ, |(1, 1)|^2 = 2.
  FeatureSet shifted = a;
  for (auto& v : shifted) v[0] += 1, v[1] += 1;
  CHECK(frechet_distance(a, shifted) == Approx(2.0));
  // 1-D: {0, 2} and {1, 3}: means 1 and 2 (shift 1), sample variances 2 and 2 (root 2):
  // 1 + 2 + 2 - 2 * 2 = 1.
  CHECK(frechet_distance({{0}, {2}}, {{1}, {3}}) == Approx(1.0));
  // Covariances diag(1, 4) and diag(4, 1), equal means: 5 + 5 - 2 (2 + 2) = 2.
  const FeatureSet wide = {{1, 0}, {-1, 0}, {0, 2}, {0, -2}};  // var x 2/3, var y 8/3
  const FeatureSet tall = {{2, 0}, {-2, 0}, {0, 1}, {0, -1}};  // var x 8/3, var y 2/3
  // By hand: traces 10/3 each, cross term 2 * (sqrt(16/9) + sqrt(16/9)) = 16/3: 20/3 - 16/3.
  CHECK(frechet_distance(wide, tall) == Approx(4.0 / 3.0));
  // Fewer samples than features (a singular covariance) still gives a number, 0 for equal sets.
  const FeatureSet thin = {{1, 2, 3, 4}, {4, 3, 2, 1}};
  CHECK(frechet_distance(thin, thin) == Approx(0).margin(1e-6));
  CHECK_THROWS(frechet_distance({{1}}, {{1}, {2}}));
}

TEST_CASE("diversity and multimodality are mean pairwise distances", "[core][metrics]") {
  // Three points on a line at 0, 3 and 4: pairs 3, 4 and 1, mean 8/3.
  CHECK(mean_pairwise_distance({{0}, {3}, {4}}) == Approx(8.0 / 3.0));
  CHECK(mean_pairwise_distance({{0, 0}, {3, 4}}) == Approx(5.0));
  CHECK(mean_pairwise_distance({{1, 1}}) == 0.0);
  // Per input: {0, 2} (2) and {1, 1, 1} (0); the single-sample input does not count.
  CHECK(multimodality({{{0}, {2}}, {{1}, {1}, {1}}, {{5}}}) == Approx(1.0));
  CHECK(multimodality({{{5}}, {{6}}}) == 0.0);  // a deterministic model: one sample each
}

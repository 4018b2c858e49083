// The fused recurrences' small products equal a double-precision reference at the shapes
// they run (a few rows against packed weights), with panel tails, strided rows, each way
// C may start, and both the AVX-512 kernel and the portable fallback.
#include "model/runtime/small_gemm.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

using namespace reactgan::fused;

namespace {

struct Shape {
  int64_t m, k, n;
};

std::vector<float> random_values(size_t count, std::mt19937& rng) {
  std::normal_distribution<float> normal;
  std::vector<float> values(count);
  for (float& v : values) v = normal(rng);
  return values;
}

void check_product(const Shape& s, Start start, bool transposed, GemmPath path) {
  std::mt19937 rng(static_cast<unsigned>(s.m * 7919 + s.k * 31 + s.n));
  const int64_t lda = s.k + 3, ldc = s.n + 5;  // rows with gaps between them
  const std::vector<float> a = random_values(static_cast<size_t>(s.m * lda), rng);
  const std::vector<float> b = random_values(static_cast<size_t>(s.k * s.n), rng);
  const std::vector<float> bias = random_values(static_cast<size_t>(s.n), rng);
  const std::vector<float> before = random_values(static_cast<size_t>(s.m * ldc), rng);
  // B[k, n] stored row-major, or as its transpose [N, K] packed with swapped strides.
  std::vector<float> stored(b.size());
  for (int64_t k = 0; k < s.k; ++k)
    for (int64_t n = 0; n < s.n; ++n)
      stored[static_cast<size_t>(transposed ? n * s.k + k : k * s.n + n)] =
          b[static_cast<size_t>(k * s.n + n)];
  const PackedMatrix packed = transposed ? PackedMatrix(stored.data(), s.k, s.n, 1, s.k)
                                         : PackedMatrix(stored.data(), s.k, s.n, s.n, 1);
  std::vector<float> c = before;
  small_gemm(a.data(), lda, s.m, packed, c.data(), ldc, start, bias.data(), path);

  double worst = 0;
  for (int64_t i = 0; i < s.m; ++i)
    for (int64_t n = 0; n < s.n; ++n) {
      const size_t at = static_cast<size_t>(i * ldc + n);
      double expected = start == Start::accumulate ? before[at]
                        : start == Start::bias     ? bias[static_cast<size_t>(n)]
                                                   : 0.0;
      double magnitude = std::abs(expected) + 1;
      for (int64_t k = 0; k < s.k; ++k) {
        const double product = double(a[static_cast<size_t>(i * lda + k)]) *
                               double(b[static_cast<size_t>(k * s.n + n)]);
        expected += product, magnitude += std::abs(product);
      }
      worst = std::max(worst, std::abs(c[at] - expected) / magnitude);
    }
  CHECK(worst < 1e-6);
  // The gaps between C's rows are never written.
  for (int64_t i = 0; i < s.m; ++i)
    for (int64_t n = s.n; n < ldc; ++n) {
      const size_t at = static_cast<size_t>(i * ldc + n);
      REQUIRE(c[at] == before[at]);
    }
}

}  // namespace

TEST_CASE("small products equal a double-precision reference at the recurrences' shapes",
          "[model][fused]") {
  const Shape shapes[] = {{32, 445, 800}, {16, 800, 445}, {32, 200, 200}, {32, 200, 45},
                          {7, 45, 200},   {1, 1, 1},      {5, 40, 160},   {6, 17, 65},
                          {13, 3, 15},    {2, 64, 64},    {3, 9, 16},     {4, 160, 40}};
  for (const GemmPath path : {GemmPath::fastest, GemmPath::portable})
    for (const Shape& shape : shapes)
      for (const Start start : {Start::zero, Start::accumulate, Start::bias})
        for (const bool transposed : {false, true}) {
          INFO("M " << shape.m << " K " << shape.k << " N " << shape.n << ", start "
                    << static_cast<int>(start) << (transposed ? ", transposed" : "")
                    << (path == GemmPath::portable ? ", portable" : ", fastest"));
          check_product(shape, start, transposed, path);
        }
}

TEST_CASE("a product with no rows writes nothing", "[model][fused]") {
  const std::vector<float> b(12, 1.0f);
  const PackedMatrix packed(b.data(), 3, 4, 4, 1);
  std::vector<float> c(4, 5.0f);
  small_gemm(nullptr, 3, 0, packed, c.data(), 4, Start::zero);
  CHECK(c == std::vector<float>(4, 5.0f));
}

#include "core/metrics.h"

#include <catch2/catch.hpp>

using namespace reactgan;

TEST_CASE("AFD and MPJPE match values computed by hand", "[core][metrics]") {
  Motion truth(2, 2, 15.0f);
  for (size_t i = 0; i < truth.positions.size(); ++i) truth.positions[i] = 0.1f * i;
  Motion predicted = truth;
  predicted.at(0, 0).x() += 0.1f;  // frame 0: squared distances 0.01 and 0, mean 0.005
  predicted.at(1, 1).y() += 0.2f;  // frame 1: 0 and 0.04, mean 0.02
  CHECK(average_frame_distance(predicted, truth) == Approx(0.0125).epsilon(1e-5));
  // Joint distances 0.1, 0, 0, 0.2 m over 4 joint-frames: 0.075 m.
  CHECK(mpjpe_cm(predicted, truth) == Approx(7.5).epsilon(1e-5));
}

TEST_CASE("a perfect prediction has AFD and MPJPE 0", "[core][metrics]") {
  Motion truth(5, 15, 15.0f);
  for (size_t i = 0; i < truth.positions.size(); ++i) truth.positions[i] = std::sin(0.3f * i);
  CHECK(average_frame_distance(truth, truth) == 0.0);
  CHECK(mpjpe_cm(truth, truth) == 0.0);
}

TEST_CASE("metrics refuse motions of different shape", "[core][metrics]") {
  CHECK_THROWS(average_frame_distance(Motion(3, 15, 15), Motion(4, 15, 15)));
  CHECK_THROWS(mpjpe_cm(Motion(3, 15, 15), Motion(3, 14, 15)));
}

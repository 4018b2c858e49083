// Resampling a motion to another frame rate (a model sees A at the rate it was trained at).
#include <catch2/catch.hpp>

#include "core/motion.h"

using namespace reactgan;

TEST_CASE("resampling interpolates linearly in time and round-trips", "[core][motion]") {
  Motion motion(16, 2, 15.0f);  // one second at 15 fps, joints moving at 1.5 and -0.3 m/s
  for (int f = 0; f < motion.frames; ++f) {
    motion.at(f, 0) = Eigen::Vector3f(1.5f * f / 15.0f, 1.0f, 0.0f);
    motion.at(f, 1) = Eigen::Vector3f(0.0f, 1.2f, -0.3f * f / 15.0f);
  }
  const Motion faster = resample_motion(motion, 30.0f);
  CHECK(faster.frames == 31);  // the same second
  CHECK(faster.fps == 30.0f);
  for (int f = 0; f < faster.frames; ++f) {
    CHECK(faster.at(f, 0).x() == Approx(1.5f * f / 30.0f).margin(1e-6));
    CHECK(faster.at(f, 1).z() == Approx(-0.3f * f / 30.0f).margin(1e-6));
  }
  const Motion back = resample_motion(faster, 15.0f, motion.frames);
  for (size_t i = 0; i < motion.positions.size(); ++i)
    CHECK(back.positions[i] == Approx(motion.positions[i]).margin(1e-6));
  // Past the end the last frame is held.
  const Motion longer = resample_motion(motion, 15.0f, 20);
  CHECK(longer.at(19, 0).x() == Approx(motion.at(15, 0).x()));
  CHECK_THROWS(resample_motion(Motion(), 15.0f));
}

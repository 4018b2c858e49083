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

TEST_CASE("a time in frames is rounded at the rate, and never none", "[core][motion]") {
  CHECK(frames_in(4.0f / 15.0f, 15.0f) == 4);  // SBU's start ease: 267 ms
  CHECK(frames_in(4.0f / 15.0f, 60.0f) == 16);
  CHECK(frames_in(0.8f, 30.0f) == 24);  // the settle wait of a model trained at 30 fps
  CHECK(frames_in(0.6f, 24.0f) == 14);  // 14.4 rounds down
  CHECK(frames_in(0.6f, 27.5f) == 17);  // 16.5 rounds up
  CHECK(frames_in(0.01f, 15.0f) == 1);  // a wait shorter than a frame still lasts one
}

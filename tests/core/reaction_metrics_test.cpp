#include <catch2/catch.hpp>
#include <cmath>

#include "core/reaction_metrics.h"

using namespace reactgan;

namespace {

// A 15-joint figure whose joints all stand at x = joint index, then move by move(f) in x.
Motion moving(int frames, float fps, float (*move)(int)) {
  Motion m(frames, 15, fps);
  for (int f = 0; f < frames; ++f)
    for (int j = 0; j < 15; ++j) m.at(f, j) = Eigen::Vector3f(j + move(f), 1.0f, 0.0f);
  return m;
}

std::vector<float> attention_of(int frames, int (*attended)(int t, int frames)) {
  std::vector<float> weights(static_cast<size_t>(frames) * frames, 0.0f);
  for (int t = 0; t < frames; ++t)
    weights[static_cast<size_t>(t) * frames + attended(t, frames)] = 1;
  return weights;
}

}  // namespace

TEST_CASE("a B that stands still has no movement, speed or onset", "[core][reaction]") {
  const ReactionMeasures still = measure_reaction(moving(20, 15.0f, [](int) { return 0.0f; }));
  CHECK(still.movement_cm == 0.0);
  CHECK(still.peak_speed == 0.0);
  CHECK(still.onset_frame == 0.0);
}

TEST_CASE("movement, peak speed and onset of a step back", "[core][reaction]") {
  // Still for 5 frames, then 0.1 m a frame for 10 frames (1.5 m/s at 15 fps), then still.
  const Motion step = moving(30, 15.0f, [](int f) { return 0.1f * std::clamp(f - 5, 0, 10); });
  const ReactionMeasures r = measure_reaction(step);
  // Mean displacement over 30 frames: (0.1 + ... + 0.9 + 1.0 * 15) / 30 m.
  CHECK(r.movement_cm == Approx(100.0 * (4.5 + 15.0) / 30.0).epsilon(1e-4));
  CHECK(r.peak_speed == Approx(1.5).epsilon(1e-3));  // the smoothing keeps a constant speed
  CHECK(r.onset_frame == 10);                        // 0.5 m, half the peak, at frame 10
}

TEST_CASE("Kinect-like jitter barely counts as speed", "[core][reaction]") {
  // +-1 cm every other frame: 0.3 m/s raw at 15 fps.
  const Motion jitter = moving(30, 15.0f, [](int f) { return f % 2 ? 0.01f : -0.01f; });
  CHECK(measure_reaction(jitter).peak_speed < 0.1);
}

TEST_CASE("attention alignment: 1 along time, -1 against it, 0 when flat", "[core][reaction]") {
  CHECK(attention_alignment(attention_of(12, [](int t, int) { return t; }), 12) == Approx(1.0));
  CHECK(attention_alignment(attention_of(12, [](int t, int n) { return n - 1 - t; }), 12) ==
        Approx(-1.0));
  CHECK(attention_alignment(attention_of(12, [](int, int) { return 9; }), 12) == 0.0);
  // Two frames behind A, stopping at A's last frame: still in order.
  CHECK(attention_alignment(attention_of(12, [](int t, int) { return std::max(0, t - 2); }), 12) >
        0.95);
}

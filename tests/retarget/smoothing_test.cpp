// Temporal smoothing before IK: keeps motion, removes jitter, off means exact.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "retarget/smoothing.h"

using namespace reactgan;

namespace {
// One joint moving on a parabola (a thrown punch decelerating), plus optional noise.
Motion parabola(int frames, float noise, uint32_t seed = 1) {
  Motion motion(frames, 1, 15.0f);
  std::mt19937 random(seed);
  std::normal_distribution<float> jitter(0.0f, noise > 0 ? noise : 1.0f);
  for (int t = 0; t < frames; ++t) {
    const float s = t / 15.0f;
    motion.at(t, 0) = Eigen::Vector3f(1.2f * s - 0.9f * s * s, 1.0f + 0.1f * s, 0.3f);
    if (noise > 0)
      motion.at(t, 0) += Eigen::Vector3f(jitter(random), jitter(random), jitter(random));
  }
  return motion;
}

double rms_error(const Motion& x, const Motion& reference) {
  double sum = 0;
  for (size_t i = 0; i < x.positions.size(); ++i)
    sum += std::pow(x.positions[i] - reference.positions[i], 2);
  return std::sqrt(sum / x.positions.size());
}
}  // namespace

TEST_CASE("no smoothing returns the input exactly", "[retarget][smoothing]") {
  const Motion noisy = parabola(30, 0.01f);
  CHECK(smooth_motion(noisy, {}).positions == noisy.positions);
}

TEST_CASE("Savitzky-Golay keeps a quadratic path, ends included, and removes jitter",
          "[retarget][smoothing]") {
  SmoothingOptions options;
  options.method = Smoothing::SavitzkyGolay;
  options.window = 7;
  const Motion clean = parabola(30, 0.0f);
  CHECK(rms_error(smooth_motion(clean, options), clean) < 1e-5);
  const Motion noisy = parabola(30, 0.01f);
  const double before = rms_error(noisy, clean),
               after = rms_error(smooth_motion(noisy, options), clean);
  INFO("rms jitter " << before << " m before, " << after << " m after");
  CHECK(after < 0.7 * before);
  options.window = 4;
  CHECK_THROWS(smooth_motion(noisy, options));  // even windows have no centre
}

TEST_CASE("One-Euro steadies a still joint and follows a moving one", "[retarget][smoothing]") {
  SmoothingOptions options;
  options.method = Smoothing::OneEuro;
  Motion still(60, 1, 15.0f);
  std::mt19937 random(4);
  std::normal_distribution<float> jitter(0.0f, 0.01f);
  for (int t = 0; t < 60; ++t) still.at(t, 0) = Eigen::Vector3f(jitter(random), 1.0f, 0.0f);
  Motion at_rest = still;
  for (int t = 0; t < 60; ++t) at_rest.at(t, 0).x() = 0.0f;
  CHECK(rms_error(smooth_motion(still, options), at_rest) < 0.6 * rms_error(still, at_rest));
  // A hand moving at 1.5 m/s: the filter lags it by well under 5 cm once it is moving.
  Motion moving(30, 1, 15.0f);
  for (int t = 0; t < 30; ++t) moving.at(t, 0) = Eigen::Vector3f(1.5f * t / 15.0f, 1.0f, 0.0f);
  const Motion followed = smooth_motion(moving, options);
  CHECK((followed.at(29, 0) - moving.at(29, 0)).norm() < 0.05f);
  CHECK_THROWS(parse_smoothing("gaussian"));
  CHECK(parse_smoothing("savgol") == Smoothing::SavitzkyGolay);
}

#include "retarget/smoothing.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/error.h"

namespace reactgan {

namespace {

// Value at `centre` of the quadratic that fits samples [begin, end) best in least squares.
// Near the ends the window is clipped, so the fit still uses only real samples.
float quadratic_fit_at(const float* values, size_t stride, int begin, int end, int centre) {
  const int count = end - begin;
  if (count < 3) return values[static_cast<size_t>(centre) * stride];
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (int t = begin; t < end; ++t) {
    const double x = t - centre;
    const Eigen::Vector3d basis(1.0, x, x * x);
    normal += basis * basis.transpose();
    rhs += basis * values[static_cast<size_t>(t) * stride];
  }
  return static_cast<float>(normal.ldlt().solve(rhs)(0));  // the constant term: value at x = 0
}

Motion savitzky_golay(const Motion& motion, int window) {
  if (window < 3 || window % 2 == 0)
    throw InputError("--smooth-window: Savitzky-Golay needs an odd window of at least 3 frames");
  const int half = window / 2;
  Motion out = motion;
  const size_t stride = static_cast<size_t>(motion.joints) * 3;
  for (size_t coordinate = 0; coordinate < stride; ++coordinate)
    for (int t = 0; t < motion.frames; ++t)
      out.positions[t * stride + coordinate] =
          quadratic_fit_at(motion.positions.data() + coordinate, stride, std::max(0, t - half),
                           std::min(motion.frames, t + half + 1), t);
  return out;
}

float smoothing_factor(float cutoff_hz, float dt) {
  const float tau = 1.0f / (2.0f * static_cast<float>(M_PI) * cutoff_hz);
  return 1.0f / (1.0f + tau / dt);
}

Motion one_euro(const Motion& motion, const SmoothingOptions& options) {
  if (options.min_cutoff_hz <= 0 || options.derivative_cutoff_hz <= 0 || options.beta < 0)
    throw InputError("One-Euro filter: cutoffs must be positive and beta not negative");
  Motion out = motion;
  const float dt = 1.0f / motion.fps;
  const float derivative_alpha = smoothing_factor(options.derivative_cutoff_hz, dt);
  // Speed is taken per joint (all three axes), so the cutoff does not differ between axes.
  for (int j = 0; j < motion.joints; ++j) {
    Eigen::Vector3f filtered = motion.at(0, j), speed = Eigen::Vector3f::Zero();
    for (int t = 1; t < motion.frames; ++t) {
      const Eigen::Vector3f raw = motion.at(t, j);
      speed = derivative_alpha * ((raw - filtered) / dt) + (1 - derivative_alpha) * speed;
      const float alpha = smoothing_factor(options.min_cutoff_hz + options.beta * speed.norm(), dt);
      filtered = alpha * raw + (1 - alpha) * filtered;
      out.at(t, j) = filtered;
    }
  }
  return out;
}

}  // namespace

Motion smooth_motion(const Motion& motion, const SmoothingOptions& options) {
  if (motion.empty()) return motion;
  switch (options.method) {
    case Smoothing::None:
      return motion;
    case Smoothing::SavitzkyGolay:
      return savitzky_golay(motion, options.window);
    case Smoothing::OneEuro:
      return one_euro(motion, options);
  }
  throw std::logic_error("smooth_motion: unknown method");
}

Smoothing parse_smoothing(const std::string& name) {
  if (name == "none") return Smoothing::None;
  if (name == "savgol" || name == "savitzky-golay") return Smoothing::SavitzkyGolay;
  if (name == "one-euro" || name == "oneeuro") return Smoothing::OneEuro;
  throw InputError("--smooth: unknown method '" + name + "'; use none, savgol or one-euro");
}

}  // namespace reactgan

#pragma once
// Temporal smoothing of joint positions before the IK fit, for noisy captures (Kinect
// jitter) or generated motion. Off by default: the fit then reproduces the input exactly.
// - Savitzky-Golay: a quadratic least-squares fit over a centred window per coordinate;
//   keeps peaks (a punch's extension) that a moving average would flatten. Offline.
// - One-Euro (Casiez et al. 2012): a low-pass filter whose cutoff rises with speed, so
//   slow jitter is removed and fast moves keep up. Causal, for live use.
#include <string>

#include "core/motion.h"

namespace reactgan {

enum class Smoothing { None, SavitzkyGolay, OneEuro };

struct SmoothingOptions {
  Smoothing method = Smoothing::None;
  int window = 7;              // Savitzky-Golay: frames, odd, at least 3
  float min_cutoff_hz = 1.5f;  // One-Euro: cutoff at rest
  float beta = 4.0f;           // One-Euro: cutoff increase (Hz) per m/s of speed
  float derivative_cutoff_hz = 1.0f;
};

Motion smooth_motion(const Motion& motion, const SmoothingOptions& options);
// "none", "savgol" or "one-euro"; throws InputError naming the accepted values.
Smoothing parse_smoothing(const std::string& name);

}  // namespace reactgan

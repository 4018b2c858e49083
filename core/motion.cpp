#include "core/motion.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace reactgan {

Motion Motion::slice(int begin, int count) const {
  if (begin < 0 || count < 0 || begin + count > frames)
    throw std::out_of_range("Motion::slice: frames out of range");
  Motion out(count, joints, fps);
  const size_t stride = static_cast<size_t>(joints) * 3;
  std::copy(positions.begin() + begin * stride, positions.begin() + (begin + count) * stride,
            out.positions.begin());
  return out;
}

Motion Motion::held_first_frame() const {
  Motion still = *this;
  const size_t stride = static_cast<size_t>(joints) * 3;
  for (int f = 1; f < frames; ++f)
    std::copy(positions.begin(), positions.begin() + stride, still.positions.begin() + f * stride);
  return still;
}

Motion resample_motion(const Motion& motion, float fps, int frames) {
  if (motion.empty() || fps <= 0 || frames <= 0)
    throw std::invalid_argument("resample_motion: needs frames and a positive frame rate");
  Motion out(frames, motion.joints, fps);
  for (int i = 0; i < frames; ++i) {
    const double source = static_cast<double>(i) / fps * motion.fps;
    const int before = std::min(static_cast<int>(source), motion.frames - 1);
    const int after = std::min(before + 1, motion.frames - 1);
    const float weight = static_cast<float>(std::min(source - before, 1.0));
    for (int j = 0; j < motion.joints; ++j)
      out.at(i, j) = (1 - weight) * motion.at(before, j) + weight * motion.at(after, j);
  }
  return out;
}

Motion resample_motion(const Motion& motion, float fps) {
  const double duration = (motion.frames - 1) / static_cast<double>(motion.fps);
  return resample_motion(motion, fps, 1 + static_cast<int>(std::floor(duration * fps + 1e-6)));
}

}  // namespace reactgan

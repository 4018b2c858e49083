#include "model/runtime/settle.h"

#include <algorithm>
#include <cmath>

#include "model/runtime/motion_gate.h"
#include "model/runtime/reaction_pipeline.h"

namespace reactgan::runtime {

void StandingWatch::push(const float* a_frame, int dims) {
  if (first_.empty()) {
    dims_ = dims;
    first_.assign(a_frame, a_frame + dims);
    kept_.resize(static_cast<size_t>(kept_frames_) * dims);
  }
  moved_ = moved_ || distance_from_first(first_.data(), a_frame, dims) >= kIdleDistance;
  std::copy(a_frame, a_frame + dims,
            kept_.begin() + static_cast<size_t>(pushed_ % kept_frames_) * dims);
  ++pushed_;
}

void StandingWatch::reset() {
  first_.clear();
  moved_ = false;
  pushed_ = 0;
}

bool StandingWatch::stood() const {
  if (!moved_ || pushed_ < kept_frames_) return false;
  const float* oldest = kept(pushed_ % kept_frames_);
  for (int slot = 0; slot < kept_frames_; ++slot)
    if (distance_from_first(oldest, kept(slot), dims_) >= kIdleDistance) return false;
  return true;
}

int settle_frame(const Motion& a, int from) {
  const int dims = a.joints * 3;
  StandingWatch watch(settle_frames(a.fps));
  for (int f = from; f < a.frames; ++f) {
    watch.push(a.positions.data() + static_cast<size_t>(f) * dims, dims);
    if (watch.stood()) return f;
  }
  return -1;
}

float settle_decay(float fps) { return std::pow(kSettleDecay, 15.0f / fps); }

std::vector<float> settled_pose(const std::vector<float>& last, const std::vector<float>& before,
                                int k, float fps) {
  const float decay = settle_decay(fps);
  float carried = 0, step = 1;
  for (int i = 0; i < std::min(k, settle_ease_frames(fps)); ++i) carried += (step *= decay);
  std::vector<float> pose(last.size());
  for (size_t i = 0; i < last.size(); ++i) pose[i] = last[i] + carried * (last[i] - before[i]);
  return pose;
}

}  // namespace reactgan::runtime

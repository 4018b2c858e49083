#include "model/runtime/settle.h"

#include <algorithm>

#include "model/runtime/motion_gate.h"
#include "model/runtime/reaction_pipeline.h"

namespace reactgan::runtime {

void StandingWatch::push(const float* a_frame, int dims) {
  if (first_.empty()) first_.assign(a_frame, a_frame + dims);
  moved_ = moved_ || distance_from_first(first_.data(), a_frame, dims) >= kIdleDistance;
  frames_.emplace_back(a_frame, a_frame + dims);
  if (static_cast<int>(frames_.size()) > kSettleFrames + 1) frames_.pop_front();
}

void StandingWatch::reset() {
  first_.clear();
  moved_ = false;
  frames_.clear();
}

bool StandingWatch::stood() const {
  if (!moved_ || static_cast<int>(frames_.size()) <= kSettleFrames) return false;
  const std::vector<float>& oldest = frames_.front();
  const int dims = static_cast<int>(oldest.size());
  return std::all_of(frames_.begin(), frames_.end(), [&](const std::vector<float>& frame) {
    return distance_from_first(oldest.data(), frame.data(), dims) < kIdleDistance;
  });
}

int settle_frame(const Motion& a, int from) {
  const int dims = a.joints * 3;
  StandingWatch watch;
  for (int f = from; f < a.frames; ++f) {
    watch.push(a.positions.data() + static_cast<size_t>(f) * dims, dims);
    if (watch.stood()) return f;
  }
  return -1;
}

std::vector<float> settled_pose(const std::vector<float>& last, const std::vector<float>& before,
                                int k) {
  float carried = 0, step = 1;
  for (int i = 0; i < std::min(k, kSettleEaseFrames); ++i) carried += (step *= kSettleDecay);
  std::vector<float> pose(last.size());
  for (size_t i = 0; i < last.size(); ++i) pose[i] = last[i] + carried * (last[i] - before[i]);
  return pose;
}

}  // namespace reactgan::runtime

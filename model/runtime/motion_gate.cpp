#include "model/runtime/motion_gate.h"

#include <algorithm>
#include <cmath>

#include "core/skeleton.h"

namespace reactgan::runtime {

float distance_from_first(const float* first, const float* frame, int dims) {
  const int joints = dims / 3;
  float sum = 0;
  for (int j = 0; j < joints; ++j) {
    const float dx = frame[3 * j] - first[3 * j], dy = frame[3 * j + 1] - first[3 * j + 1],
                dz = frame[3 * j + 2] - first[3 * j + 2];
    sum += std::sqrt(dx * dx + dy * dy + dz * dz);
  }
  return joints > 0 ? sum / static_cast<float>(joints) : 0.0f;
}

float torso_path_from_first(const float* first, const float* frame, int dims) {
  if (dims <= 3 * sbu::kTorso + 2) return 0.0f;
  const float dx = frame[3 * sbu::kTorso] - first[3 * sbu::kTorso];
  const float dz = frame[3 * sbu::kTorso + 2] - first[3 * sbu::kTorso + 2];
  return std::sqrt(dx * dx + dz * dz);
}

void MotionGate::push(const float* a_frame, int dims) {
  if (first_.empty()) first_.assign(a_frame, a_frame + dims);
  const float distance = measure_ == GateMeasure::body
                             ? distance_from_first(first_.data(), a_frame, dims)
                             : torso_path_from_first(first_.data(), a_frame, dims);
  distances_.push_back(distance);
  farthest_.push_back(farthest_.empty() ? distance : std::max(farthest_.back(), distance));
}

size_t MotionGate::seen(int t) const {
  return std::min(static_cast<size_t>(t + lead_), farthest_.size() - 1);
}

float MotionGate::held(int t) const {
  if (farthest_.empty()) return 1.0f;
  const size_t frame = seen(t);
  // As LibTorch's: under a millimetre's jitter A has not moved and B is held by the gate.
  return farthest_[frame] > kHeldFloor ? distances_[frame] / farthest_[frame] : 1.0f;
}

float MotionGate::at(int t) const {
  if (farthest_.empty()) return 0.0f;
  const float farthest = farthest_[seen(t)];
  const float m2 = farthest * farthest;
  const float s2 = scale_ * scale_;
  return m2 / std::max(m2 + s2, 1e-20f);  // as LibTorch's: a still A under no scale holds B
}

void gate_pose(float gate, const float* start, int dims, float* pose) {
  for (int i = 0; i < dims; ++i) pose[i] = start[i] + gate * (pose[i] - start[i]);
}

void gate_path(float gate, const float* start, int dims, float* pose) {
  if (dims <= 3 * sbu::kTorso + 2) return;
  const float kept_away = 1.0f - gate;
  const float dx = kept_away * (pose[3 * sbu::kTorso] - start[3 * sbu::kTorso]);
  const float dz = kept_away * (pose[3 * sbu::kTorso + 2] - start[3 * sbu::kTorso + 2]);
  for (int j = 0; j < dims / 3; ++j) pose[3 * j] -= dx, pose[3 * j + 2] -= dz;
}

void return_pose(float held, const float* start, int dims, float* pose) {
  if (dims <= 3 * sbu::kTorso + 2) return;
  const float* torso = pose + 3 * sbu::kTorso;
  const float* start_torso = start + 3 * sbu::kTorso;
  const float kept[3] = {torso[0], torso[1], torso[2]};  // the torso itself stays
  for (int j = 0; j < dims / 3; ++j)
    for (int axis = 0; axis < 3; ++axis) {
      const float rest = start[3 * j + axis] - start_torso[axis];  // about the torso at start
      const float about = pose[3 * j + axis] - kept[axis];
      pose[3 * j + axis] = kept[axis] + rest + held * (about - rest);
    }
}

}  // namespace reactgan::runtime

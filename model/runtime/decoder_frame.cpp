#include "model/runtime/decoder_frame.h"

#include <algorithm>
#include <cmath>

#include "core/normalisation.h"
#include "core/skeleton.h"

namespace reactgan::runtime {

DecoderFrame DecoderFrame::of_start(const float* start, int joints, bool path_in_a) {
  DecoderFrame frame;
  frame.path_in_a = path_in_a;
  if (!start || joints <= sbu::kRightHip || joints <= sbu::kRightShoulder) return frame;
  Motion pose(1, joints, 0.0f);
  std::copy(start, start + static_cast<size_t>(joints) * 3, pose.positions.begin());
  // B's frame is A's normalisation applied to B's start: the same pelvis and facing.
  const std::optional<Eigen::Vector3f> forward = facing_direction_if_any(pose, 0);
  if (!forward) return frame;
  frame.sin_yaw = forward->x(), frame.cos_yaw = forward->z();
  const Eigen::Vector3f centre = pelvis(pose, 0);
  frame.x = centre.x(), frame.z = centre.z();
  if (joints > sbu::kTorso) {
    float torso[3] = {start[3 * sbu::kTorso], 0.0f, start[3 * sbu::kTorso + 2]};
    frame.to_frame(torso, 1);
    frame.torso_x = torso[0], frame.torso_z = torso[2];
  }
  return frame;
}

void DecoderFrame::to_frame(float* pose, int joints) const {
  for (int j = 0; j < joints; ++j) {
    float* p = pose + 3 * j;
    const float dx = p[0] - x, dz = p[2] - z;  // R^T (p - origin)
    p[0] = cos_yaw * dx - sin_yaw * dz;
    p[2] = sin_yaw * dx + cos_yaw * dz;
  }
}

void DecoderFrame::from_frame(float* pose, int joints) const {
  // The torso's displacement d from its start, in B's frame: turned with the pose it would
  // be R d; the path stays in A's axes by adding d - R d to every joint.
  float shift_x = 0.0f, shift_z = 0.0f;
  if (path_in_a && joints > sbu::kTorso) {
    const float dx = pose[3 * sbu::kTorso] - torso_x, dz = pose[3 * sbu::kTorso + 2] - torso_z;
    shift_x = dx - (cos_yaw * dx + sin_yaw * dz);
    shift_z = dz - (-sin_yaw * dx + cos_yaw * dz);
  }
  for (int j = 0; j < joints; ++j) {
    float* p = pose + 3 * j;
    const float bx = p[0], bz = p[2];
    p[0] = cos_yaw * bx + sin_yaw * bz + x + shift_x;
    p[2] = -sin_yaw * bx + cos_yaw * bz + z + shift_z;
  }
}

std::array<float, DecoderFrame::kPlacementDims> DecoderFrame::placement() const {
  float origin[3] = {0.0f, 0.0f, 0.0f};  // A's first pelvis, A's frame
  to_frame(origin, 1);
  // A faces +Z in its own frame: R^T (0, 0, 1).
  return {origin[0], origin[2], -sin_yaw, cos_yaw};
}

}  // namespace reactgan::runtime

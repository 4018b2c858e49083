#include "model/runtime/decoder_frame.h"

#include <cmath>

#include "core/skeleton.h"

namespace reactgan::runtime {

namespace {
struct Point {
  float x, y, z;
};
Point joint(const float* pose, int j) { return {pose[3 * j], pose[3 * j + 1], pose[3 * j + 2]}; }
}  // namespace

DecoderFrame DecoderFrame::of_start(const float* start, int joints, bool path_in_a) {
  DecoderFrame frame;
  frame.path_in_a = path_in_a;
  if (!start || joints <= sbu::kRightHip || joints <= sbu::kRightShoulder) return frame;
  const Point lh = joint(start, sbu::kLeftHip), rh = joint(start, sbu::kRightHip);
  const Point ls = joint(start, sbu::kLeftShoulder), rs = joint(start, sbu::kRightShoulder);
  // As core/normalisation.cpp's facing_direction: across x up, with +Y up.
  const float across_x = (lh.x - rh.x) + (ls.x - rs.x), across_z = (lh.z - rh.z) + (ls.z - rs.z);
  const float forward_x = -across_z, forward_z = across_x;
  const float length = std::sqrt(forward_x * forward_x + forward_z * forward_z);
  if (!(length > 1e-6f) || !std::isfinite(length)) return frame;
  frame.sin_yaw = forward_x / length, frame.cos_yaw = forward_z / length;
  frame.x = 0.5f * (lh.x + rh.x), frame.z = 0.5f * (lh.z + rh.z);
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

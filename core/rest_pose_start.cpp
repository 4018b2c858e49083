#include "core/rest_pose_start.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/skeleton.h"

namespace reactgan {

namespace {

using Vec = Eigen::Vector3f;
using Mat = Eigen::Matrix3f;

struct Arm {
  int shoulder, elbow, hand;
};
constexpr Arm kArms[] = {{sbu::kLeftShoulder, sbu::kLeftElbow, sbu::kLeftHand},
                         {sbu::kRightShoulder, sbu::kRightElbow, sbu::kRightHand}};

Vec joint(const float* pose, int j) { return Vec(pose[3 * j], pose[3 * j + 1], pose[3 * j + 2]); }

// The body's own frame, columns up, left, forward: up from the hips' midpoint to the neck,
// left from the right hip to the left, made perpendicular to up.
Mat body_frame(const float* pose) {
  const Vec hips = 0.5f * (joint(pose, sbu::kLeftHip) + joint(pose, sbu::kRightHip));
  const Vec up = (joint(pose, sbu::kNeck) - hips).normalized();
  Vec left = joint(pose, sbu::kLeftHip) - joint(pose, sbu::kRightHip);
  left = (left - left.dot(up) * up).normalized();
  Mat frame;
  frame << up, left, up.cross(left);
  return frame;
}

float angle_between(const Vec& a, const Vec& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0f, 1.0f));
}

bool finite_frame(const Mat& m) { return m.allFinite(); }

}  // namespace

bool looks_like_rest_pose(const Motion& pose) {
  if (pose.empty() || pose.joints != sbu::kJointCount) return false;
  const float* p = pose.positions.data();
  const Mat frame = body_frame(p);
  if (!finite_frame(frame)) return false;
  const Vec down = -frame.col(0), left = frame.col(1);
  constexpr float kDegree = 3.14159265f / 180.0f;
  for (const Arm& arm : kArms) {
    const Vec upper = joint(p, arm.elbow) - joint(p, arm.shoulder);
    const Vec lower = joint(p, arm.hand) - joint(p, arm.elbow);
    if (upper.norm() < 1e-6f || lower.norm() < 1e-6f) return false;
    const Vec outward = arm.shoulder == sbu::kLeftShoulder ? left : Vec(-left);
    // Raised, out to the side (not reaching forward) and nearly straight.
    if (angle_between(upper, down) < 40 * kDegree || angle_between(upper, outward) > 50 * kDegree ||
        angle_between(upper, lower) > 30 * kDegree)
      return false;
  }
  return true;
}

Motion natural_standing_pose(const Motion& pose, const std::vector<float>& typical) {
  if (typical.size() != 3u * sbu::kJointCount || pose.joints != sbu::kJointCount) return pose;
  const Mat from = body_frame(typical.data()), to = body_frame(pose.positions.data());
  if (!finite_frame(from) || !finite_frame(to)) return pose;
  const Mat turn = to * from.transpose();  // the typical body's frame onto this one's
  Motion out = pose.slice(0, 1);
  for (const Arm& arm : kArms) {
    const Vec shoulder = out.at(0, arm.shoulder);
    const float upper = (out.at(0, arm.elbow) - shoulder).norm();
    const float lower = (out.at(0, arm.hand) - out.at(0, arm.elbow)).norm();
    const Vec upper_dir =
        turn *
        (joint(typical.data(), arm.elbow) - joint(typical.data(), arm.shoulder)).normalized();
    const Vec lower_dir =
        turn * (joint(typical.data(), arm.hand) - joint(typical.data(), arm.elbow)).normalized();
    if (!upper_dir.allFinite() || !lower_dir.allFinite()) return pose;
    out.at(0, arm.elbow) = shoulder + upper * upper_dir;
    out.at(0, arm.hand) = out.at(0, arm.elbow) + lower * lower_dir;
  }
  return out;
}

Motion replace_rest_pose(Motion& start, const std::vector<float>& typical) {
  if (!looks_like_rest_pose(start)) return Motion();
  Motion given = start;
  start = natural_standing_pose(given, typical);
  return given;
}

void ease_frame_out_of_rest_pose(float* pose, const Motion& rest, int frame, int frames) {
  if (rest.joints != sbu::kJointCount || rest.empty() || frame >= frames) return;
  // Smoothstep from the rest pose (weight 0) to the reaction (1) at frame `frames`.
  const float t = static_cast<float>(frame) / std::max(frames, 1);
  const float w = t * t * (3 - 2 * t);
  for (const Arm& arm : kArms) {
    auto blended = [&](int from, int to) {
      const Vec now = joint(pose, to) - joint(pose, from);
      const Vec was = rest.at(0, to) - rest.at(0, from);
      const Vec mix = (1 - w) * was.normalized() + w * now.normalized();
      // Opposite directions blend through zero: keep the reaction's then.
      return mix.norm() > 1e-3f ? Vec(now.norm() * mix.normalized()) : now;
    };
    const Vec upper = blended(arm.shoulder, arm.elbow);
    const Vec lower = blended(arm.elbow, arm.hand);
    const Vec elbow = joint(pose, arm.shoulder) + upper, hand = elbow + lower;
    for (int k = 0; k < 3; ++k)
      pose[3 * arm.elbow + k] = elbow[k], pose[3 * arm.hand + k] = hand[k];
  }
}

void ease_out_of_rest_pose(Motion& b, const Motion& rest, int frames) {
  if (b.joints != sbu::kJointCount) return;
  for (int f = 0; f < std::min(frames, b.frames); ++f)
    ease_frame_out_of_rest_pose(&b.positions[static_cast<size_t>(f) * b.joints * 3], rest, f,
                                frames);
}

}  // namespace reactgan

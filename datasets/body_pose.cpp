#include "datasets/internal/body_pose.h"

#include <cmath>

#include "core/skeleton.h"

namespace reactgan {

BodyShape BodyShape::of_height(float height_m) {
  BodyShape shape;
  const float s = height_m / 1.75f;
  for (float* length : {&shape.pelvis_height, &shape.hip_half_width, &shape.pelvis_to_torso,
                        &shape.torso_to_neck, &shape.neck_to_head, &shape.shoulder_half_width,
                        &shape.upper_arm, &shape.forearm, &shape.thigh, &shape.shin})
    *length *= s;
  return shape;
}

BodyShape BodyShape::scaled_segments(const std::array<float, 8>& f) const {
  BodyShape out = *this;
  out.pelvis_to_torso *= f[0];
  out.torso_to_neck *= f[1];
  out.neck_to_head *= f[2];
  out.shoulder_half_width *= f[3];
  out.upper_arm *= f[4];
  out.forearm *= f[5];
  out.thigh *= f[6];
  out.shin *= f[7];
  return out;
}

namespace {

using Vec = Eigen::Vector3f;

// The part of v perpendicular to the unit vector axis, normalised (fallback when parallel).
Vec perpendicular(const Vec& v, const Vec& axis, const Vec& fallback) {
  Vec p = v - v.dot(axis) * axis;
  if (p.norm() < 1e-4f) p = fallback - fallback.dot(axis) * axis;
  return p.normalized();
}

// Shoulder to hand. down/front/outward: the trunk's frame for this arm.
void place_arm(const Vec& shoulder, const Vec& down, const Vec& front, const Vec& outward,
               const BodyShape& shape, const ArmAngles& arm, Vec& elbow, Vec& hand) {
  Vec upper = std::cos(arm.raise) * down + std::sin(arm.raise) * front;
  upper = (std::cos(arm.abduct) * upper + std::sin(arm.abduct) * outward).normalized();
  // Elbows bend the forearm toward the front and up, or toward the midline for a hug.
  const Vec natural = perpendicular(front - down, upper, -outward);
  const Vec bend = perpendicular(std::cos(arm.inward) * natural - std::sin(arm.inward) * outward,
                                 upper, natural);
  const Vec lower = std::cos(arm.elbow) * upper + std::sin(arm.elbow) * bend;
  elbow = shoulder + shape.upper_arm * upper;
  hand = elbow + shape.forearm * lower;
}

void place_leg(const Vec& hip, const Vec& up, const Vec& front, const Vec& outward,
               const BodyShape& shape, const LegAngles& leg, Vec& knee, Vec& foot) {
  Vec thigh = std::cos(leg.hip_flex) * -up + std::sin(leg.hip_flex) * front;
  thigh = (std::cos(leg.abduct) * thigh + std::sin(leg.abduct) * outward).normalized();
  const Vec back = perpendicular(-front, thigh, up);
  const Vec shin = std::cos(leg.knee_flex) * thigh + std::sin(leg.knee_flex) * back;
  knee = hip + shape.thigh * thigh;
  foot = knee + shape.shin * shin;
}

}  // namespace

void pose_joints(const BodyShape& shape, const Vec& base, float facing_yaw, const BodyPose& pose,
                 Vec* out) {
  using namespace sbu;
  const float heading = facing_yaw + pose.yaw;
  const Vec up = Vec::UnitY();
  const Vec forward(std::sin(heading), 0.0f, std::cos(heading));
  const Vec left = up.cross(forward);  // +X for a character facing +Z

  const Vec root = base + pose.forward * forward + pose.lateral * left;
  const Vec pelvis = root + (shape.pelvis_height - pose.drop) * up;

  // The trunk pitches about the left axis and rolls about the forward axis.
  const Vec trunk_up =
      (std::cos(pose.lean) * up + std::sin(pose.lean) * forward + std::sin(pose.side_lean) * left)
          .normalized();
  const Vec trunk_front = perpendicular(forward, trunk_up, forward);
  const Vec trunk_left = trunk_up.cross(trunk_front);
  const Vec head_up =
      (std::cos(pose.head_pitch) * trunk_up + std::sin(pose.head_pitch) * trunk_front).normalized();

  out[kTorso] = pelvis + shape.pelvis_to_torso * trunk_up;
  out[kNeck] = out[kTorso] + shape.torso_to_neck * trunk_up;
  out[kHead] = out[kNeck] + shape.neck_to_head * head_up;
  const Vec shoulder_centre = out[kNeck] - 0.04f * trunk_up;
  out[kLeftShoulder] = shoulder_centre + shape.shoulder_half_width * trunk_left;
  out[kRightShoulder] = shoulder_centre - shape.shoulder_half_width * trunk_left;
  out[kLeftHip] = pelvis + shape.hip_half_width * left;
  out[kRightHip] = pelvis - shape.hip_half_width * left;

  place_arm(out[kLeftShoulder], -trunk_up, trunk_front, trunk_left, shape, pose.left_arm,
            out[kLeftElbow], out[kLeftHand]);
  place_arm(out[kRightShoulder], -trunk_up, trunk_front, -trunk_left, shape, pose.right_arm,
            out[kRightElbow], out[kRightHand]);
  place_leg(out[kLeftHip], up, forward, left, shape, pose.left_leg, out[kLeftKnee], out[kLeftFoot]);
  place_leg(out[kRightHip], up, forward, -left, shape, pose.right_leg, out[kRightKnee],
            out[kRightFoot]);
}

}  // namespace reactgan

#include "core/contact_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/body_size.h"
#include "core/skeleton.h"

namespace reactgan {

namespace {
using namespace sbu;
constexpr float kLimbRadius = 0.05f, kTrunkRadius = 0.12f;
constexpr float kNearFloor = 0.05f, kSkateSpeed = 0.5f, kSinkDepth = 0.03f;

struct Capsule {
  int from, to;
  float radius;
};
// The bones as capsules: the spine, neck and hip bones are the trunk.
std::vector<Capsule> body_capsules() {
  const Skeleton& skeleton = sbu_skeleton();
  std::vector<Capsule> capsules;
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    const int parent = skeleton.parents[j];
    if (parent < 0) continue;
    const bool trunk = j == kNeck || j == kHead || j == kLeftHip || j == kRightHip;
    capsules.push_back({parent, j, trunk ? kTrunkRadius : kLimbRadius});
  }
  return capsules;
}
const std::vector<Capsule> kTrunkBones = {{kTorso, kNeck, kTrunkRadius},
                                          {kNeck, kHead, kTrunkRadius},
                                          {kTorso, kLeftHip, kTrunkRadius},
                                          {kTorso, kRightHip, kTrunkRadius}};

bool bodies_overlap(const Motion& a, const Motion& b, int frame,
                    const std::vector<Capsule>& capsules) {
  for (const Capsule& x : capsules)
    for (const Capsule& y : capsules)
      if (segment_distance(a.at(frame, x.from), a.at(frame, x.to), b.at(frame, y.from),
                           b.at(frame, y.to)) < x.radius + y.radius)
        return true;
  return false;
}

float closest_approach(const Motion& a, const Motion& b, Approach approach) {
  const std::vector<int> hands = {kLeftHand, kRightHand}, feet = {kLeftFoot, kRightFoot};
  float best = std::numeric_limits<float>::infinity();
  for (int f = 0; f < a.frames; ++f) {
    if (approach == Approach::HandToHand) {
      for (int i : hands)
        for (int j : hands) best = std::min(best, (a.at(f, i) - b.at(f, j)).norm());
    } else {
      for (int i : approach == Approach::HandToBody ? hands : feet)
        for (const Capsule& bone : kTrunkBones)
          best = std::min(
              best, segment_distance(a.at(f, i), a.at(f, i), b.at(f, bone.from), b.at(f, bone.to)));
    }
  }
  return best;
}

double bone_std_cm(const Motion& b) {
  std::vector<std::vector<float>> per_bone;
  for (int f = 0; f < b.frames; ++f) {
    const std::vector<float> lengths = bone_lengths_at(b, f);
    per_bone.resize(lengths.size());
    for (size_t i = 0; i < lengths.size(); ++i) per_bone[i].push_back(lengths[i]);
  }
  double sum = 0;
  for (const auto& values : per_bone) {
    double mean = 0, square = 0;
    for (float v : values) mean += v;
    mean /= values.size();
    for (float v : values) square += (v - mean) * (v - mean);
    sum += std::sqrt(square / values.size());
  }
  return per_bone.empty() ? 0.0 : 100.0 * sum / per_bone.size();
}
}  // namespace

Approach approach_for_class(int class_id) {
  switch (class_id) {
    case 5:
    case 7:
      return Approach::HandToHand;
    case 4:
    case 8:
      return Approach::HandToBody;
    case 3:
      return Approach::FootToBody;
    default:
      return Approach::None;
  }
}

float segment_distance(const Eigen::Vector3f& p0, const Eigen::Vector3f& p1,
                       const Eigen::Vector3f& q0, const Eigen::Vector3f& q1) {
  // Closest points of two segments (Ericson, Real-Time Collision Detection, 5.1.9).
  const Eigen::Vector3f d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const float a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  constexpr float kTiny = 1e-12f;
  float s = 0, t = 0;
  if (a <= kTiny && e <= kTiny) return r.norm();
  if (a <= kTiny) {
    t = std::clamp(f / e, 0.0f, 1.0f);
  } else {
    const float c = d1.dot(r);
    if (e <= kTiny) {
      s = std::clamp(-c / a, 0.0f, 1.0f);
    } else {
      const float b = d1.dot(d2), denominator = a * e - b * b;
      s = denominator > kTiny ? std::clamp((b * f - c * e) / denominator, 0.0f, 1.0f) : 0.0f;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0, s = std::clamp(-c / a, 0.0f, 1.0f);
      } else if (t > 1) {
        t = 1, s = std::clamp((b - c) / a, 0.0f, 1.0f);
      }
    }
  }
  return ((p0 + d1 * s) - (q0 + d2 * t)).norm();
}

float floor_height(const Motion& a, const Motion& b) {
  float floor = std::numeric_limits<float>::infinity();
  for (const Motion* motion : {&a, &b})
    for (int f = 0; f < motion->frames; ++f)
      floor = std::min({floor, motion->at(f, kLeftFoot).y(), motion->at(f, kRightFoot).y()});
  return floor;
}

ContactMeasures measure_contacts(const Motion& a, const Motion& b, float floor,
                                 const std::vector<float>& own_bones, Approach approach) {
  ContactMeasures m;
  if (b.frames == 0) return m;
  const std::vector<Capsule> capsules = body_capsules();
  int skating_steps = 0, sinking = 0, overlapping = 0;
  double bone_error = 0, height = 0;
  for (int f = 0; f < b.frames; ++f) {
    const std::vector<float> lengths = bone_lengths_at(b, f);
    for (size_t i = 0; i < lengths.size() && i < own_bones.size(); ++i)
      bone_error += std::abs(lengths[i] - own_bones[i]);
    const float left = b.at(f, kLeftFoot).y() - floor, right = b.at(f, kRightFoot).y() - floor;
    height += std::min(left, right);
    sinking += std::min(left, right) < -kSinkDepth;
    overlapping += f < a.frames && bodies_overlap(a, b, f, capsules);
    if (f == 0) continue;
    bool skates = false;
    for (int foot : {kLeftFoot, kRightFoot}) {
      const Eigen::Vector3f now = b.at(f, foot), before = b.at(f - 1, foot);
      const bool near_floor = now.y() - floor < kNearFloor && before.y() - floor < kNearFloor;
      const float speed =
          Eigen::Vector2f(now.x() - before.x(), now.z() - before.z()).norm() * b.fps;
      skates = skates || (near_floor && speed > kSkateSpeed);
    }
    skating_steps += skates;
  }
  m.bone_std_cm = bone_std_cm(b);
  m.bone_error_cm = 100.0 * bone_error / (static_cast<double>(b.frames) * own_bones.size());
  m.foot_skating = b.frames > 1 ? static_cast<double>(skating_steps) / (b.frames - 1) : 0.0;
  m.foot_height_cm = 100.0 * height / b.frames;
  m.foot_sink = static_cast<double>(sinking) / b.frames;
  m.interpenetration = static_cast<double>(overlapping) / b.frames;
  if (approach != Approach::None) m.closest_approach_cm = 100.0 * closest_approach(a, b, approach);
  return m;
}

}  // namespace reactgan

#include "core/skeleton.h"

#include "core/error.h"

namespace reactgan {

const char* body_part_name(BodyPart part) {
  switch (part) {
    case BodyPart::Trunk:
      return "trunk";
    case BodyPart::LeftArm:
      return "left_arm";
    case BodyPart::RightArm:
      return "right_arm";
    case BodyPart::LeftLeg:
      return "left_leg";
    case BodyPart::RightLeg:
      return "right_leg";
  }
  return "?";
}

int Skeleton::root() const {
  for (int j = 0; j < joint_count(); ++j)
    if (parents[j] < 0) return j;
  return -1;
}

int Skeleton::find(const std::string& name) const {
  for (int j = 0; j < joint_count(); ++j)
    if (joint_names[j] == name) return j;
  return -1;
}

std::vector<int> Skeleton::part_joints(BodyPart part) const {
  std::vector<int> joints;
  for (int j = 0; j < joint_count(); ++j)
    if (parts[j] == part) joints.push_back(j);
  return joints;
}

void Skeleton::validate() const {
  const int n = joint_count();
  if (static_cast<int>(parents.size()) != n || static_cast<int>(parts.size()) != n)
    throw InputError("skeleton: names, parents and parts differ in length");
  int roots = 0;
  for (int j = 0; j < n; ++j) {
    if (parents[j] < 0) {
      ++roots;
    } else if (parents[j] >= n) {
      throw InputError("skeleton: joint '" + joint_names[j] + "' has an out-of-range parent");
    }
  }
  if (roots != 1) throw InputError("skeleton: expected exactly one root joint");
  // Every joint must reach the root without a cycle.
  for (int j = 0; j < n; ++j) {
    int steps = 0;
    for (int k = j; parents[k] >= 0; k = parents[k])
      if (++steps > n) throw InputError("skeleton: cycle through joint '" + joint_names[j] + "'");
  }
}

const Skeleton& sbu_skeleton() {
  using namespace sbu;
  static const Skeleton skeleton = [] {
    Skeleton s;
    s.joint_names = {"head",      "neck",           "torso",       "left_shoulder", "left_elbow",
                     "left_hand", "right_shoulder", "right_elbow", "right_hand",    "left_hip",
                     "left_knee", "left_foot",      "right_hip",   "right_knee",    "right_foot"};
    s.parents.assign(kJointCount, -1);
    s.parents[kHead] = kNeck;
    s.parents[kNeck] = kTorso;
    s.parents[kLeftShoulder] = kNeck;
    s.parents[kLeftElbow] = kLeftShoulder;
    s.parents[kLeftHand] = kLeftElbow;
    s.parents[kRightShoulder] = kNeck;
    s.parents[kRightElbow] = kRightShoulder;
    s.parents[kRightHand] = kRightElbow;
    s.parents[kLeftHip] = kTorso;
    s.parents[kLeftKnee] = kLeftHip;
    s.parents[kLeftFoot] = kLeftKnee;
    s.parents[kRightHip] = kTorso;
    s.parents[kRightKnee] = kRightHip;
    s.parents[kRightFoot] = kRightKnee;
    s.parts = {BodyPart::Trunk,    BodyPart::Trunk,    BodyPart::Trunk,    BodyPart::LeftArm,
               BodyPart::LeftArm,  BodyPart::LeftArm,  BodyPart::RightArm, BodyPart::RightArm,
               BodyPart::RightArm, BodyPart::LeftLeg,  BodyPart::LeftLeg,  BodyPart::LeftLeg,
               BodyPart::RightLeg, BodyPart::RightLeg, BodyPart::RightLeg};
    s.validate();
    return s;
  }();
  return skeleton;
}

}  // namespace reactgan

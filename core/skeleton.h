#pragma once
// A skeleton definition: joint names, the parent of each joint and the paper's five body
// parts. The built-in one is SBU's 15-joint Kinect layout.
#include <array>
#include <string>
#include <vector>

namespace reactgan {

// The paper's part split (section 3.1): four limbs and the trunk.
enum class BodyPart { Trunk = 0, LeftArm = 1, RightArm = 2, LeftLeg = 3, RightLeg = 4 };
inline constexpr int kBodyPartCount = 5;
const char* body_part_name(BodyPart part);

struct Skeleton {
  std::vector<std::string> joint_names;
  std::vector<int> parents;  // -1 for the root
  std::vector<BodyPart> parts;

  int joint_count() const { return static_cast<int>(joint_names.size()); }
  int root() const;
  // Index of a joint by name, or -1.
  int find(const std::string& name) const;
  // Joint indices of one body part, in skeleton order.
  std::vector<int> part_joints(BodyPart part) const;
  // Joints are in the file's order, not parents first: SBU's head (0) hangs from its neck
  // (1). Code that walks parents before children (FK, the rigs built from this) orders
  // them itself. validate() checks lengths, one root, parents in range and no cycle.
  void validate() const;  // throws InputError when parents/parts are inconsistent
};

// SBU joint indices (0-based) in file order.
namespace sbu {
enum Joint {
  kHead = 0,
  kNeck,
  kTorso,
  kLeftShoulder,
  kLeftElbow,
  kLeftHand,
  kRightShoulder,
  kRightElbow,
  kRightHand,
  kLeftHip,
  kLeftKnee,
  kLeftFoot,
  kRightHip,
  kRightKnee,
  kRightFoot,
  kJointCount
};
}  // namespace sbu

// SBU's layout: root at the torso, the neck and hips hang from it.
const Skeleton& sbu_skeleton();

}  // namespace reactgan

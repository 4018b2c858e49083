#pragma once
// A skeletal rig: joints with parents, rest offsets (the bone from the parent, in the
// parent's rest frame) and end sites; and an animation of it as local rotations plus a
// root translation, the form BVH, glTF and game engines store.
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace reactgan {

struct Rig {
  std::vector<std::string> joint_names;
  std::vector<int> parents;                // -1 for the root; parents come before children
  std::vector<Eigen::Vector3f> offsets;    // rest offset from the parent (root: zero)
  std::vector<Eigen::Vector3f> end_sites;  // for joints without children (zero otherwise)
  // Local rotations of the bind pose (a user's rig in its A- or T-pose); empty means
  // identity for all, as for BVH files and reactgan's humanoid. An animation's rotation
  // replaces the rest rotation (glTF's convention), so FK does not use these.
  std::vector<Eigen::Quaternionf> rest_rotations;
  int joint_count() const { return static_cast<int>(joint_names.size()); }
  Eigen::Quaternionf rest_rotation(int joint) const {
    return rest_rotations.empty() ? Eigen::Quaternionf::Identity() : rest_rotations[joint];
  }
  std::vector<int> children(int joint) const;
  int find(const std::string& name) const;
};

struct RigAnimation {
  float fps = 15.0f;
  int frames = 0;
  std::vector<Eigen::Vector3f> root_translation;           // [frame]
  std::vector<std::vector<Eigen::Quaternionf>> rotations;  // [frame][joint], local, unit
  // [frame][joint]: each joint's translation from its parent, for rigs whose bones move
  // apart (an engine export of Rigify's deform bones hangs them all from the armature);
  // empty: the rig's rest offsets. The root's position is root_translation either way.
  std::vector<std::vector<Eigen::Vector3f>> translations;
  // Whether joint's translation is animated (differs from its rest offset in some frame).
  bool moves_apart(const Rig& rig, int joint) const;
};

// World positions and rotations of the joints in the bind pose (root at the origin).
struct RestPose {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Quaternionf> rotations;
};
RestPose rest_pose(const Rig& rig);

// World positions of every rig joint at a frame (forward kinematics), and optionally of the
// end sites and the joints' world rotations.
std::vector<Eigen::Vector3f> forward_kinematics(
    const Rig& rig, const RigAnimation& animation, int frame,
    std::vector<Eigen::Vector3f>* end_sites = nullptr,
    std::vector<Eigen::Quaternionf>* world_rotations = nullptr);

}  // namespace reactgan

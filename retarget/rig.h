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
  int joint_count() const { return static_cast<int>(joint_names.size()); }
  std::vector<int> children(int joint) const;
  int find(const std::string& name) const;
};

struct RigAnimation {
  float fps = 15.0f;
  int frames = 0;
  std::vector<Eigen::Vector3f> root_translation;           // [frame]
  std::vector<std::vector<Eigen::Quaternionf>> rotations;  // [frame][joint], local, unit
};

// World positions of every rig joint at a frame (forward kinematics), and of the end sites.
std::vector<Eigen::Vector3f> forward_kinematics(const Rig& rig, const RigAnimation& animation,
                                                int frame,
                                                std::vector<Eigen::Vector3f>* end_sites = nullptr);

}  // namespace reactgan

#pragma once
// Finds the humanoid in any skeleton from its hierarchy and rest pose, as an animator would:
// the pelvis is where two legs (reaching down to the floor) and the spine (reaching up)
// branch; the feet are the first joints near the floor; the arms are the two chains that
// branch sideways from the upper spine, the wrist being where the fingers fan out; the
// knee and elbow are the last joints before the foot and wrist that are not twist joints
// (joints in the middle of a straight bone, as Rigify's DEF-upper_arm.L.001); left is
// told from the feet's forward direction. Names only break ties: which joint of a long
// neck is the head. A deform-only export (Rigify's DEF- bones hung from the armature)
// first has its loose bones attached to the body part they sit on.
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "retarget/joint_mapping.h"

namespace reactgan {

// A skeleton as a file holds it: parents before children, rest positions in world space
// (any unit, any of +Y or +Z up).
struct SkeletonGraph {
  std::vector<std::string> names;
  std::vector<int> parents;  // -1 for roots
  std::vector<Eigen::Vector3f> positions;
  int size() const { return static_cast<int>(names.size()); }
};

struct HumanoidLayout {
  std::vector<int> sbu_joints;      // per SBU joint (SBU order): the node playing it
  int pelvis = -1;                  // where the legs and the spine branch
  std::vector<int> spine;           // the pelvis up to the chest (where the arms branch)
  std::vector<int> neck;            // the chest's child up to the head
  std::vector<int> motion_parents;  // parents, with a deform-only export's loose bones attached
  Eigen::Vector3f up = Eigen::Vector3f::UnitY();
  float height = 0;       // floor to the top of the head, in the file's units
  std::string mapped_by;  // "hierarchy and rest pose" or "names" (+ " and your map")
  // Per SBU joint, what decided it: "declared" (the file's own humanoid), "structure"
  // (hierarchy and rest pose), "names" or "your map".
  std::vector<std::string> joint_sources;
  // Bones outside the body that drive it (a game rig's IK feet and knee poles hung from the
  // root), each with the SBU joint whose bone it now moves with: a foot or hand target with
  // the shin or forearm (so it stays at the ankle or wrist), a pole with the thigh or upper
  // arm (so it stays in front of the knee, behind the elbow). Their motion_parents say so.
  struct IkTarget {
    int node, moves_with_sbu_joint;
  };
  std::vector<IkTarget> ik_targets;
};

// The joints a file declares (declared_humanoid.h), by node name: per SBU joint (empty where
// it declares none), the pelvis, and the spine's bones from the hips up.
struct DeclaredJoints {
  std::string format;  // "VRM 1.0", ...; empty: the file declares nothing
  std::vector<std::string> sbu_joints;
  std::string pelvis;
  std::vector<std::string> spine;
  bool empty() const { return format.empty(); }
};

// Throws InputError naming `source` and what it could not find (no two legs, no arms,
// cannot tell left from right).
HumanoidLayout find_humanoid(const SkeletonGraph& skeleton, const std::string& source);

// The humanoid the file declares when it declares the hips, head and limbs; else found from
// the hierarchy and rest pose, else by the name tables (joint_mapping.h; the pelvis is then
// the deepest joint both hips hang from), with any joints the file does declare taken from
// its declaration. The user's map overrides joints of any. Throws InputError saying why
// none worked.
HumanoidLayout map_humanoid(const SkeletonGraph& skeleton, const std::string& source,
                            const JointMapOverride& overrides = {},
                            const DeclaredJoints& declared = {});

// Finds the IK targets and poles of layout's body (see HumanoidLayout::ik_targets) among the
// bones that hang neither below the pelvis nor above it, and attaches them.
void attach_ik_targets(const SkeletonGraph& skeleton, HumanoidLayout& layout);

// The deepest node both a and b hang from (or are), -1 when none.
int common_ancestor(const std::vector<int>& parents, int a, int b);

// For a skeleton whose body bones hang loose from one root (an engine export of deform
// bones only): parents with each loose bone attached to the joint it sits nearest, the
// tree grown from one of the chains (the longest up the middle first; up to four tries).
// Empty when no node has three or more children.
std::vector<std::vector<int>> attach_loose_bones(const SkeletonGraph& skeleton);

}  // namespace reactgan

#pragma once
// A user's character rig, read through Assimp from glTF/GLB, VRM, FBX, BVH or Collada (DAE),
// with its joints mapped onto SBU's 15: as the file declares them (a VRM's humanoid,
// declared_humanoid.h), else found from the hierarchy and rest pose (skeleton_structure.h),
// else by common names; a JSON map overrides any.
#include <string>
#include <vector>

#include "retarget/joint_mapping.h"
#include "retarget/rig.h"

namespace reactgan {

struct UserRig {
  // The hierarchy from the pelvis down (the lowest common ancestor of the two hips), in
  // metres, with the file's bind pose as rest rotations. Ancestors above the pelvis (an
  // "Armature" node, a root bone at the floor, unit scales) are baked into it.
  Rig rig;
  std::vector<int> sbu_to_rig;  // per SBU joint, in SBU order: the rig joint playing it
  // The joint each joint moves with: its parent, except for the bones a deform-only export
  // hangs from the armature (Rigify's DEF-thigh.L), which move with the body part they sit
  // on (DEF-spine). The pelvis is rig joint 0 unless such an export puts the armature above.
  std::vector<int> motion_parents;
  int pelvis = 0;
  // How the mapping was found ("hierarchy and rest pose", "names", either with "and your map"),
  // the spine (pelvis to chest) and neck (above the chest to the head) as rig joints, and the
  // rest pose's height in metres: what `reactgan rig` shows.
  std::string mapped_by;
  std::vector<int> spine, neck;
  std::vector<std::string> joint_sources;  // per SBU joint: declared, structure, names, your map
  float height_m = 0;
  int loose_bones = 0;  // bones a deform-only export hung from the armature, now attached
  // A game rig's IK feet, hands and poles hung from the root (rig joint, the SBU joint whose
  // bone it moves with): animated to where the foot, hand or knee goes.
  struct IkTarget {
    int joint, moves_with_sbu_joint;
  };
  std::vector<IkTarget> ik_targets;
  std::string source;       // the file, for messages
  float unit_scale = 1.0f;  // applied to the file's units to get metres
};

// Throws InputError naming the file: unreadable, no joints, joints that cannot be mapped
// (listing them), or hips that do not share a parent.
UserRig load_user_rig(const std::string& path, const JointMapOverride& overrides = {});

}  // namespace reactgan

#pragma once
// A user's character rig, read through Assimp from glTF/GLB, FBX, BVH or Collada (DAE),
// with its joints mapped onto SBU's 15 (by common names, or a JSON override).
#include <string>
#include <vector>

#include "joint_mapping.h"
#include "rig.h"

namespace reactgan {

struct UserRig {
  // The hierarchy from the pelvis down (the lowest common ancestor of the two hips), in
  // metres, with the file's bind pose as rest rotations. Ancestors above the pelvis (an
  // "Armature" node, a root bone at the floor, unit scales) are baked into it.
  Rig rig;
  std::vector<int> sbu_to_rig;  // per SBU joint, in SBU order: the rig joint playing it
  std::string source;           // the file, for messages
  float unit_scale = 1.0f;      // applied to the file's units to get metres
};

// Throws InputError naming the file: unreadable, no joints, joints that cannot be mapped
// (listing them), or hips that do not share a parent.
UserRig load_user_rig(const std::string& path, const JointMapOverride& overrides = {});

}  // namespace reactgan

#pragma once
// The humanoid a file declares, where it does: a VRM avatar names the node playing each human
// bone (VRM 0.x: extensions.VRM.humanoid.humanBones, a list of {bone, node}; VRM 1.0:
// extensions.VRMC_vrm.humanoid.humanBones, {bone: {node}}), and a glTF exporter may put the
// same in a node's extras ({"humanBone": "leftUpperArm"}, VRM's bone names). Where a file
// says which bone is the left upper arm, that is the mapping, with no guessing.
#include <map>
#include <string>

#include "retarget/skeleton_structure.h"

namespace reactgan {

struct DeclaredHumanoid {
  std::string format;                        // "VRM 0.x", "VRM 1.0", "glTF extras"; empty: none
  std::map<std::string, std::string> bones;  // VRM bone name ("leftUpperArm") -> node name
  bool empty() const { return bones.empty(); }
};

// VRM's bones as reactgan's joints: upper arm -> shoulder, lower arm -> elbow, hand, upper
// leg -> hip, lower leg -> knee, foot; head, neck; spine, chest and upper chest for the torso.
DeclaredJoints declared_joints(const DeclaredHumanoid& declared);

// The declaration in a glTF's JSON text (a .gltf, or the JSON chunk of a .glb or .vrm:
// rig_file_checks.h's check_rig_file returns it); empty when it declares nothing.
// Declarations that point at no node, or at a node whose name another node shares (the name
// would not say which), are left out. Throws InputError naming `source` when the JSON nests
// deeper than any glTF does.
DeclaredHumanoid declared_humanoid_in_gltf(const std::string& json_text,
                                           const std::string& source = "glTF");

}  // namespace reactgan

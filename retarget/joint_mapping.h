#pragma once
// Which joint of someone else's skeleton is which of SBU's 15, by common names: reactgan's
// own, Mixamo (mixamorig:LeftArm), CMU-style BVH (LeftUpLeg), Rigify/Blender (upper_arm.L),
// Unreal/MakeHuman-style (upperarm_l). Case and separators do not matter.
#include <map>
#include <string>
#include <vector>

namespace reactgan {

// SBU joint name ("left_shoulder") -> the name of the joint in someone's file that plays
// it ("upperarm_L"): overrides the automatic mapping joint by joint.
using JointMapOverride = std::map<std::string, std::string>;

// For each SBU joint (in SBU order), the index of the matching name in `names`. Throws
// InputError listing the SBU joints it could not find and the names it was given, or
// naming an override whose SBU joint or file joint does not exist.
std::vector<int> map_to_sbu_joints(const std::vector<std::string>& names, const std::string& source,
                                   const JointMapOverride& overrides = {});

// Sets mapping[j] (per SBU joint) to the joint of `names` the override names for it.
// Throws InputError naming an override whose SBU joint or file joint does not exist.
void apply_joint_map(const std::vector<std::string>& names, const std::string& source,
                     const JointMapOverride& overrides, std::vector<int>& mapping);

// A JSON object {"left_shoulder": "upperarm_L", ...}; throws InputError naming the file
// (and the entry) when it is not one.
JointMapOverride read_joint_map(const std::string& path);

}  // namespace reactgan

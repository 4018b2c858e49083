#pragma once
// Which joint of someone else's skeleton is which of SBU's 15, by common names: reactgan's
// own, Mixamo (mixamorig:LeftArm), CMU-style BVH (LeftUpLeg), Rigify/Blender (upper_arm.L),
// Unreal/MakeHuman-style (upperarm_l). Case and separators do not matter.
#include <string>
#include <vector>

namespace reactgan {

// For each SBU joint (in SBU order), the index of the matching name in `names`. Throws
// InputError listing the SBU joints it could not find and the names it was given.
std::vector<int> map_to_sbu_joints(const std::vector<std::string>& names,
                                   const std::string& source);

}  // namespace reactgan

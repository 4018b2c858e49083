#pragma once
// A BVH as input: the forward kinematics of its joints, mapped onto SBU's 15 by name, so a
// user's mocap can be character A.
#include "core/motion.h"
#include "exporters/bvh.h"

namespace reactgan {

// Positions in metres: a figure taller than 10 units is taken to be in centimetres (CMU,
// Mixamo) and scaled by 0.01. Throws InputError listing joints that cannot be mapped.
Motion sbu_motion_from_bvh(const BvhFile& bvh, const std::string& source);

}  // namespace reactgan

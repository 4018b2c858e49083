#pragma once
// BVH (Biovision hierarchy) read and write. One root per file: one file per character.
// Written as DESIGN.md's facts require: root OFFSET 0 0 0, all three rotation channels in
// Zrotation Xrotation Yrotation order, real End Site offsets, Frame Time with 8 decimals,
// MOTION values in exactly the depth-first order the hierarchy was written in. Units are
// metres, +Y up.
#include <string>

#include "retarget/rig.h"

namespace reactgan {

std::string format_bvh(const Rig& rig, const RigAnimation& animation);
void write_bvh(const std::string& path, const Rig& rig, const RigAnimation& animation);  // atomic

struct BvhFile {
  Rig rig;
  RigAnimation animation;
};
// Any channel order and subset; throws InputError naming the file and line.
BvhFile read_bvh(const std::string& path);
BvhFile parse_bvh(const std::string& text, const std::string& path);

// Z-X-Y Euler angles (degrees) of a rotation R = Rz * Rx * Ry, each of Z and Y chosen
// within 180 degrees of `previous` so animation curves do not jump.
Eigen::Vector3f zxy_degrees(const Eigen::Quaternionf& rotation, const Eigen::Vector3f& previous);

}  // namespace reactgan

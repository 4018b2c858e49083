#pragma once
// Motion of any skeleton as named joint positions, mapped onto SBU's 15 joints by the same
// name table rigs use (retarget/joint_mapping.h). This is what the Blender add-on writes
// when it samples an armature:
//   {"fps": 24, "joint_names": ["mixamorig:Hips", ...],
//    "frames": [[[x, y, z] per joint] per frame]}      (metres, +Y up)
#include <optional>
#include <string>

#include "core/motion.h"

namespace reactgan::pipeline {

// The motion, or nothing when the file is not a JSON object with "joint_names" and
// "frames" (the file is read once either way). Throws InputError naming the file for bad
// frame sizes or joints it cannot map.
std::optional<Motion> read_named_motion(const std::string& path, float fps);

}  // namespace reactgan::pipeline

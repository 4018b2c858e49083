#pragma once
// Motion of any skeleton as named joint positions, mapped onto SBU's 15 joints by the same
// name table rigs use (retarget/joint_mapping.h). This is what the Blender add-on writes
// when it samples an armature:
//   {"fps": 24, "joint_names": ["mixamorig:Hips", ...],
//    "frames": [[[x, y, z] per joint] per frame]}      (metres, +Y up)
#include <string>

#include "core/motion.h"

namespace reactgan::cli {

// True for a JSON object with "joint_names" and "frames" (read_named_motion's format).
bool is_named_motion_json(const std::string& path);
// Throws InputError naming the file: bad JSON, frame sizes, or joints it cannot map.
Motion read_named_motion(const std::string& path, float fps);

}  // namespace reactgan::cli

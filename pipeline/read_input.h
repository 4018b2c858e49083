#pragma once
// Reading a user's motion: the one entry point every command, batch and the Blender add-on's
// files go through. By what the file is:
//   .bvh                         any skeleton's mocap, mapped onto SBU's 15 joints by name
//                                (internal/bvh_motion.h): character A
//   .json with "joint_names"     any skeleton's named joint positions, as the Blender add-on
//                                samples an armature (internal/named_motion.h): character A
//   skeleton_pos.txt, .csv, .json of the 15 joints
//                                datasets/motion_io.h (an SBU file carries A and B)
// Errors are InputErrors naming the file and the place.
#include <string>

#include "core/interaction.h"

namespace reactgan::pipeline {

// fps: the frame rate of files that do not carry one (0: the format's default).
Interaction read_any_input(const std::string& path, float fps);

}  // namespace reactgan::pipeline

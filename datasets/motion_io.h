#pragma once
// A's motion from the files users have: SBU skeleton_pos.txt, CSV or JSON of 15-joint
// positions (metres, +Y up, SBU joint order); and reactions written back as SBU text or
// JSON.
#include <string>

#include "core/interaction.h"

namespace reactgan {

// By extension: .txt (SBU: A is the first character; B, when present, is kept as ground
// truth in the Interaction), .csv, .json. Throws InputError naming the file and line.
Interaction read_interaction_input(const std::string& path, float fps);

// CSV: one frame per line, 45 numbers (x,y,z per joint in SBU order), or 46 with a leading
// frame number; a first line that is not numeric is a header.
Motion read_motion_csv(const std::string& path, float fps);
// JSON: {"fps": 15, "frames": [[x,y,z, ...45], ...]} or frames as [[[x,y,z] x15], ...];
// an object with "a" (and "b") holding such frames is read as a pair.
Interaction read_interaction_json(const std::string& path, float fps);

// {"fps", "joint_names", "a": [[45 numbers] per frame], "b": ...} (atomic write).
void write_interaction_json(const std::string& path, const Interaction& interaction);

}  // namespace reactgan

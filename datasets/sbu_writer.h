#pragma once
// Writes interactions as SBU skeleton_pos.txt, the format read_sbu_file reads back.
#include <string>

#include "core/interaction.h"

namespace reactgan {

// The text of a skeleton_pos.txt for an interaction in world metres; frame numbers start
// at first_frame. A and B must have 15 joints and the same number of frames.
std::string format_sbu_text(const Interaction& interaction, int first_frame = 1);
// Atomic write (temp + rename) of format_sbu_text.
void write_sbu_file(const std::string& path, const Interaction& interaction, int first_frame = 1);

}  // namespace reactgan

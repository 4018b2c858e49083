#pragma once
// Writes an interaction's characters as animators' files: fits each onto the humanoid rig
// by IK and writes one BVH per character (BVH has one root per file).
#include <string>
#include <vector>

#include "core/interaction.h"

namespace reactgan::cli {

struct WrittenCharacter {
  std::string path;
  double mean_error_m = 0, max_error_m = 0;  // IK fit against the input positions
};

// out: "clip.bvh" writes clip_A.bvh and clip_B.bvh (B only when the interaction has one).
std::vector<WrittenCharacter> write_bvh_pair(const Interaction& interaction,
                                             const std::string& out);

}  // namespace reactgan::cli

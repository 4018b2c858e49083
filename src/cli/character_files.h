#pragma once
// Writes an interaction's characters as animators' files: fits each onto the humanoid rig
// by IK and writes one BVH per character (BVH has one root per file).
#include <string>
#include <vector>

#include "core/interaction.h"

namespace reactgan::cli {

struct WrittenCharacter {
  std::string path;
  std::string character;                     // "A" or "B"
  double mean_error_m = 0, max_error_m = 0;  // IK fit against the input positions
};

// out: "clip.bvh" writes clip_A.bvh and clip_B.bvh (B only when the interaction has one).
std::vector<WrittenCharacter> write_bvh_pair(const Interaction& interaction,
                                             const std::string& out);
// out: .glb or .gltf: both characters in one file (A red, B blue). Returns one entry per
// character, all with the same path.
std::vector<WrittenCharacter> write_gltf_file(const Interaction& interaction,
                                              const std::string& out);
// By extension: .bvh, .glb or .gltf. Throws InputError for others.
std::vector<WrittenCharacter> write_character_files(const Interaction& interaction,
                                                    const std::string& out);
bool is_character_format(const std::string& path);
// Like read_interaction_input, and also .bvh (a user's mocap as A).
Interaction read_any_input(const std::string& path, float fps);

}  // namespace reactgan::cli

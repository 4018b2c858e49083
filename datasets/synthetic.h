#pragma once
// Procedural two-person interactions in SBU's layout: the embedded default dataset, so
// that everything in reactgan runs without the real data.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/interaction.h"

namespace reactgan {

struct SynthOptions {
  uint64_t seed = 1;
  int sequences_per_class = 2;    // per set and class
  std::vector<int> classes;       // SBU class ids; empty means the paper's six
  std::vector<std::string> sets;  // empty means SBU's 21 official sets (so folds apply)
  float fps = 15.0f;
  int min_frames = 24;
  int max_frames = 46;
  float joint_jitter_m = 0.01f;     // Kinect-like per-frame noise, standard deviation
  float bone_length_noise = 0.02f;  // relative, per frame and segment
};

// One interaction in world metres, in Kinect camera coordinates (+Y up, depth along +Z,
// A on the image's left). Deterministic for (options.seed, set, label, sequence index).
Interaction synthesise_interaction(const SynthOptions& options, const std::string& set_name,
                                   int label, int sequence_index);

// Every sequence the options describe, sorted by set, class and sequence.
std::vector<Interaction> synthesise_dataset(const SynthOptions& options);

// Writes <root>/<set>/<class>/<seq>/skeleton_pos.txt for each interaction (atomically,
// file by file) plus a README.txt with the options. progress(done, total) after each file.
void write_sbu_dataset(const std::vector<Interaction>& interactions, const std::string& root,
                       const std::string& readme_text,
                       const std::function<void(int, int)>& progress = {});

std::string describe(const SynthOptions& options);

}  // namespace reactgan

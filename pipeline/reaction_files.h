#pragma once
// One input's reaction, from the file the user gave to the files they asked for: read A
// (any format read_any_input takes), find B's start state, react with the runtime model
// (runtime/reaction_pipeline.h), and write A and B as .txt (SBU layout), .json, .glb/.gltf,
// .bvh or .exr. What `reactgan react` does for one clip and batch react for each.
#include <cstdint>
#include <string>
#include <vector>

#include "core/interaction.h"
#include "datasets/actor_roles.h"
#include "model/runtime/reaction_pipeline.h"
#include "pipeline/character_files.h"

namespace reactgan::runtime {
class RuntimeGenerator;
struct GeneratorShape;
}  // namespace reactgan::runtime

namespace reactgan::pipeline {

struct ReactOptions {
  // B's start state: the first frame of B (or of the only character) in this file; empty:
  // the input's own recorded B, unless no_start.
  std::string start_file;
  Motion start_pose;  // start_file's first frame once load_start_pose has read it
  bool no_start = false;
  // A start in a rest pose (arms out and straight, core/rest_pose_start.h) is kept exactly as
  // posed, instead of starting from a natural standing pose and easing out of it.
  bool start_as_posed = false;
  bool truth = false;  // glTF: also show the input's recorded B in green
  float fps = 15.0f;   // of inputs that do not state one
  // actor_first: in an SBU-layout kick, push or punch whose second skeleton strikes, that
  // skeleton is A (as train reads SBU); recorded: the file's first skeleton is A.
  Roles roles = Roles::recorded;
  ExportOptions exporting;
  // Diverse reactions from a model with a sampler: 0 gives the one typical reaction (z = 0)
  // under the names asked for; K gives K reactions, sample k with z = reaction_noise(seed,
  // k), each output NAME.EXT written as NAME_k.EXT.
  int samples = 0;
  uint64_t seed = 1;
  std::vector<float> noise;  // z of this reaction (set per sample by sample_runs); empty: 0
};

// One reaction to make for an input: the options with its z, and where it goes.
struct SampleRun {
  int sample = 0;  // 1..K, or 0 for the deterministic reaction
  ReactOptions options;
  std::vector<std::string> outs;
};
// The reactions options.samples asks for, writing to outs (renamed per sample). Throws
// InputError when samples are asked of a model without a sampler.
std::vector<SampleRun> sample_runs(const runtime::GeneratorShape& shape,
                                   const ReactOptions& options,
                                   const std::vector<std::string>& outs);
// out/x.glb -> out/x_3.glb (the name of sample 3).
std::string sample_path(const std::string& path, int sample);

struct ReactedInput {
  Interaction interaction;  // A as read, B the reaction (world space)
  Motion recorded_b;        // the input's own B, when it had one
  runtime::WorldReaction reaction;
  // A start-conditioned model had no start for B (the input has no B, no --start): it
  // placed B where it learned B usually stands.
  bool placed_by_model = false;
  // B's start was a rest pose: the reaction started from a natural standing pose of its
  // proportions and eased out of the rest pose over its first frames.
  bool started_from_rest_pose = false;
  bool swapped = false;  // roles actor_first made the file's second skeleton A
};

// Reads start_file's start pose into start_pose, so that many inputs share one read.
void load_start_pose(ReactOptions& options);

// Throws InputError naming the input (or the start file) for anything wrong with them.
ReactedInput react_to_interaction(const runtime::RuntimeGenerator& model, Interaction input,
                                  const ReactOptions& options, bool with_attention = false);
// The input as react reads it (naming the file in any error; --truth needs a recorded B).
Interaction read_reaction_input(const std::string& input, const ReactOptions& options);
ReactedInput react_to_file(const runtime::RuntimeGenerator& model, const std::string& input,
                           const ReactOptions& options, bool with_attention = false);

// Formats reactions are written in, as --formats names them (batch react).
inline const std::vector<std::string> kReactionFormats = {"txt",  "json", "glb",
                                                          "gltf", "bvh",  "exr"};
bool is_reaction_format(const std::string& path);  // by extension, any case

// Writes an interaction to each of outs by its extension (.txt, .json, .glb/.gltf, .bvh,
// .exr), with exporting's contacts solved once for all.
std::vector<WrittenCharacter> write_interaction_files(const Interaction& interaction,
                                                      const std::vector<std::string>& outs,
                                                      const ExportOptions& exporting);

// Writes each of outs by its extension (.txt, .json, or a character format:
// write_character_files), with options.exporting's contacts solved once for all. Returns
// the files written (.txt and .json: one entry, with no IK error).
std::vector<WrittenCharacter> write_reaction(const ReactedInput& reacted,
                                             const std::vector<std::string>& outs,
                                             const ReactOptions& options);

// The attention map of a reaction as BASE.csv, BASE.png and BASE.exr (one of those
// extensions on base is dropped). Returns BASE.
std::string write_attention_files(const runtime::WorldReaction& reaction, const std::string& base);

}  // namespace reactgan::pipeline

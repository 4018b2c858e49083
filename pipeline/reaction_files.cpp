#include "pipeline/reaction_files.h"

#include <algorithm>
#include <filesystem>

#include "core/error.h"
#include "core/file_names.h"
#include "core/normalisation.h"
#include "core/rest_pose_start.h"
#include "datasets/motion_io.h"
#include "datasets/sbu_writer.h"
#include "exporters/attention_map.h"
#include "exporters/exr.h"
#include "model/runtime/reaction_noise.h"
#include "model/runtime/runtime_generator.h"
#include "pipeline/internal/input_errors.h"
#include "pipeline/read_input.h"

namespace reactgan::pipeline {

namespace {

// B's start state in world space (one frame), or an empty motion for none: the start
// file's (read by load_start_pose, or here), else the input's own recorded B unless
// no_start.
Motion start_state(const ReactOptions& options, const Interaction& input) {
  if (!options.start_file.empty()) {
    if (!options.start_pose.empty()) return options.start_pose;
    ReactOptions loaded = options;
    load_start_pose(loaded);
    return loaded.start_pose;
  }
  if (options.no_start || input.b.empty()) return Motion();
  return input.b.slice(0, 1);
}

}  // namespace

void load_start_pose(ReactOptions& options) {
  if (options.start_file.empty()) return;
  const Interaction source = read_any_input(options.start_file, options.fps);
  const Motion& character = source.b.empty() ? source.a : source.b;
  if (character.empty())
    throw InputError(options.start_file + ": no frames to take B's start from");
  options.start_pose = character.slice(0, 1);
}

ReactedInput react_to_interaction(const runtime::RuntimeGenerator& model, Interaction input,
                                  const ReactOptions& options, bool with_attention) {
  const runtime::GeneratorShape& shape = model.shape();
  if (input.a.joints != shape.joints)
    throw InputError(input.source_path + ": the model expects " + std::to_string(shape.joints) +
                     " joints");
  ReactedInput reacted;
  reacted.swapped = options.roles == Roles::actor_first && put_actor_first(input);
  Motion start = start_state(options, input);
  if (!start.empty() && start.joints != shape.joints)
    throw InputError((options.start_file.empty() ? input.source_path : options.start_file) +
                     ": B's start state needs " + std::to_string(shape.joints) + " joints");
  reacted.placed_by_model = shape.conditioned && start.empty();
  // The start as given, when it is a rest pose to ease out of.
  const Motion rest_pose = shape.conditioned && !options.start_as_posed
                               ? replace_rest_pose(start, shape.default_start)
                               : Motion();
  reacted.started_from_rest_pose = !rest_pose.empty();
  naming_input(input.source_path, [&] {
    reacted.reaction = runtime::react_in_world(model, input.a, start.empty() ? nullptr : &start,
                                               with_attention, &options.noise);
  });
  if (!rest_pose.empty())
    ease_out_of_rest_pose(reacted.reaction.b, rest_pose,
                          rest_pose_ease_frames(reacted.reaction.b.fps));
  reacted.recorded_b = std::move(input.b);
  input.b = reacted.reaction.b;
  reacted.interaction = std::move(input);
  return reacted;
}

Interaction read_reaction_input(const std::string& input, const ReactOptions& options) {
  Interaction interaction;
  naming_input(input, [&] {
    interaction = read_any_input(input, options.fps);
    if (interaction.source_path.empty()) interaction.source_path = input;  // errors name it
    if (options.truth && interaction.b.empty())
      throw InputError("--truth: " + input + " has no recorded B to show");
  });
  return interaction;
}

ReactedInput react_to_file(const runtime::RuntimeGenerator& model, const std::string& input,
                           const ReactOptions& options, bool with_attention) {
  return react_to_interaction(model, read_reaction_input(input, options), options, with_attention);
}

std::string sample_path(const std::string& path, int sample) {
  const std::filesystem::path file(path);
  return (file.parent_path() /
          (file.stem().string() + "_" + std::to_string(sample) + file.extension().string()))
      .string();
}

std::vector<SampleRun> sample_runs(const runtime::GeneratorShape& shape,
                                   const ReactOptions& options,
                                   const std::vector<std::string>& outs) {
  if (options.samples <= 0) return {{0, options, outs}};
  if (shape.noise_dims <= 0)
    throw InputError(
        "--samples: this model has no sampler, so it gives one reaction to each A; train one "
        "with `reactgan train --noise 16` to sample several");
  std::vector<SampleRun> runs;
  for (int k = 1; k <= options.samples; ++k) {
    SampleRun run{k, options, {}};
    run.options.noise = runtime::reaction_noise(shape.noise_dims, options.seed, k);
    for (const std::string& out : outs) run.outs.push_back(sample_path(out, k));
    runs.push_back(std::move(run));
  }
  return runs;
}

bool is_reaction_format(const std::string& path) {
  const std::string ext = lowercase_extension(path);
  return !ext.empty() && std::find(kReactionFormats.begin(), kReactionFormats.end(),
                                   ext.substr(1)) != kReactionFormats.end();
}

std::vector<WrittenCharacter> write_interaction_files(const Interaction& original,
                                                      const std::vector<std::string>& outs,
                                                      const ExportOptions& options) {
  const Interaction interaction = with_contacts(original, options);
  ExportOptions exporting = options;
  exporting.contacts = false;  // solved above, once for every format
  for (const std::string& out : outs) require_not_source(original, out);
  require_finite_motion(original.a, "A");
  require_finite_motion(original.b, "B");
  std::vector<WrittenCharacter> written;
  for (const std::string& out : outs) {
    const std::string ext = lowercase_extension(out);
    if (ext == ".txt") {
      write_sbu_file(out, interaction);
      written.push_back({out, "A and B"});
    } else if (ext == ".json") {
      write_interaction_json(out, interaction);
      written.push_back({out, "A and B"});
    } else {
      for (WrittenCharacter& file : write_character_files(interaction, out, exporting))
        written.push_back(std::move(file));
    }
  }
  return written;
}

std::vector<WrittenCharacter> write_reaction(const ReactedInput& reacted,
                                             const std::vector<std::string>& outs,
                                             const ReactOptions& options) {
  ExportOptions exporting = options.exporting;
  exporting.generated_b = true;
  if (options.truth && !reacted.recorded_b.empty()) exporting.ground_truth = &reacted.recorded_b;
  return write_interaction_files(reacted.interaction, outs, exporting);
}

std::string write_attention_files(const runtime::WorldReaction& reaction, const std::string& base) {
  std::filesystem::path stem(base);
  const std::string ext = lowercase_extension(base);
  if (ext == ".csv" || ext == ".png" || ext == ".exr") stem.replace_extension();
  // At the model's frame rate: rows and columns are the frames the model saw.
  write_attention_csv(stem.string() + ".csv", reaction.attention, reaction.attention_frames);
  write_attention_png(stem.string() + ".png", reaction.attention, reaction.attention_frames);
  write_attention_exr(stem.string() + ".exr", reaction.attention, reaction.attention_frames);
  return stem.string();
}

}  // namespace reactgan::pipeline

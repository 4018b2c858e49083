// reactgan react: B's reaction to A's motion, with a trained model: one clip, or every
// motion under folders and files (batch react).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "core/error.h"
#include "core/file_names.h"
#include "model/runtime/runtime_generator.h"
#include "pipeline/batch_react.h"
#include "pipeline/model_location.h"
#include "pipeline/reaction_files.h"
#include "src/cli/commands.h"
#include "src/cli/export_options.h"
#include "src/cli/progress.h"

namespace reactgan::cli {

namespace {

struct ReactCommandOptions {
  std::string model = pipeline::default_model_dir();
  std::vector<std::string> inputs;
  std::string out, attention, formats = "txt";
  int jobs = 0;
  pipeline::ReactOptions reacting;
};

// One input file to one named output file (--out FILE.EXT); else --out is a folder.
bool is_single(const ReactCommandOptions& options) {
  std::error_code error;
  return options.inputs.size() == 1 && !std::filesystem::is_directory(options.inputs[0], error) &&
         !lowercase_extension(options.out).empty() &&
         !std::filesystem::is_directory(options.out, error);
}

void warn_about_start(const runtime::GeneratorShape& shape, const ReactCommandOptions& options,
                      int placed_by_model) {
  if (placed_by_model == 1 && options.inputs.size() == 1)
    std::fprintf(stderr,
                 "no start state for B (the input has no B; give --start FILE): the model "
                 "places B where it learned B usually stands\n");
  else if (placed_by_model > 1)
    std::fprintf(stderr,
                 "%d inputs have no B to start from (give --start FILE): the model placed B "
                 "where it learned B usually stands\n",
                 placed_by_model);
  if (!shape.conditioned && !options.reacting.start_file.empty())
    std::fprintf(stderr,
                 "--start: this model is not start-conditioned (condition none); it places B "
                 "by itself\n");
}

void react_one(const runtime::RuntimeGenerator& model, const ReactCommandOptions& options) {
  const std::string& input = options.inputs[0];
  if (!pipeline::is_reaction_format(options.out))
    throw InputError(options.out + ": unknown output format '" + lowercase_extension(options.out) +
                     "'; use .txt (SBU), .json, .glb, .gltf, .bvh or .exr");
  const std::vector<pipeline::SampleRun> runs =
      pipeline::sample_runs(model.shape(), options.reacting, {options.out});
  const Interaction interaction = pipeline::read_reaction_input(input, options.reacting);
  for (const pipeline::SampleRun& run : runs) {
    const pipeline::ReactedInput reacted =
        pipeline::react_to_interaction(model, interaction, run.options, !options.attention.empty());
    if (run.sample <= 1) {
      warn_about_start(model.shape(), options, reacted.placed_by_model ? 1 : 0);
      if (reacted.started_from_rest_pose)
        std::fprintf(stderr,
                     "B's start is a rest pose (arms out): B starts from a natural standing "
                     "pose of its proportions, easing out of the rest pose over 0.6 s "
                     "(--start-as-posed keeps the pose)\n");
      if (reacted.swapped)
        std::printf("A is %s's second skeleton: it strikes (--roles actor-first)\n",
                    for_terminal(input).c_str());
      if (reacted.reaction.resampled)
        std::printf("resampled A from %g to the model's %g fps and B back\n",
                    reacted.interaction.a.fps, model.shape().fps);
    }
    for (const pipeline::WrittenCharacter& file :
         pipeline::write_reaction(reacted, run.outs, run.options))
      if (pipeline::is_character_format(file.path))
        std::printf("wrote %s: %s (IK error: mean %.1f mm)\n", for_terminal(file.path).c_str(),
                    file.character.c_str(), 1000 * file.mean_error_m);
    std::printf("reacted to %d frames of %s; wrote %s\n", reacted.interaction.a.frames,
                for_terminal(input).c_str(), for_terminal(run.outs[0]).c_str());
    if (!options.attention.empty()) {
      const std::string attention_base =
          run.sample > 0 ? pipeline::sample_path(options.attention, run.sample) : options.attention;
      const std::string base = pipeline::write_attention_files(reacted.reaction, attention_base);
      std::printf("attention map: %s.csv, %s.png, %s.exr\n", base.c_str(), base.c_str(),
                  base.c_str());
    }
  }
}

void react_many(const runtime::RuntimeGenerator& model, const ReactCommandOptions& options) {
  if (!options.attention.empty())
    throw InputError("--attention: only for one input and one output file");
  std::error_code error;
  if (pipeline::is_reaction_format(options.out) &&
      !std::filesystem::is_directory(options.out, error))
    throw InputError("--out " + options.out +
                     ": with several inputs or a folder, --out is the folder to write into; "
                     "choose the files' formats with --formats");
  pipeline::BatchReactRequest request;
  request.inputs = options.inputs;
  request.out_dir = options.out;
  request.formats = pipeline::parse_formats(options.formats, pipeline::kReactionFormats);
  request.jobs = options.jobs;
  request.reacting = options.reacting;
  std::unique_ptr<ProgressBar> bar;
  request.on_progress = [&bar](int done, int total) {
    if (!bar) bar = std::make_unique<ProgressBar>("reacting", total);
    bar->update(done);
  };
  const pipeline::BatchReactReport report = pipeline::react_batch(model, request);
  if (bar) bar->finish();
  warn_about_start(model.shape(), options, report.placed_by_model);
  std::printf("reacted to %d of %d sequences: %d files (%s) in %s (%.1f s)\n", report.reacted,
              report.inputs, report.files_written, options.formats.c_str(), options.out.c_str(),
              report.seconds);
  if (report.failures.empty()) return;
  std::printf("%zu failed (skipped; the rest were reacted to):\n", report.failures.size());
  for (const pipeline::InputFailure& failure : report.failures)
    std::printf("  %s: %s\n", for_terminal(failure.input).c_str(),
                for_terminal(failure.reason).c_str());
  throw InputError(std::to_string(report.failures.size()) + " of " + std::to_string(report.inputs) +
                   " inputs could not be reacted to (listed above)");
}

// One input to files, or a batch: the runtime model loaded once, the rig once.
void run_react(ReactCommandOptions& options) {
  options.model = pipeline::model_dir_named(options.model);
  pipeline::load_export_rig(options.reacting.exporting);
  const bool single = is_single(options);
  // The Eigen runtime: no LibTorch is needed to react (it matches LibTorch to 1e-5 m).
  const runtime::RuntimeGenerator model =
      runtime::RuntimeGenerator::load(pipeline::generator_weights(options.model));
  if (!options.attention.empty() && model.shape().generator != "part_attentive")
    throw InputError("--attention: this model's generator (" + model.shape().generator +
                     ") has no attention");
  if (single)
    react_one(model, options);
  else
    react_many(model, options);
}

}  // namespace

void add_react_command(CLI::App& app) {
  auto options = std::make_shared<ReactCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "react",
      "Synthesise B's reaction to A's motion with a trained model: one clip, or every motion "
      "under folders (batch: --input DIR... --out DIR --formats txt,glb)");
  command
      ->add_option(
          "--model", options->model,
          "model folder, or a shipped model's name: sbu (the default, trained on every SBU "
          "clip: the closest to the recorded person), sbu-lively (moves further and "
          "faster, nearer a person), sbu-sampler (variations: --samples), "
          "sbu-fold1-paper (the paper's model)")
      ->capture_default_str();
  command
      ->add_option("--input", options->inputs,
                   "A's motion: SBU skeleton_pos.txt, .csv or .json of 15 joints (metres), or "
                   ".bvh; or several files and folders (an SBU-layout dataset, or folders of "
                   "such files) to react to in one call")
      ->required();
  command
      ->add_option("--out", options->out,
                   "one input: where to write A and B: .txt (SBU layout), .json, .glb/.gltf "
                   "(both, rigged by IK), .bvh (FILE_A.bvh and FILE_B.bvh) or .exr (joint "
                   "textures). Several inputs or a folder: the folder to write into, mirroring "
                   "the inputs' folders (OUT/s01s02/05/001.txt)")
      ->required();
  command
      ->add_option("--formats", options->formats,
                   "batch: comma-separated formats to write per input: txt, json, glb, gltf, "
                   "bvh, exr")
      ->capture_default_str();
  command->add_option("--jobs", options->jobs, "batch: worker threads (0: one per core)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command->add_option("--attention", options->attention,
                      "also write the attention map as FILE.csv, FILE.png and FILE.exr (float)");
  command->add_option("--start", options->reacting.start_file,
                      "B's start state: the first frame of B (or of the only character) in any "
                      "file --input takes; default: the input's own B, when it has one");
  command->add_flag("--no-start", options->reacting.no_start,
                    "ignore the input's recorded B: the model places B by itself");
  command->add_flag("--start-as-posed", options->reacting.start_as_posed,
                    "start exactly from a start in a rest pose (T- or A-pose, arms out); by "
                    "default B then starts from a natural standing pose of its proportions, "
                    "easing out of the rest pose over 0.6 s");
  command
      ->add_option("--samples", options->reacting.samples,
                   "K different reactions from a model trained with --noise, written as "
                   "NAME_1.EXT ... NAME_K.EXT (default: the one typical reaction, as named)")
      ->check(CLI::Range(1, 1000));
  command
      ->add_option("--seed", options->reacting.seed,
                   "which K reactions --samples gives: the same seed gives the same ones")
      ->capture_default_str();
  command
      ->add_option_function<std::string>(
          "--roles",
          [options](const std::string& name) { options->reacting.roles = roles_from_name(name); },
          "who is A in an SBU kick, push or punch (.../sAAsBB/03/NNN/skeleton_pos.txt): "
          "recorded (the file's first skeleton, default) or actor-first (whoever strikes, as "
          "train reads SBU: in 55 of its 119 strikes the second skeleton does)")
      ->check(CLI::IsMember({"recorded", "actor-first"}));
  command->add_flag("--truth", options->reacting.truth,
                    "glTF: also show the input's recorded B (when it has one) in green");
  add_export_options(*command, options->reacting.exporting);
  command->add_option("--fps", options->reacting.fps, "frame rate of inputs that do not state one")
      ->check(CLI::Range(0.1f, 10000.0f))
      ->capture_default_str();
  command->callback([options] { run_react(*options); });
}

}  // namespace reactgan::cli

// reactgan synth: write a synthetic interaction dataset in the SBU layout.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <memory>

#include "core/error.h"
#include "datasets/sbu_format.h"
#include "datasets/synthetic.h"
#include "src/cli/commands.h"
#include "src/cli/progress.h"

namespace reactgan::cli {

namespace {
std::vector<int> parse_classes(const std::vector<std::string>& names) {
  std::vector<int> ids;
  for (const std::string& name : names) {
    const int id = sbu_format::class_id_from_name(name);
    if (id == 0 || id == 1 || id == 2)
      throw InputError("--classes: '" + name +
                       "' is not a class the generator makes; use kick, push, "
                       "punch, hug, shake, exchange (or 03..08)");
    ids.push_back(id);
  }
  return ids;
}

// Refuses to mix a new dataset into a folder that already holds something else.
void require_empty_or_forced(const std::string& out, bool force) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (!fs::exists(out, error)) return;
  if (!fs::is_directory(out, error)) throw InputError(out + ": exists and is not a folder");
  if (!fs::is_empty(out, error) && !force)
    throw InputError(out +
                     ": folder is not empty; choose another --out or pass --force to write "
                     "into it (files of the same name are replaced)");
}
}  // namespace

void add_synth_command(CLI::App& app) {
  struct Options {
    SynthOptions synth;
    std::string out;
    std::vector<std::string> classes;
    bool force = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command =
      app.add_subcommand("synth",
                         "Write a synthetic two-person interaction dataset in the SBU layout "
                         "(kick, push, punch, hug, shake hands, exchange object)");
  command->add_option("--out", options->out, "folder to write the dataset into")->required();
  command
      ->add_option("--seed", options->synth.seed, "random seed; the same seed gives the same files")
      ->capture_default_str();
  command
      ->add_option("--per-class", options->synth.sequences_per_class, "sequences per set and class")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command->add_option("--classes", options->classes, "classes to make (default: all six)")
      ->delimiter(',');
  command->add_option("--fps", options->synth.fps, "frame rate")
      ->check(CLI::Range(0.1f, 10000.0f))
      ->capture_default_str();
  command->add_option("--min-frames", options->synth.min_frames, "shortest sequence")
      ->check(CLI::Range(2, 10000))
      ->capture_default_str();
  command->add_option("--max-frames", options->synth.max_frames, "longest sequence")
      ->check(CLI::Range(2, 10000))
      ->capture_default_str();
  command
      ->add_option("--jitter", options->synth.joint_jitter_m,
                   "Kinect-like joint noise, metres (sd)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command->add_flag("--force", options->force, "write into a folder that is not empty");
  command->callback([options] {
    options->synth.classes = parse_classes(options->classes);
    require_empty_or_forced(options->out, options->force);
    const std::vector<Interaction> interactions = synthesise_dataset(options->synth);
    ProgressBar bar("writing", static_cast<long>(interactions.size()));
    write_sbu_dataset(interactions, options->out, describe(options->synth),
                      [&bar](int done, int) { bar.update(done); });
    bar.finish();
    std::printf("wrote %zu sequences to %s\n", interactions.size(), options->out.c_str());
  });
}

}  // namespace reactgan::cli

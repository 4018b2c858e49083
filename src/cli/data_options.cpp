#include "src/cli/data_options.h"

#include <CLI/CLI.hpp>
#include <cstdio>

namespace reactgan::cli {

void add_data_source_options(CLI::App& command, DataSource& source) {
  command.add_option("--data", source.data_dir,
                     "SBU-layout dataset folder (<set>/<class>/<seq>/skeleton_pos.txt); "
                     "without it, the embedded synthetic dataset");
  command.add_option("--seed", source.seed, "seed of the synthetic dataset")->capture_default_str();
  command.add_option("--per-class", source.per_class, "synthetic sequences per set and class")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command.add_option("--fps", source.fps, "frame rate (SBU states none; its Kinect ran at 15)")
      ->check(CLI::Range(0.1f, 10000.0f))
      ->capture_default_str();
}

void add_roles_option(CLI::App& command, std::optional<Roles>& roles, const char* default_said) {
  command
      .add_option_function<std::string>(
          "--roles", [&roles](const std::string& name) { roles = roles_from_name(name); },
          std::string("who is A in the data's strikes: actor-first (whoever kicks, pushes or "
                      "punches; in SBU the second skeleton does in 55 of 119 strikes) or "
                      "recorded (the files' first skeleton, as the paper has it); default: ") +
              default_said)
      ->check(CLI::IsMember({"recorded", "actor-first"}));
}

void add_split_options(CLI::App& command, SplitOptions& split) {
  command
      .add_option("--fold", split.fold,
                  "official SBU fold held out for testing (1-5); 0: none, every clip trains (the "
                  "model users get; its held-out scores come from crossval)")
      ->check(CLI::Range(0, 5))
      ->capture_default_str();
  command.add_option("--loso", split.subject, "leave this subject (1-7) out instead of a fold")
      ->check(CLI::PositiveNumber);
  command
      .add_option("--classes", split.classes,
                  "classes to use, e.g. kick,push,punch (default: kick, push, punch, hug, shake "
                  "hands, exchange, "
                  "as far as the data holds them)")
      ->delimiter(',');
  add_validation_option(command, split);
}

void add_validation_option(CLI::App& command, SplitOptions& split) {
  command
      .add_option("--validation-every", split.validation_every,
                  "every Nth training clip of each class validates (it chooses the epoch "
                  "saved) instead of training; 0: every training clip trains and the epoch "
                  "with the lowest training L1 is saved")
      ->check(CLI::Range(0, 1000))
      ->check(CLI::Validator(
          [](const std::string& value) -> std::string {
            return value == "1" ? "1 would leave nothing to train: give 0 (no validation) or 2 "
                                  "or more"
                                : "";
          },
          "", "not 1"))
      ->capture_default_str();
}

ExperimentData load_experiment(const DataSource& source, const SplitOptions& split) {
  ExperimentData data = prepare_experiment(source, split);
  for (const BadFile& bad : data.skipped) std::fprintf(stderr, "skipped %s\n", bad.reason.c_str());
  return data;
}

}  // namespace reactgan::cli

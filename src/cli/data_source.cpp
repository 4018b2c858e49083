#include "cli/data_source.h"

#include <CLI/CLI.hpp>

#include "datasets/synthetic.h"

namespace reactgan::cli {

std::string DataSource::describe() const {
  if (!data_dir.empty()) return data_dir;
  return "synthetic default (seed " + std::to_string(seed) + ", " + std::to_string(per_class) +
         " per set and class)";
}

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

DatasetScan load_data_source(const DataSource& source) {
  if (!source.data_dir.empty()) return scan_sbu_dataset(source.data_dir, source.fps);
  SynthOptions options;
  options.seed = source.seed;
  options.sequences_per_class = source.per_class;
  options.fps = source.fps;
  DatasetScan scan;
  scan.root = source.describe();
  scan.interactions = synthesise_dataset(options);
  return scan;
}

}  // namespace reactgan::cli

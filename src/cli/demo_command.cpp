// reactgan demo: the whole pipeline on the embedded synthetic default.
#include <CLI/CLI.hpp>
#include <cmath>
#include <filesystem>
#include <memory>

#include "cli/commands.h"
#include "cli/progress.h"
#include "cli/summary_table.h"
#include "core/normalisation.h"
#include "datasets/sbu_reader.h"
#include "datasets/synthetic.h"

namespace reactgan::cli {

namespace {

// How far the loaded data is from what was generated: the text round trip's error.
double max_round_trip_error(const std::vector<Interaction>& written,
                            const std::vector<Interaction>& read) {
  double worst = 0.0;
  for (size_t i = 0; i < written.size() && i < read.size(); ++i)
    for (size_t k = 0; k < written[i].a.positions.size(); ++k) {
      worst = std::max(worst, double(std::abs(written[i].a.positions[k] - read[i].a.positions[k])));
      worst = std::max(worst, double(std::abs(written[i].b.positions[k] - read[i].b.positions[k])));
    }
  return worst;
}

void print_normalisation_report(std::vector<Interaction> interactions) {
  int in_front = 0;
  double distance = 0.0;
  for (Interaction& interaction : interactions) {
    normalise(interaction);
    const Eigen::Vector3f b = pelvis(interaction.b, 0);
    if (b.z() > 0.0f) ++in_front;
    distance += std::hypot(b.x(), b.z());
  }
  const double n = static_cast<double>(interactions.size());
  std::printf("normalised (A faces +Z, A's hip centre at the origin at frame 0):\n");
  std::printf("  B in front of A at frame 0: %d of %zu (%.1f%%)\n", in_front, interactions.size(),
              100.0 * in_front / n);
  std::printf("  mean A-B ground distance at frame 0: %.2f m\n", distance / n);
}

}  // namespace

void add_demo_command(CLI::App& app) {
  struct Options {
    std::string out = "reactgan-demo";
    uint64_t seed = 1;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "demo",
      "Run the pipeline on the embedded synthetic dataset: synthesise, write, load back, "
      "normalise and summarise");
  command->add_option("--out", options->out, "folder the demo writes into")->capture_default_str();
  command->add_option("--seed", options->seed, "seed of the synthetic dataset")
      ->capture_default_str();
  command->callback([options] {
    namespace fs = std::filesystem;
    SynthOptions synth;
    synth.seed = options->seed;
    synth.sequences_per_class = 1;
    const std::string data_dir = (fs::path(options->out) / "data").string();

    std::printf("1. synthesising interactions (seed %llu)\n",
                static_cast<unsigned long long>(synth.seed));
    const std::vector<Interaction> generated = synthesise_dataset(synth);
    ProgressBar bar("   writing", static_cast<long>(generated.size()));
    write_sbu_dataset(generated, data_dir, describe(synth),
                      [&bar](int done, int) { bar.update(done); });
    bar.finish();

    std::printf("2. loading %s back\n", data_dir.c_str());
    const DatasetScan scan = scan_sbu_dataset(data_dir, synth.fps);
    std::printf("   %zu sequences read, %zu bad files, text round trip within %.2g m\n",
                scan.interactions.size(), scan.bad_files.size(),
                max_round_trip_error(generated, scan.interactions));

    std::printf("3. ");
    print_normalisation_report(scan.interactions);
    std::printf("4. summary\n");
    print_dataset_summary(scan, false, stdout);
  });
}

}  // namespace reactgan::cli

// reactgan demo: the whole pipeline on the embedded synthetic default.
#include <CLI/CLI.hpp>
#include <cmath>
#include <filesystem>
#include <memory>

#include "core/normalisation.h"
#include "datasets/motion_io.h"
#include "datasets/sbu_reader.h"
#include "datasets/synthetic.h"
#include "model/train/evaluation.h"
#include "model/train/trainer.h"
#include "pipeline/reaction_files.h"
#include "src/cli/commands.h"
#include "src/cli/data_options.h"
#include "src/cli/model_options.h"
#include "src/cli/progress.h"
#include "src/cli/summary_table.h"
#include "src/cli/training_commands.h"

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

struct DemoOptions {
  std::string out = "reactgan-demo";
  uint64_t seed = 1;
  // 80: the synthetic set's validation AFD first passes its epoch-1 value (a B that barely
  // moves, close to "still") near epoch 50; with 40 the demo chose the epoch-1 model and
  // showed a B that does nothing (test AFD 0.066 against still's 0.047; 80 epochs: ~0.03).
  int epochs = 80;
  std::string preset = "sbu";
  ClassifierOptions classifier;
};

// 1. The synthetic dataset, written in the SBU layout into data_dir; returns what it wrote.
std::vector<Interaction> synthesise_into(const DemoOptions& options, const std::string& data_dir) {
  SynthOptions synth;
  synth.seed = options.seed;
  synth.sequences_per_class = 1;

  std::printf("1. synthesising interactions (seed %llu)\n",
              static_cast<unsigned long long>(synth.seed));
  const std::vector<Interaction> generated = synthesise_dataset(synth);
  ProgressBar bar("   writing", static_cast<long>(generated.size()));
  write_sbu_dataset(generated, data_dir, describe(synth),
                    [&bar](int done, int) { bar.update(done); });
  bar.finish();
  return generated;
}

// 2-4. The dataset read back, checked against what was written, and summarised.
void load_back(const std::string& data_dir, const std::vector<Interaction>& generated) {
  std::printf("2. loading %s back\n", data_dir.c_str());
  const DatasetScan scan = scan_sbu_dataset(data_dir, SynthOptions{}.fps);
  std::printf("   %zu sequences read, %zu bad files, text round trip within %.2g m\n",
              scan.interactions.size(), scan.bad_files.size(),
              max_round_trip_error(generated, scan.interactions));

  std::printf("3. ");
  print_normalisation_report(scan.interactions);
  std::printf("4. summary\n");
  print_dataset_summary(scan, false, stdout);
}

// 5. The reactive GAN trained on the data's training folds; returns the model's folder.
std::string train_demo_model(const DemoOptions& options, const DataSource& source,
                             const ExperimentData& data) {
  namespace fs = std::filesystem;
  std::printf("5. training the reactive GAN (%s preset, %d epochs): %s\n", options.preset.c_str(),
              options.epochs, data.description.c_str());
  TrainRequest request;
  ModelOptions model_options;  // train's defaults: B's start state, residual decoding
  model_options.preset = options.preset;
  request.config = make_model_config(model_options, source);
  request.config.class_ids = data.class_ids;
  request.model_dir = (fs::path(options.out) / "model").string();
  request.epochs = options.epochs;
  ProgressBar training("   training", options.epochs);
  request.on_epoch = [&training](const EpochReport& report) {
    char detail[128];
    std::snprintf(detail, sizeof detail, "L1 %.3f  val AFD %.4f", report.l1, report.validation_afd);
    training.update(report.epoch, detail);
  };
  const TrainResult trained = train_reaction_gan(request, data.train, data.validation);
  training.finish();
  std::printf("   model: %s (best validation AFD %.4f at epoch %d)\n", request.model_dir.c_str(),
              trained.best_validation_afd, trained.best_epoch);
  return request.model_dir;
}

// 6. Reactions to the first held-out sequences, as .json, .glb and a BVH pair each.
void write_demo_reactions(const ReactionModel& model, const ExperimentData& data,
                          const std::string& out) {
  namespace fs = std::filesystem;
  const fs::path reactions = fs::path(out) / "reactions";
  int written = 0;
  for (const Interaction& held_out : data.test) {
    if (written == 6) break;
    Interaction reacted = held_out;
    const Motion start = held_out.b.slice(0, 1);  // B stands where it stood
    reacted.b = model.react(held_out.a, &start).b;
    const std::string name =
        held_out.set_name + "_" + std::to_string(held_out.label) + "_" + held_out.sequence;
    const fs::path stem = reactions / name;  // name.json, name.glb, name_A.bvh, name_B.bvh
    pipeline::write_interaction_files(
        reacted, {stem.string() + ".json", stem.string() + ".glb", stem.string() + ".bvh"}, {});
    ++written;
  }
  std::printf(
      "6. reacted to held-out fold-1 sequences; %d written to %s (.json, .glb and _A/_B.bvh per "
      "character)\n",
      written, reactions.c_str());
}

}  // namespace

void add_demo_command(CLI::App& app) {
  auto options = std::make_shared<DemoOptions>();
  CLI::App* command = app.add_subcommand("demo", std::string(training_command_description("demo")));
  command->add_option("--out", options->out, "folder the demo writes into")->capture_default_str();
  command->add_option("--seed", options->seed, "seed of the synthetic dataset")
      ->capture_default_str();
  command
      ->add_option("--epochs", options->epochs,
                   "training epochs (about 0.4 s each with the sbu preset on two cores)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  add_preset_option(*command, options->preset);
  options->classifier.units = 128;
  options->classifier.epochs = 20;
  add_classifier_options(*command,
                         options->classifier);  // demo default: a smaller, faster classifier
  command->callback([options] {
    const std::string data_dir = (std::filesystem::path(options->out) / "data").string();
    load_back(data_dir, synthesise_into(*options, data_dir));
    DataSource source;
    source.data_dir = data_dir;
    source.seed = options->seed;
    const ExperimentData data = load_experiment(source, SplitOptions{});
    const ReactionModel model = ReactionModel::load(train_demo_model(*options, source, data));
    write_demo_reactions(model, data, options->out);
    options->classifier.seed = options->seed;
    std::printf(
        "7. evaluation on the %zu held-out sequences (AFD in m^2, as the paper reports it)\n",
        data.test.size());
    const EvaluationReport report =
        evaluate_model(model, data.all_training(), data.test, options->classifier);
    std::printf("%s\n%s\n%s", report.to_table().c_str(), report.contacts_table().c_str(),
                report.reaction_table().c_str());
  });
}

}  // namespace reactgan::cli

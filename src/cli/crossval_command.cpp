// reactgan crossval: train and evaluate every held-out unit of a split (the five official
// folds, or leave-one-subject-out as the paper does), keep each unit's model, resume an
// interrupted run, and report per unit and class with the mean and std over units.
#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "core/atomic_file.h"
#include "core/error.h"
#include "model/train/crossval_report.h"
#include "model/train/evaluation.h"
#include "model/train/reaction_model.h"
#include "src/cli/commands.h"
#include "src/cli/crossval_charts.h"
#include "src/cli/data_options.h"
#include "src/cli/model_options.h"
#include "src/cli/training_commands.h"
#include "src/cli/training_progress.h"

namespace reactgan::cli {

namespace fs = std::filesystem;

namespace {

struct CrossvalOptions {
  DataSource source;
  std::optional<Roles> roles;  // --roles; unset: training_roles()
  SplitOptions split;
  ModelOptions model;
  ClassifierOptions classifier;
  std::string out, split_kind = "folds";
  std::vector<int> only;
  int epochs = kDefaultEpochs;
};

// A unit's evaluation, written last: its presence says the unit is finished.
constexpr const char* kUnitReport = "eval.json";

std::vector<int> units_of(const CrossvalOptions& o) {
  if (!o.only.empty()) return o.only;
  const int count = o.split_kind == "loso" ? 7 : 5;
  std::vector<int> units;
  for (int k = 1; k <= count; ++k) units.push_back(k);
  return units;
}

// Trains (or resumes) and evaluates one held-out unit into dir; false when interrupted.
bool run_unit(const CrossvalOptions& o, int unit, const fs::path& dir, nlohmann::json& eval) {
  SplitOptions split = o.split;
  (o.split_kind == "loso" ? split.subject : split.fold) = unit;
  const bool resume = fs::exists(dir / "checkpoint.pt");
  DataSource source = o.source;
  if (resume) source.roles = resumed_roles(o.roles, dir.string());  // as the unit began
  const ExperimentData data = load_experiment(source, split);
  std::printf("data: %s\n", data.description.c_str());
  TrainRequest request;
  request.config = make_model_config(o.model, source);
  request.config.class_ids = data.class_ids;
  request.model_dir = dir.string();
  request.epochs = o.epochs;
  request.resume = resume;
  request.stop = interrupt_flag();
  TrainingProgress progress("training");
  request.on_epoch = [&](const EpochReport& report) { progress(report); };
  const TrainResult trained = train_reaction_gan(request, data.train, data.validation);
  progress.finish();
  if (trained.interrupted) return false;
  const ReactionModel model = ReactionModel::load(dir.string());
  ClassifierOptions classifier = o.classifier;
  classifier.seed = o.source.seed;
  // One cache for every unit (and, given --classifier-cache, for other candidates' runs).
  classifier.cache_dir =
      classifier_cache_dir(o.classifier.cache_dir, (fs::path(o.out) / "classifiers").string());
  const EvaluationReport report = evaluate_model(
      model, data.all_training(), data.test, classifier,
      [](const std::string& stage) { std::fprintf(stderr, "%s...\n", stage.c_str()); });
  std::printf("%s\n%s", report.to_table().c_str(), report.reaction_table().c_str());
  write_file_atomically((dir / kUnitReport).string(), report.to_json());
  eval = nlohmann::json::parse(report.to_json());
  return true;
}

// Trains and evaluates every unit not finished in an earlier run, then writes the report
// and its charts.
void run_crossval(const CrossvalOptions& o) {
  if (o.split_kind == "folds")
    for (int unit : o.only)
      if (unit > 5) throw InputError("--only: folds are 1-5");
  const fs::path out(o.out);
  fs::create_directories(out);
  const std::string unit_name = o.split_kind == "loso" ? "subject" : "fold";
  std::vector<CrossvalUnit> units;
  std::vector<std::string> unit_dirs;
  catch_interrupts(true);
  const std::vector<int> wanted = units_of(o);
  for (size_t k = 0; k < wanted.size(); ++k) {
    const int unit = wanted[k];
    const fs::path dir = out / (unit_name + "-" + std::to_string(unit));
    std::printf("== %s %d (%zu of %zu): %s\n", unit_name.c_str(), unit, k + 1, wanted.size(),
                dir.c_str());
    CrossvalUnit done{unit, {}};
    if (fs::exists(dir / kUnitReport)) {
      done.eval = read_unit_report((dir / kUnitReport).string());
      std::printf("finished in an earlier run\n");
    } else if (!run_unit(o, unit, dir, done.eval)) {
      catch_interrupts(false);
      std::printf("interrupted: run the same command again to resume %s %d\n", unit_name.c_str(),
                  unit);
      return;
    }
    units.push_back(std::move(done));
    unit_dirs.push_back(dir.string());
  }
  catch_interrupts(false);
  const nlohmann::json report = crossval_report(o.split_kind, units);
  const std::string markdown = crossval_markdown(report);
  write_file_atomically((out / "report.json").string(), report.dump(2) + "\n");
  write_file_atomically((out / "report.md").string(), markdown);
  std::string charts;
  for (const std::string& path : write_crossval_charts(report, unit_dirs, o.out))
    charts += (charts.empty() ? "" : ", ") + path;
  std::printf("\n%s\nreport: %s, %s\ncharts: %s\n", markdown.c_str(), (out / "report.json").c_str(),
              (out / "report.md").c_str(), charts.c_str());
}

}  // namespace

void add_crossval_command(CLI::App& app) {
  auto options = std::make_shared<CrossvalOptions>();
  CLI::App* command =
      app.add_subcommand("crossval", std::string(training_command_description("crossval")));
  add_data_source_options(*command, options->source);
  add_roles_option(*command, options->roles, "actor-first; --paper: recorded");
  add_model_options(*command, options->model);
  add_classifier_options(*command, options->classifier);
  command
      ->add_option("--out", options->out,
                   "folder for OUT/fold-K/ (or OUT/subject-K/) and the report")
      ->required();
  command
      ->add_option("--split", options->split_kind,
                   "folds: SBU's five official folds; loso: leave one subject out (1-7), "
                   "the paper's protocol")
      ->check(CLI::IsMember({"folds", "loso"}))
      ->capture_default_str();
  command->add_option("--only", options->only, "only these units (e.g. --only 1 3)")
      ->check(CLI::Range(1, 7));
  command
      ->add_option("--classes", options->split.classes,
                   "classes to use, e.g. kick,push,punch (default: as far as the data holds "
                   "the paper's six)")
      ->delimiter(',');
  add_validation_option(*command, options->split);
  command->add_option("--epochs", options->epochs, "epochs per unit")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command->callback([options] {
    options->source.roles = training_roles(options->roles, options->model);
    run_crossval(*options);
  });
}

}  // namespace reactgan::cli

// reactgan eval: the paper's evaluation on held-out sets.
#include <CLI/CLI.hpp>
#include <memory>

#include "cli/commands.h"
#include "cli/experiment_data.h"
#include "cli/model_options.h"
#include "core/atomic_file.h"
#include "train/evaluation.h"

namespace reactgan::cli {

void add_eval_command(CLI::App& app) {
  struct Options {
    DataSource source;
    SplitOptions split;
    std::string model, report;
    ClassifierOptions classifier;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand("eval",
                                         "Evaluate a model on the held-out fold: AFD, MPJPE, "
                                         "nearest-neighbour baseline, classifier accuracy");
  command->add_option("--model", options->model, "model folder")->required();
  add_data_source_options(*command, options->source);
  add_split_options(*command, options->split);
  command->add_option("--report", options->report, "write the report as JSON here");
  add_classifier_options(*command, options->classifier);
  command->callback([options] {
    const ReactionModel model = ReactionModel::load(options->model);
    if (options->split.classes.empty())
      for (int id : model.config().class_ids) options->split.classes.push_back(std::to_string(id));
    const ExperimentData data = prepare_experiment(options->source, options->split);
    std::printf("data: %s\n", data.description.c_str());
    options->classifier.seed = options->source.seed;
    const EvaluationReport report = evaluate_model(
        model, data.all_training(), data.test, options->classifier,
        [](const std::string& stage) { std::fprintf(stderr, "%s...\n", stage.c_str()); });
    std::printf("%s\n%s", report.to_table().c_str(), report.contacts_table().c_str());
    if (!options->report.empty()) {
      write_file_atomically(options->report, report.to_json());
      std::printf("report: %s\n", options->report.c_str());
    }
  });
}

}  // namespace reactgan::cli

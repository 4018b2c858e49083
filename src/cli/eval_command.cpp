// reactgan eval: the paper's evaluation on held-out sets.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <memory>

#include "core/atomic_file.h"
#include "model/train/evaluation.h"
#include "pipeline/model_location.h"
#include "retarget/contact_solver.h"
#include "src/cli/commands.h"
#include "src/cli/data_options.h"
#include "src/cli/model_options.h"
#include "src/cli/training_commands.h"

namespace reactgan::cli {

namespace {
ReactionRefiner contact_refiner(bool enabled, float reach, float approach) {
  if (!enabled) return {};
  ContactOptions contact;
  contact.hand_reach_m = reach;
  contact.hand_approach_m = std::max(approach, reach);
  return [contact](const Motion& a, const Motion& b) { return solve_contacts(a, b, contact); };
}

struct EvalOptions {
  DataSource source;
  std::optional<Roles> roles;  // --roles; unset: the model's
  SplitOptions split;
  std::string model, report;
  ClassifierOptions classifier;
  bool contacts = false;
  float contact_reach = 0.25f, contact_approach = 0.6f;
  SampleRequest sampling;
};

// The model scored on the held-out sets: the tables, and the JSON report when asked.
void run_eval(EvalOptions& o) {
  o.model = pipeline::model_dir_named(o.model);
  const ReactionModel model = ReactionModel::load(o.model);
  o.source.roles = o.roles.value_or(roles_from_name(model.config().roles));
  if (o.split.classes.empty())
    for (int id : model.config().class_ids) o.split.classes.push_back(std::to_string(id));
  const ExperimentData data = load_experiment(o.source, o.split);
  std::printf("data: %s\n", data.description.c_str());
  o.classifier.seed = o.source.seed;
  o.classifier.cache_dir = classifier_cache_dir(
      o.classifier.cache_dir, (std::filesystem::path(o.model) / "classifiers").string());
  const EvaluationReport report = evaluate_model(
      model, data.all_training(), data.test, o.classifier,
      [](const std::string& stage) { std::fprintf(stderr, "%s...\n", stage.c_str()); },
      contact_refiner(o.contacts, o.contact_reach, o.contact_approach), o.sampling);
  if (o.sampling.samples > 0 && model.config().noise_dims == 0)
    std::fprintf(stderr,
                 "--samples: this model has no sampler; it was scored on its one "
                 "reaction per A\n");
  std::printf("%s\n%s\n%s", report.to_table().c_str(), report.contacts_table().c_str(),
              report.reaction_table().c_str());
  if (!o.report.empty()) {
    write_file_atomically(o.report, report.to_json());
    std::printf("report: %s\n", o.report.c_str());
  }
}

}  // namespace

void add_eval_command(CLI::App& app) {
  auto options = std::make_shared<EvalOptions>();
  CLI::App* command = app.add_subcommand("eval", std::string(training_command_description("eval")));
  command
      ->add_option("--model", options->model,
                   "model folder, or a shipped model's name (sbu, sbu-lively, sbu-fold1, ...)")
      ->required();
  add_data_source_options(*command, options->source);
  add_roles_option(*command, options->roles, "the roles the model was trained on");
  add_split_options(*command, options->split);
  command->add_option("--report", options->report, "write the report as JSON here");
  add_classifier_options(*command, options->classifier);
  command->add_flag("--contacts", options->contacts,
                    "score B after the contact solver that react --contacts applies (hands meet "
                    "within --contact-reach, feet on the floor)");
  command
      ->add_option("--contact-approach", options->contact_approach, "see react --contact-approach")
      ->capture_default_str();
  command->add_option("--contact-reach", options->contact_reach, "see react --contact-reach")
      ->capture_default_str();
  command
      ->add_option("--samples", options->sampling.samples,
                   "for a model with a sampler (train --noise): reactions per A to score "
                   "(best-of-K AFD, APD, multimodality; default 5)")
      ->check(CLI::Range(1, 1000));
  command
      ->add_option("--sample-seed", options->sampling.seed,
                   "which samples: react --samples K --seed S gives the same reactions")
      ->capture_default_str();
  command->callback([options] { run_eval(*options); });
}

}  // namespace reactgan::cli

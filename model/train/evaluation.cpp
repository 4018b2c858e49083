#include "train/evaluation.h"

#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/error.h"
#include "core/metrics.h"
#include "datasets/sbu_format.h"
#include "train/nearest_neighbour.h"

namespace reactgan {

namespace {
nlohmann::json scores_json(const ClassScores& s) {
  return {{"sequences", s.sequences}, {"afd", s.afd},
          {"afd_nn", s.afd_nn},       {"mpjpe_cm", s.mpjpe_cm},
          {"accuracy", s.accuracy},   {"accuracy_prototype", s.accuracy_prototype}};
}
}  // namespace

std::string EvaluationReport::to_json() const {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, scores] : per_class) j[name] = scores_json(scores);
  j["mean"] = scores_json(mean);
  return j.dump(2);
}

std::string EvaluationReport::to_table() const {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "%-16s %5s %8s %8s %9s %9s %10s\n", "class", "seqs", "AFD",
                "AFD(NN)", "MPJPE cm", "accuracy", "prototype");
  out += line;
  auto row = [&](const std::string& name, const ClassScores& s) {
    std::snprintf(line, sizeof line, "%-16s %5d %8.4f %8.4f %9.2f %9.3f %10.3f\n", name.c_str(),
                  s.sequences, s.afd, s.afd_nn, s.mpjpe_cm, s.accuracy, s.accuracy_prototype);
    out += line;
  };
  for (const auto& [name, scores] : per_class) row(name, scores);
  row("mean", mean);
  return out;
}

EvaluationReport evaluate_model(const ReactionModel& model, const std::vector<Interaction>& train,
                                const std::vector<Interaction>& test,
                                const ClassifierOptions& classifier_options,
                                const std::function<void(const std::string&)>& progress) {
  const ModelConfig& config = model.config();
  auto of_model = [&](const std::vector<Interaction>& data) {
    std::vector<const Interaction*> out;
    for (const Interaction& interaction : data)
      if (config.class_index(interaction.label) >= 0) out.push_back(&interaction);
    return out;
  };
  const std::vector<const Interaction*> train_items = of_model(train), test_items = of_model(test);
  if (train_items.empty() || test_items.empty())
    throw InputError("evaluation needs training and held-out sequences of the model's classes");

  if (progress)
    progress("generating reactions for " + std::to_string(test_items.size()) +
             " held-out sequences");
  std::vector<const Motion*> test_a;
  for (const Interaction* item : test_items) test_a.push_back(&item->a);
  const std::vector<Motion> generated = model.react_normalised(test_a);

  return score_reactions(test_items, generated, train_items, config.class_ids, classifier_options,
                         progress);
}

EvaluationReport score_reactions(const std::vector<const Interaction*>& test_items,
                                 const std::vector<Motion>& generated,
                                 const std::vector<const Interaction*>& train_items,
                                 const std::vector<int>& class_ids,
                                 const ClassifierOptions& classifier_options,
                                 const std::function<void(const std::string&)>& progress) {
  if (generated.size() != test_items.size())
    throw std::invalid_argument("score_reactions: one reaction per test sequence");
  std::vector<const Motion*> test_a, test_b;
  for (const Interaction* item : test_items) test_a.push_back(&item->a), test_b.push_back(&item->b);
  if (progress) progress("nearest-neighbour baseline");
  const NearestNeighbourBaseline baseline(train_items);

  if (progress)
    progress("training the prototype classifier on " + std::to_string(train_items.size()) +
             " real interactions");
  const InteractionClassifier classifier =
      InteractionClassifier::train(train_items, class_ids, classifier_options);
  std::vector<const Motion*> generated_b;
  for (const Motion& motion : generated) generated_b.push_back(&motion);
  const std::vector<int> on_generated = classifier.predict(test_a, generated_b);
  const std::vector<int> on_real = classifier.predict(test_a, test_b);

  std::map<int, ClassScores> by_class;
  for (size_t i = 0; i < test_items.size(); ++i) {
    const Interaction& item = *test_items[i];
    ClassScores& s = by_class[item.label];
    ++s.sequences;
    s.afd += average_frame_distance(generated[i], item.b);
    s.afd_nn += average_frame_distance(baseline.react(item.a), item.b);
    s.mpjpe_cm += mpjpe_cm(generated[i], item.b);
    s.accuracy += on_generated[i] == item.label;
    s.accuracy_prototype += on_real[i] == item.label;
  }
  EvaluationReport report;
  for (auto& [label, s] : by_class) {
    for (double* value : {&s.afd, &s.afd_nn, &s.mpjpe_cm, &s.accuracy, &s.accuracy_prototype})
      *value /= s.sequences;
    report.per_class.emplace_back(sbu_format::class_name(label), s);
    report.mean.sequences += s.sequences;
    report.mean.afd += s.afd;
    report.mean.afd_nn += s.afd_nn;
    report.mean.mpjpe_cm += s.mpjpe_cm;
    report.mean.accuracy += s.accuracy;
    report.mean.accuracy_prototype += s.accuracy_prototype;
  }
  const double classes = static_cast<double>(by_class.size());
  for (double* value : {&report.mean.afd, &report.mean.afd_nn, &report.mean.mpjpe_cm,
                        &report.mean.accuracy, &report.mean.accuracy_prototype})
    *value /= classes;
  return report;
}

}  // namespace reactgan

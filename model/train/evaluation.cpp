#include "model/train/evaluation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/body_size.h"
#include "core/error.h"
#include "core/metrics.h"
#include "datasets/sbu_format.h"
#include "model/runtime/reaction_noise.h"
#include "model/train/nearest_neighbour.h"

namespace reactgan {

namespace {
nlohmann::json contacts_json(const ContactMeasures& m) {
  nlohmann::json j = {{"bone_std_cm", m.bone_std_cm},   {"bone_error_cm", m.bone_error_cm},
                      {"foot_skating", m.foot_skating}, {"foot_height_cm", m.foot_height_cm},
                      {"foot_sink", m.foot_sink},       {"interpenetration", m.interpenetration}};
  j["closest_approach_cm"] =
      m.closest_approach_cm >= 0 ? nlohmann::json(m.closest_approach_cm) : nlohmann::json();
  return j;
}

nlohmann::json reaction_json(const ReactionMeasures& m) {
  return {
      {"movement_cm", m.movement_cm}, {"peak_speed", m.peak_speed}, {"onset_frame", m.onset_frame}};
}

double ratio(double generated, double recorded) {
  return recorded > 0 ? generated / recorded : 0.0;
}

nlohmann::json scores_json(const ClassScores& s) {
  nlohmann::json reaction = {
      {"recorded", reaction_json(s.recorded_reaction)},
      {"generated", reaction_json(s.generated_reaction)},
      {"movement_ratio", ratio(s.generated_reaction.movement_cm, s.recorded_reaction.movement_cm)},
      {"speed_ratio", ratio(s.generated_reaction.peak_speed, s.recorded_reaction.peak_speed)},
      {"onset_error_frames", s.onset_error_frames}};
  reaction["attention_alignment"] =
      s.attention_alignment > -1 ? nlohmann::json(s.attention_alignment) : nlohmann::json();
  reaction["still_a_movement_cm"] =
      s.still_a_movement_cm > -1 ? nlohmann::json(s.still_a_movement_cm) : nlohmann::json();
  reaction["still_a_movement_ratio"] =
      s.still_a_movement_cm > -1
          ? nlohmann::json(ratio(s.still_a_movement_cm, s.generated_reaction.movement_cm))
          : nlohmann::json();
  if (s.samples_afd > -1)
    reaction["samples"] = {
        {"afd_per_sample", s.samples_afd},
        {"generated", reaction_json(s.samples_reaction)},
        {"movement_ratio", ratio(s.samples_reaction.movement_cm, s.recorded_reaction.movement_cm)},
        {"speed_ratio", ratio(s.samples_reaction.peak_speed, s.recorded_reaction.peak_speed)},
        {"onset_error_frames", s.samples_onset_error_frames}};
  return {{"sequences", s.sequences},
          {"afd", s.afd},
          {"afd_nn", s.afd_nn},
          {"afd_still", s.afd_still},
          {"mpjpe_cm", s.mpjpe_cm},
          {"accuracy", s.accuracy},
          {"accuracy_prototype", s.accuracy_prototype},
          {"recorded", contacts_json(s.recorded)},
          {"generated", contacts_json(s.generated)},
          {"reaction", reaction}};
}

std::vector<double*> contact_fields(ContactMeasures& m) {
  return {&m.bone_std_cm, &m.bone_error_cm,    &m.foot_skating,       &m.foot_height_cm,
          &m.foot_sink,   &m.interpenetration, &m.closest_approach_cm};
}
void add_contacts(ContactMeasures& sum, ContactMeasures m) {
  const std::vector<double*> to = contact_fields(sum), from = contact_fields(m);
  for (size_t i = 0; i < to.size(); ++i) *to[i] += *from[i];
}
std::vector<double*> reaction_fields(ClassScores& s) {
  return {&s.recorded_reaction.movement_cm,
          &s.recorded_reaction.peak_speed,
          &s.recorded_reaction.onset_frame,
          &s.generated_reaction.movement_cm,
          &s.generated_reaction.peak_speed,
          &s.generated_reaction.onset_frame,
          &s.onset_error_frames};
}
std::vector<double*> sample_fields(ClassScores& s) {
  return {&s.samples_afd, &s.samples_reaction.movement_cm, &s.samples_reaction.peak_speed,
          &s.samples_reaction.onset_frame, &s.samples_onset_error_frames};
}
void divide_contacts(ContactMeasures& m, double count, bool has_approach) {
  for (double* value : contact_fields(m)) *value /= count;
  if (!has_approach) m.closest_approach_cm = -1;
}
// The mean over classes of the mean over each class's sequences, as ClassScores averages.
double class_mean(const std::vector<const Interaction*>& items, const std::vector<double>& values) {
  std::map<int, std::pair<double, int>> by_class;
  for (size_t i = 0; i < items.size(); ++i) {
    by_class[items[i]->label].first += values[i];
    ++by_class[items[i]->label].second;
  }
  double sum = 0;
  for (const auto& [label, total] : by_class) sum += total.first / total.second;
  return by_class.empty() ? 0.0 : sum / static_cast<double>(by_class.size());
}

SamplingScores score_samples(const std::vector<const Interaction*>& items,
                             const std::vector<std::vector<Motion>>& samples) {
  SamplingScores scores;
  scores.samples = static_cast<int>(samples.size());
  const size_t count = items.size();
  std::vector<double> best(count, 1e300), apd(count, 0.0);
  for (const std::vector<Motion>& sample : samples) {
    std::vector<double> afd(count);
    for (size_t i = 0; i < count; ++i) {
      afd[i] = average_frame_distance(sample[i], items[i]->b);
      best[i] = std::min(best[i], afd[i]);
    }
    scores.afd_per_sample.push_back(class_mean(items, afd));
    scores.afd_mean += scores.afd_per_sample.back() / static_cast<double>(samples.size());
  }
  const size_t pairs = samples.size() * (samples.size() - 1) / 2;
  for (size_t k = 0; k < samples.size(); ++k)
    for (size_t l = k + 1; l < samples.size(); ++l)
      for (size_t i = 0; i < count; ++i)
        apd[i] += average_frame_distance(samples[k][i], samples[l][i]) / static_cast<double>(pairs);
  scores.afd_best_of_k = class_mean(items, best);
  scores.apd = class_mean(items, apd);
  std::vector<double> moved(count, 0.0), speed(count, 0.0), recorded_moved, recorded_speed;
  for (size_t i = 0; i < count; ++i) {
    for (const std::vector<Motion>& sample : samples) {
      const ReactionMeasures one = measure_reaction(sample[i]);
      moved[i] += one.movement_cm / static_cast<double>(samples.size());
      speed[i] += one.peak_speed / static_cast<double>(samples.size());
    }
    const ReactionMeasures recorded = measure_reaction(items[i]->b);
    recorded_moved.push_back(recorded.movement_cm), recorded_speed.push_back(recorded.peak_speed);
  }
  scores.movement_ratio = ratio(class_mean(items, moved), class_mean(items, recorded_moved));
  scores.speed_ratio = ratio(class_mean(items, speed), class_mean(items, recorded_speed));
  return scores;
}
}  // namespace

std::string EvaluationReport::to_json() const {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, scores] : per_class) j[name] = scores_json(scores);
  j["mean"] = scores_json(mean);
  j["mean"]["fid"] = distribution.fid;
  j["mean"]["diversity"] = distribution.diversity;
  j["mean"]["diversity_real"] = distribution.diversity_real;
  j["mean"]["multimodality"] = distribution.multimodality;
  j["mean"]["samples_per_input"] = distribution.samples_per_input;
  if (sampling.samples > 0)
    j["sampling"] = {{"samples", sampling.samples},
                     {"seed", sampling.seed},
                     {"afd_per_sample", sampling.afd_per_sample},
                     {"afd_mean", sampling.afd_mean},
                     {"afd_best_of_k", sampling.afd_best_of_k},
                     {"apd", sampling.apd},
                     {"movement_ratio", sampling.movement_ratio},
                     {"speed_ratio", sampling.speed_ratio}};
  return j.dump(2);
}

std::string EvaluationReport::to_table() const {
  std::string out;
  char line[384];
  std::snprintf(line, sizeof line, "%-16s %5s %8s %8s %9s %9s %9s %10s\n", "class", "seqs", "AFD",
                "AFD(NN)", "AFD(still)", "MPJPE cm", "accuracy", "prototype");
  out += line;
  auto row = [&](const std::string& name, const ClassScores& s) {
    std::snprintf(line, sizeof line, "%-16s %5d %8.4f %8.4f %9.4f %9.2f %9.3f %10.3f\n",
                  name.c_str(), s.sequences, s.afd, s.afd_nn, s.afd_still, s.mpjpe_cm, s.accuracy,
                  s.accuracy_prototype);
    out += line;
  };
  for (const auto& [name, scores] : per_class) row(name, scores);
  row("mean", mean);
  std::snprintf(line, sizeof line,
                "classifier features: FID %.3f (recorded vs generated B), diversity %.3f "
                "(recorded %.3f), multimodality %.3f (%d sample%s per A)\n",
                distribution.fid, distribution.diversity, distribution.diversity_real,
                distribution.multimodality, distribution.samples_per_input,
                distribution.samples_per_input == 1 ? "" : "s");
  out += line;
  if (sampling.samples > 0) {
    std::snprintf(line, sizeof line,
                  "sampler, %d samples per A (seed %llu): AFD per sample %.4f (the typical "
                  "reaction, z = 0: %.4f), best of %d %.4f, APD between samples %.4f; the "
                  "samples move %.2f of the recording's, at %.2f of its peak speed\n",
                  sampling.samples, static_cast<unsigned long long>(sampling.seed),
                  sampling.afd_mean, mean.afd, sampling.samples, sampling.afd_best_of_k,
                  sampling.apd, sampling.movement_ratio, sampling.speed_ratio);
    out += line;
  }
  return out;
}

std::string EvaluationReport::contacts_table() const {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "%-16s %-9s %8s %8s %7s %8s %7s %8s %9s\n", "class", "B",
                "bone sd", "bone err", "skate", "foot cm", "sink", "overlap", "closest");
  out += line;
  auto row = [&](const std::string& name, const char* which, const ContactMeasures& m) {
    char closest[32] = "-";
    if (m.closest_approach_cm >= 0)
      std::snprintf(closest, sizeof closest, "%.1f cm", m.closest_approach_cm);
    std::snprintf(line, sizeof line,
                  "%-16s %-9s %5.2f cm %5.2f cm %6.1f%% %8.1f %6.1f%% %7.1f%% %9s\n", name.c_str(),
                  which, m.bone_std_cm, m.bone_error_cm, 100 * m.foot_skating, m.foot_height_cm,
                  100 * m.foot_sink, 100 * m.interpenetration, closest);
    out += line;
  };
  for (const auto& [name, scores] : per_class) {
    row(name, "recorded", scores.recorded);
    row("", "generated", scores.generated);
  }
  row("mean", "recorded", mean.recorded);
  row("", "generated", mean.generated);
  return out;
}

namespace {

// The sampler's rows of the reaction table: each sample against the recording, per class.
std::string samples_rows(const EvaluationReport& report) {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line,
                "\nthe sampler's %d samples per A, each against the recording:\n"
                "%-16s %-24s %-22s %-19s %14s\n",
                report.sampling.samples, "class", "movement cm (gen/rec)", "peak speed m/s",
                "onset frame (err)", "AFD per sample");
  out += line;
  auto row = [&](const std::string& name, const ClassScores& s) {
    const ReactionMeasures &r = s.recorded_reaction, &g = s.samples_reaction;
    std::snprintf(line, sizeof line,
                  "%-16s %5.1f / %5.1f = %4.2f   %4.2f / %4.2f = %4.2f   %4.1f / %4.1f (%4.1f)   "
                  "%14.4f\n",
                  name.c_str(), g.movement_cm, r.movement_cm, ratio(g.movement_cm, r.movement_cm),
                  g.peak_speed, r.peak_speed, ratio(g.peak_speed, r.peak_speed), g.onset_frame,
                  r.onset_frame, s.samples_onset_error_frames, s.samples_afd);
    out += line;
  };
  for (const auto& [name, scores] : report.per_class) row(name, scores);
  row("mean", report.mean);
  return out;
}

}  // namespace

std::string EvaluationReport::reaction_table() const {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "%-16s %-24s %-22s %-19s %9s  %s\n", "class",
                "movement cm (gen/rec)", "peak speed m/s", "onset frame (err)", "attention",
                "for a still A (cm, / with A)");
  out += line;
  auto row = [&](const std::string& name, const ClassScores& s) {
    const ReactionMeasures &r = s.recorded_reaction, &g = s.generated_reaction;
    char attention[32] = "-", still_a[48] = "-";
    if (s.attention_alignment > -1)
      std::snprintf(attention, sizeof attention, "%.2f", s.attention_alignment);
    if (s.still_a_movement_cm > -1)
      std::snprintf(still_a, sizeof still_a, "%5.1f (%4.2f)", s.still_a_movement_cm,
                    ratio(s.still_a_movement_cm, g.movement_cm));
    std::snprintf(line, sizeof line,
                  "%-16s %5.1f / %5.1f = %4.2f   %4.2f / %4.2f = %4.2f   %4.1f / %4.1f (%4.1f)   "
                  "%9s  %s\n",
                  name.c_str(), g.movement_cm, r.movement_cm, ratio(g.movement_cm, r.movement_cm),
                  g.peak_speed, r.peak_speed, ratio(g.peak_speed, r.peak_speed), g.onset_frame,
                  r.onset_frame, s.onset_error_frames, attention, still_a);
    out += line;
  };
  for (const auto& [name, scores] : per_class) row(name, scores);
  row("mean", mean);
  if (mean.samples_afd > -1) out += samples_rows(*this);
  return out;
}

EvaluationReport evaluate_model(const ReactionModel& model, const std::vector<Interaction>& train,
                                const std::vector<Interaction>& test,
                                const ClassifierOptions& classifier_options,
                                const std::function<void(const std::string&)>& progress,
                                const ReactionRefiner& refine, const SampleRequest& sampling) {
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
  std::vector<const float*> starts;
  for (const Interaction* item : test_items) {
    test_a.push_back(&item->a);
    if (config.conditioned()) starts.push_back(item->b.positions.data());  // B's first frame
  }
  std::vector<std::vector<float>> attention;
  auto react_to = [&](const std::vector<const Motion*>& a, const std::vector<float>& noise,
                      std::vector<std::vector<float>>* weights) {
    std::vector<Motion> reactions = model.react_normalised(a, starts, noise, weights);
    if (refine)
      for (size_t i = 0; i < reactions.size(); ++i) reactions[i] = refine(*a[i], reactions[i]);
    return reactions;
  };
  auto react = [&](const std::vector<float>& noise) {
    return react_to(test_a, noise, noise.empty() ? &attention : nullptr);
  };
  const std::vector<Motion> generated = react({});
  // The same B's for an A that stands still: how much of B's movement A's motion makes.
  std::vector<Motion> still_a;
  for (const Motion* a : test_a) still_a.push_back(a->held_first_frame());
  std::vector<const Motion*> still_a_pointers;
  for (const Motion& a : still_a) still_a_pointers.push_back(&a);
  const std::vector<Motion> for_still_a = react_to(still_a_pointers, {}, nullptr);
  std::vector<std::vector<Motion>> samples;
  if (config.noise_dims > 0) {
    const int count = sampling.samples > 0 ? sampling.samples : kDefaultEvalSamples;
    if (progress) progress("sampling " + std::to_string(count) + " reactions per sequence");
    for (int k = 1; k <= count; ++k)
      samples.push_back(react(runtime::reaction_noise(config.noise_dims, sampling.seed, k)));
  }
  EvaluationReport report =
      score_reactions(test_items, generated, train_items, config.class_ids, classifier_options,
                      progress, samples, attention, for_still_a);
  report.sampling.seed = sampling.seed;
  return report;
}

namespace {

std::vector<const Motion*> pointers_to(const std::vector<Motion>& motions) {
  std::vector<const Motion*> out;
  for (const Motion& motion : motions) out.push_back(&motion);
  return out;
}

// What the prototype classifier says of the test set: its class for real A with the
// generated and with the recorded B, and its penultimate features for the distribution
// scores (with a sampler, on every sample pooled, and per input for multimodality).
struct ClassifierVerdict {
  std::vector<int> on_generated, on_real;
  FeatureSet real_features, generated_features;
  std::vector<FeatureSet> features_per_input;
};

ClassifierVerdict classify(const InteractionClassifier& classifier,
                           const std::vector<const Interaction*>& test_items,
                           const std::vector<Motion>& generated,
                           const std::vector<std::vector<Motion>>& samples) {
  std::vector<const Motion*> test_a, test_b;
  for (const Interaction* item : test_items) test_a.push_back(&item->a), test_b.push_back(&item->b);
  const std::vector<const Motion*> generated_b = pointers_to(generated);
  ClassifierVerdict verdict;
  verdict.on_generated = classifier.predict(test_a, generated_b);
  verdict.on_real = classifier.predict(test_a, test_b);
  verdict.real_features = classifier.features(test_a, test_b);
  verdict.features_per_input.resize(test_items.size());
  if (samples.empty()) verdict.generated_features = classifier.features(test_a, generated_b);
  for (const std::vector<Motion>& sample : samples) {
    const FeatureSet features = classifier.features(test_a, pointers_to(sample));
    verdict.generated_features.insert(verdict.generated_features.end(), features.begin(),
                                      features.end());
    for (size_t i = 0; i < features.size(); ++i)
      verdict.features_per_input[i].push_back(features[i]);
  }
  return verdict;
}

void add_reaction(ClassScores& s, const ReactionMeasures& recorded,
                  const ReactionMeasures& generated) {
  ClassScores one;
  one.recorded_reaction = recorded, one.generated_reaction = generated;
  one.onset_error_frames = std::abs(generated.onset_frame - recorded.onset_frame);
  const std::vector<double*> to = reaction_fields(s), from = reaction_fields(one);
  for (size_t i = 0; i < to.size(); ++i) *to[i] += *from[i];
}

// One sequence's samples, each field the mean over its samples, added to the class's sums.
void add_samples(ClassScores& s, const Interaction& item,
                 const std::vector<std::vector<Motion>>& samples, size_t i) {
  if (samples.empty()) return;
  const double onset = measure_reaction(item.b).onset_frame;
  const double count = static_cast<double>(samples.size());
  s.samples_afd = std::max(s.samples_afd, 0.0);
  for (const std::vector<Motion>& sample : samples) {
    const ReactionMeasures one = measure_reaction(sample[i]);
    s.samples_afd += average_frame_distance(sample[i], item.b) / count;
    s.samples_reaction.movement_cm += one.movement_cm / count;
    s.samples_reaction.peak_speed += one.peak_speed / count;
    s.samples_reaction.onset_frame += one.onset_frame / count;
    s.samples_onset_error_frames += std::abs(one.onset_frame - onset) / count;
  }
}

// Sums per class of every score, over its test sequences (attention alignment: its mean).
std::map<int, ClassScores> sum_per_class(const std::vector<const Interaction*>& test_items,
                                         const std::vector<Motion>& generated,
                                         const NearestNeighbourBaseline& baseline,
                                         const ClassifierVerdict& verdict,
                                         const std::vector<std::vector<float>>& attention,
                                         const std::vector<Motion>& for_still_a,
                                         const std::vector<std::vector<Motion>>& samples) {
  std::map<int, ClassScores> by_class;
  std::map<int, int> with_attention;
  for (size_t i = 0; i < test_items.size(); ++i) {
    const Interaction& item = *test_items[i];
    ClassScores& s = by_class[item.label];
    ++s.sequences;
    s.afd += average_frame_distance(generated[i], item.b);
    s.afd_nn += average_frame_distance(baseline.react(item.a), item.b);
    s.afd_still += average_frame_distance(item.b.held_first_frame(), item.b);
    const Motion start = item.b.slice(0, 1);
    const float floor = floor_height(item.a, item.b);  // the recording's floor
    const std::vector<float> own_bones = bone_lengths_at(start, 0);
    const Approach approach = approach_for_class(item.label);
    add_contacts(s.recorded, measure_contacts(item.a, item.b, floor, own_bones, approach));
    add_contacts(s.generated, measure_contacts(item.a, generated[i], floor, own_bones, approach));
    s.mpjpe_cm += mpjpe_cm(generated[i], item.b);
    s.accuracy += verdict.on_generated[i] == item.label;
    s.accuracy_prototype += verdict.on_real[i] == item.label;
    add_reaction(s, measure_reaction(item.b), measure_reaction(generated[i]));
    add_samples(s, item, samples, i);
    if (i < attention.size() && !attention[i].empty()) {
      if (with_attention[item.label]++ == 0) s.attention_alignment = 0;
      s.attention_alignment += attention_alignment(attention[i], generated[i].frames);
    }
    if (i < for_still_a.size())
      s.still_a_movement_cm =
          std::max(s.still_a_movement_cm, 0.0) + measure_reaction(for_still_a[i]).movement_cm;
  }
  for (auto& [label, count] : with_attention) by_class[label].attention_alignment /= count;
  return by_class;
}

// Each class's means, into report.per_class, and the mean over classes (the closest
// approach over the classes that have one), into report.mean.
void average_classes(std::map<int, ClassScores>& by_class, EvaluationReport& report) {
  int with_approach = 0, with_attention = 0, with_still_a = 0, with_samples = 0;
  for (auto& [label, s] : by_class) {
    for (double* value :
         {&s.afd, &s.afd_nn, &s.afd_still, &s.mpjpe_cm, &s.accuracy, &s.accuracy_prototype})
      *value /= s.sequences;
    for (double* value : reaction_fields(s)) *value /= s.sequences;
    if (s.samples_afd > -1) {
      for (double* value : sample_fields(s)) *value /= s.sequences;
      report.mean.samples_afd = std::max(report.mean.samples_afd, 0.0);
      const std::vector<double*> to = sample_fields(report.mean), from = sample_fields(s);
      for (size_t i = 0; i < to.size(); ++i) *to[i] += *from[i];
      ++with_samples;
    }
    if (s.still_a_movement_cm > -1) {
      s.still_a_movement_cm /= s.sequences;
      report.mean.still_a_movement_cm = std::max(report.mean.still_a_movement_cm, 0.0);
      report.mean.still_a_movement_cm += s.still_a_movement_cm;
      ++with_still_a;
    }
    const bool has_approach = approach_for_class(label) != Approach::None;
    divide_contacts(s.recorded, s.sequences, has_approach);
    divide_contacts(s.generated, s.sequences, has_approach);
    report.per_class.emplace_back(sbu_format::class_name(label), s);
    report.mean.sequences += s.sequences;
    for (auto [to, from] : {std::pair{&report.mean.afd, s.afd},
                            {&report.mean.afd_nn, s.afd_nn},
                            {&report.mean.afd_still, s.afd_still},
                            {&report.mean.mpjpe_cm, s.mpjpe_cm},
                            {&report.mean.accuracy, s.accuracy},
                            {&report.mean.accuracy_prototype, s.accuracy_prototype}})
      *to += from;
    const std::vector<double*> to = reaction_fields(report.mean), from = reaction_fields(s);
    for (size_t i = 0; i < to.size(); ++i) *to[i] += *from[i];
    if (s.attention_alignment > -1) {
      report.mean.attention_alignment = std::max(report.mean.attention_alignment, 0.0);
      report.mean.attention_alignment += s.attention_alignment;
      ++with_attention;
    }
    ContactMeasures recorded = s.recorded, generated = s.generated;
    if (!has_approach) recorded.closest_approach_cm = generated.closest_approach_cm = 0;
    with_approach += has_approach;
    add_contacts(report.mean.recorded, recorded);
    add_contacts(report.mean.generated, generated);
  }
  const double classes = static_cast<double>(by_class.size());
  for (double* value :
       {&report.mean.afd, &report.mean.afd_nn, &report.mean.afd_still, &report.mean.mpjpe_cm,
        &report.mean.accuracy, &report.mean.accuracy_prototype})
    *value /= classes;
  for (double* value : reaction_fields(report.mean)) *value /= classes;
  if (with_attention > 0) report.mean.attention_alignment /= with_attention;
  if (with_still_a > 0) report.mean.still_a_movement_cm /= with_still_a;
  if (with_samples > 0)
    for (double* value : sample_fields(report.mean)) *value /= with_samples;
  for (ContactMeasures* m : {&report.mean.recorded, &report.mean.generated}) {
    const double approach_sum = m->closest_approach_cm;
    divide_contacts(*m, classes, true);
    m->closest_approach_cm = with_approach ? approach_sum / with_approach : -1;
  }
}

}  // namespace

EvaluationReport score_reactions(const std::vector<const Interaction*>& test_items,
                                 const std::vector<Motion>& generated,
                                 const std::vector<const Interaction*>& train_items,
                                 const std::vector<int>& class_ids,
                                 const ClassifierOptions& classifier_options,
                                 const std::function<void(const std::string&)>& progress,
                                 const std::vector<std::vector<Motion>>& samples,
                                 const std::vector<std::vector<float>>& attention,
                                 const std::vector<Motion>& for_still_a) {
  if (generated.size() != test_items.size())
    throw std::invalid_argument("score_reactions: one reaction per test sequence");
  if (!for_still_a.empty() && for_still_a.size() != test_items.size())
    throw std::invalid_argument("score_reactions: one reaction to a still A per test sequence");
  for (const std::vector<Motion>& sample : samples)
    if (sample.size() != test_items.size())
      throw std::invalid_argument("score_reactions: each sample answers every test sequence");
  if (progress) progress("nearest-neighbour baseline");
  const NearestNeighbourBaseline baseline(train_items);
  if (progress)
    progress("training the prototype classifier on " + std::to_string(train_items.size()) +
             " real interactions");
  bool cached = false;
  const InteractionClassifier classifier =
      InteractionClassifier::train_or_load(train_items, class_ids, classifier_options, &cached);
  if (progress && cached) progress("  the same classifier was trained before: read from the cache");
  const ClassifierVerdict verdict = classify(classifier, test_items, generated, samples);
  std::map<int, ClassScores> by_class =
      sum_per_class(test_items, generated, baseline, verdict, attention, for_still_a, samples);

  EvaluationReport report;
  if (test_items.size() >= 2)
    report.distribution.fid = frechet_distance(verdict.real_features, verdict.generated_features);
  report.distribution.diversity = mean_pairwise_distance(verdict.generated_features);
  report.distribution.diversity_real = mean_pairwise_distance(verdict.real_features);
  // With one reaction per A multimodality is 0: it needs several (a sampler).
  report.distribution.multimodality = multimodality(verdict.features_per_input);
  report.distribution.samples_per_input = samples.empty() ? 1 : static_cast<int>(samples.size());
  if (!samples.empty()) report.sampling = score_samples(test_items, samples);
  average_classes(by_class, report);
  return report;
}

}  // namespace reactgan

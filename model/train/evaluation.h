#pragma once
// Evaluation as in section 4: AFD and MPJPE of the generated reactions per class, the
// nearest-neighbour baseline's AFD, and the prototype classifier's accuracy on real A +
// real B (prototype) and on real A + generated B. No LibTorch in this header.
#include <functional>
#include <string>
#include <vector>

#include "core/contact_metrics.h"
#include "core/feature_metrics.h"
#include "core/interaction.h"
#include "core/reaction_metrics.h"
#include "model/train/classifier.h"
#include "model/train/reaction_model.h"

namespace reactgan {

struct ClassScores {
  int sequences = 0;
  double afd = 0;                 // generated B vs real B, m^2 (mean over sequences)
  double afd_nn = 0;              // nearest-neighbour baseline
  double afd_still = 0;           // "still" baseline: B keeps its start pose
  double mpjpe_cm = 0;            // generated B
  double accuracy = 0;            // classifier on real A + generated B
  double accuracy_prototype = 0;  // classifier on real A + real B
  // What an animator sees, for the recorded and the generated B (means over sequences;
  // closest_approach_cm is -1 for classes without one).
  ContactMeasures recorded, generated;
  // How much, how fast and when B reacts (core/reaction_metrics.h), recorded and generated
  // (means over sequences), and the generated onset's distance from the recorded one.
  ReactionMeasures recorded_reaction, generated_reaction;
  double onset_error_frames = 0;
  // Mean over sequences of attention_alignment (core/reaction_metrics.h); -1: no attention.
  double attention_alignment = -1;
  // How far the generated B moves when A stands still at its first frame for the clip's
  // length (the mean over sequences, cm; -1: not measured). A person would stand still; a
  // network that moves B on the clock rather than on A moves as far as with A.
  double still_a_movement_cm = -1;
  // A sampler's K reactions to each A (means over sequences of the mean over samples):
  // their AFD, how much, how fast and when each sample moves, and its onset's distance from
  // the recorded one. samples_afd is -1 without samples. The typical reaction (z = 0) is a
  // mean of reactions and moves less than any one; these say whether each sample reacts as
  // a person does.
  double samples_afd = -1;
  ReactionMeasures samples_reaction;
  double samples_onset_error_frames = 0;
};

// Over the whole test set, on the prototype classifier's penultimate features of (A, B):
// how close the generated B's distribution is to the recorded one's, and how varied.
struct DistributionScores {
  double fid = 0;             // Fréchet distance, recorded vs generated B
  double diversity = 0;       // mean feature distance between generated reactions
  double diversity_real = 0;  // the same between recorded ones, for reference
  double multimodality = 0;   // between reactions to the same A (0 with one sample each)
  int samples_per_input = 1;  // reactions per A (1: a deterministic model)
};

// A sampler's K reactions to each A (z from reaction_noise(seed, k)), scored against the
// recorded B. Means over classes, like ClassScores' (m^2).
struct SamplingScores {
  int samples = 0;  // K; 0: the model has no sampler and the rest is unset
  uint64_t seed = 1;
  std::vector<double> afd_per_sample;  // sample k's AFD over the test set
  double afd_mean = 0;                 // the mean of afd_per_sample
  double afd_best_of_k = 0;            // per A the best of its K samples
  double apd = 0;  // diversity as APD: mean AFD between two samples of the same A
  // The samples' movement and peak speed over the recording's (each the mean over classes
  // of its mean over clips and samples, as the reaction table's ratios): does each sample
  // move as a person does, or as the typical reaction does.
  double movement_ratio = 0, speed_ratio = 0;
};

struct SampleRequest {
  int samples = 0;  // K reactions per A for a model with a sampler (0: none)
  uint64_t seed = 1;
};

struct EvaluationReport {
  std::vector<std::pair<std::string, ClassScores>> per_class;  // by class name
  ClassScores mean;  // the mean over classes (each class counts once)
  DistributionScores distribution;
  SamplingScores sampling;
  std::string to_json() const;
  std::string to_table() const;        // AFD, baselines, accuracy
  std::string contacts_table() const;  // bones, feet, overlap, closest approach
  std::string reaction_table() const;  // movement, speed, onset, attention alignment
                                       // (and a sampler's samples, per class)
};

// Scores given reactions (generated[i] answers test[i].a): the core of evaluate_model,
// separate so that a perfect prediction can be checked to score AFD 0. Contact measures
// use the floor under A and the recorded B, and B's own bones at its first frame.
// samples (optional): samples[k][i], a sampler's k-th reaction to test[i].a; then the
// classifier-feature scores (FID, diversity, multimodality) are on the samples, and
// report.sampling is filled in. attention (optional): attention[i], generated[i]'s
// weights (frames x frames), for the alignment score. for_still_a (optional):
// for_still_a[i], the reaction to test[i].a's first frame held for its length.
EvaluationReport score_reactions(const std::vector<const Interaction*>& test,
                                 const std::vector<Motion>& generated,
                                 const std::vector<const Interaction*>& train,
                                 const std::vector<int>& class_ids,
                                 const ClassifierOptions& classifier,
                                 const std::function<void(const std::string&)>& progress = {},
                                 const std::vector<std::vector<Motion>>& samples = {},
                                 const std::vector<std::vector<float>>& attention = {},
                                 const std::vector<Motion>& for_still_a = {});

// train and test: normalised interactions (test: the held-out sets). Only classes of the
// model count. A start-conditioned model gets each test clip's recorded first pose of B
// as its start state. progress(stage) reports long stages.
// refine (optional) post-processes each generated B given A (e.g. the contact solver).
// The table scores the typical reaction (z = 0, what react gives by default); a model with
// a sampler is also scored on sampling.samples reactions per A (default_samples when 0).
using ReactionRefiner = std::function<Motion(const Motion& a, const Motion& b)>;
inline constexpr int kDefaultEvalSamples = 5;
EvaluationReport evaluate_model(const ReactionModel& model, const std::vector<Interaction>& train,
                                const std::vector<Interaction>& test,
                                const ClassifierOptions& classifier,
                                const std::function<void(const std::string&)>& progress = {},
                                const ReactionRefiner& refine = {},
                                const SampleRequest& sampling = {});

}  // namespace reactgan

#pragma once
// Adversarial training of the reaction generator against the dual discriminator, with
// checkpoints, resume and validation-based model selection. No LibTorch in this header.
#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/interaction.h"
#include "model/runtime/model_config.h"
#include "model/train/data_parallel.h"

namespace reactgan {

struct EpochReport {
  int epoch = 0;  // 1-based, the epoch just finished
  int epochs = 0;
  double generator_loss = 0, discriminator_loss = 0;
  double l1 = 0, bone = 0, continuity = 0;  // unweighted generator terms, epoch means
  double diversity = 0;  // the sampler's hinge (0 without one): 0 once samples differ enough
  // The adversarial and reaction terms beyond the paper's L1, bone and continuity, each as it
  // weighs in the generator's loss (weight x term), epoch means: "adversarial",
  // "class_aware", "timing", "articulation", "reach", "peak", ... as the model's losses have.
  std::vector<std::pair<std::string, double>> terms;
  // AFD on the validation split (m^2); without validation sequences the model is chosen by
  // the training L1 instead, and this says so: has_validation false, validation_afd = l1.
  double validation_afd = 0;
  bool has_validation = true;
  bool improved = false;  // a new best on validation (or training L1), saved
  double seconds = 0;     // this epoch's wall time
};

struct TrainRequest {
  ModelConfig config;     // class_ids empty: every class in the training data
  std::string model_dir;  // written: config.json, checkpoint.pt, generator.safetensors
  int epochs = 200;       // total, counting epochs done before a resume
  int checkpoint_every = 10;
  bool resume = false;  // continue from model_dir/checkpoint.pt
  // Train into model_dir even when it holds files that are not part of a model (--force).
  bool force = false;
  std::function<void(const EpochReport&)> on_epoch;
  const std::atomic<bool>* stop = nullptr;  // set (e.g. by Ctrl-C): checkpoint and return
  // One worker of a data-parallel job: each step runs on this worker's share of the batch
  // and the gradients are averaged over the job; rank 0 alone validates and writes files
  // (and calls on_epoch). Every worker needs the same data and, to resume, the checkpoint.
  DataParallelOptions parallel;
};

struct TrainResult {
  int epochs_done = 0;
  int best_epoch = 0;
  double best_validation_afd = 0;  // or the best training L1, when !has_validation
  bool has_validation = true;
  bool interrupted = false;
  std::vector<EpochReport> history;  // epochs run by this call
};

// train and validation hold normalised interactions; interactions whose class is not in
// config.class_ids are left out. Throws InputError when there is nothing to train on or a
// resume does not match the checkpoint.
TrainResult train_reaction_gan(const TrainRequest& request, const std::vector<Interaction>& train,
                               const std::vector<Interaction>& validation);

// Training steps exactly as train runs them (the discriminators, then the generator and its
// moving average), one batch at a time, without epochs, validation or files: what the
// benchmarks time as one step of train.
class TrainingSteps {
 public:
  // config as in a TrainRequest; data sets what train derives from its training set (the
  // classes, the reference bone lengths, the default start pose).
  TrainingSteps(const ModelConfig& config, const std::vector<Interaction>& data);
  ~TrainingSteps();
  // batch: normalised interactions of the model's classes.
  void run(const std::vector<const Interaction*>& batch);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// skl_ref: per bone, the median over all frames of B in the data (metres).
std::vector<float> reference_bone_lengths(const std::vector<Interaction>& interactions);
// The default start state: the mean first pose of B over the data (normalised frame).
std::vector<float> mean_start_pose(const std::vector<Interaction>& interactions);
// The interactions and their left-right mirror images (in A's normalised frame).
std::vector<Interaction> with_mirrored(const std::vector<Interaction>& interactions);
// The clips and, for each handshake, hug and handover, a copy with A and B swapped.
std::vector<Interaction> with_both_ways(const std::vector<Interaction>& interactions);
// The training sequences with the config's augmentation: mirrored (config.mirror), then
// each of those time-warped by each factor, then each of all those turned and scaled, then
// each of all those with both people standing still before and after, for each idle pad,
// and a share (config.still_pairs) of those before the pads as still pairs.
std::vector<Interaction> with_augmented(const std::vector<Interaction>& interactions,
                                        const ModelConfig& config);
// Windows of `window` frames every `stride` frames; shorter sequences are kept whole.
std::vector<Interaction> sliding_windows(const std::vector<Interaction>& interactions, int window,
                                         int stride);

}  // namespace reactgan

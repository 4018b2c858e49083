#pragma once
// The prototype classifier of section 4: a two-layer LSTM (512 units each) and a linear
// layer over the joint positions of both characters, trained on real interactions.
// No LibTorch in this header.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/interaction.h"

namespace reactgan {

struct ClassifierOptions {
  int units = 512;
  int layers = 2;
  int epochs = 40;
  float learning_rate = 1e-3f;  // Adam; the paper does not state the classifier's optimiser
  int batch_size = 32;
  uint64_t seed = 1;
  // A folder of trained classifiers, keyed by the training data, the class ids and the
  // options above (classifier_cache_key): train_or_load reuses one instead of training it
  // again. Empty: no cache.
  std::string cache_dir;
};

class InteractionClassifier {
 public:
  // Normalised interactions; class_ids: the labels it can answer, in output order.
  static InteractionClassifier train(
      const std::vector<const Interaction*>& data, const std::vector<int>& class_ids,
      const ClassifierOptions& options,
      const std::function<void(int epoch, double loss)>& on_epoch = {});
  // The classifier trained on data with these options from options.cache_dir when one was
  // trained before (a file that cannot be read is trained again and replaced), else
  // trained and kept there. cached (optional): whether it came from the cache.
  static InteractionClassifier train_or_load(const std::vector<const Interaction*>& data,
                                             const std::vector<int>& class_ids,
                                             const ClassifierOptions& options,
                                             bool* cached = nullptr);
  // The class id it sees in A and B (normalised, equal lengths).
  std::vector<int> predict(const std::vector<const Motion*>& a,
                           const std::vector<const Motion*>& b) const;
  // Its penultimate layer for each pair (units values): what FID and diversity compare.
  std::vector<std::vector<float>> features(const std::vector<const Motion*>& a,
                                           const std::vector<const Motion*>& b) const;

 private:
  // The network for data's joints and class_ids, with freshly initialised weights.
  static InteractionClassifier untrained(const std::vector<const Interaction*>& data,
                                         const std::vector<int>& class_ids,
                                         const ClassifierOptions& options);
  struct Impl;
  std::shared_ptr<Impl> impl_;
};

// A hash (16 hex digits) of everything training depends on: every interaction's label and
// both characters' positions, in order, the class ids and the options (but the cache_dir).
std::string classifier_cache_key(const std::vector<const Interaction*>& data,
                                 const std::vector<int>& class_ids,
                                 const ClassifierOptions& options);

}  // namespace reactgan

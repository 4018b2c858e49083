#pragma once
// A trained model folder, loaded for reacting: A's motion in world space in, B's out.
// No LibTorch in this header.
#include <memory>
#include <string>
#include <vector>

#include "core/motion.h"
#include "model/runtime/model_config.h"

namespace reactgan {

struct Reaction {
  Motion b;             // world space, the inverse of A's normalisation
  Motion b_normalised;  // A's frame: A faces +Z, A's pelvis at the origin at frame 0
  // attention[t * frames + s]: weight of A's frame s for B's frame t (rows sum to 1);
  // empty for generators without attention.
  std::vector<float> attention;
};

class ReactionModel {
 public:
  // Reads model_dir/generator.safetensors (config in its metadata). Throws InputError.
  static ReactionModel load(const std::string& model_dir);
  // start_world: B's start pose (one frame, world space) for start-conditioned models;
  // null uses the model's default start. With a start, B keeps its bone lengths.
  Reaction react(const Motion& a_world, const Motion* start_world = nullptr) const;
  // Several already-normalised motions at once (evaluation); returns normalised B's.
  // starts: B's start pose for each (normalised, joints x 3), or empty for none. noise:
  // one z for all (noise_dims values, runtime/reaction_noise.h) for a model with a
  // sampler; empty: z = 0. attention (optional): per motion, its frames x frames weights
  // (row t: B's frame t over A's frames), empty for generators without attention.
  std::vector<Motion> react_normalised(const std::vector<const Motion*>& a,
                                       const std::vector<const float*>& starts = {},
                                       const std::vector<float>& noise = {},
                                       std::vector<std::vector<float>>* attention = nullptr) const;
  const ModelConfig& config() const;

 private:
  struct Impl;
  std::shared_ptr<Impl> impl_;
};

}  // namespace reactgan

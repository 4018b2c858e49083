#pragma once
// Small normalised synthetic datasets for the model tests.
#include <string>
#include <utility>
#include <vector>

#include "core/normalisation.h"
#include "datasets/synthetic.h"
#include "model/train/trainer.h"

namespace reactgan::testing {

// per_class sequences of each class in each set, at most 30 frames, normalised.
inline std::vector<Interaction> synthetic(int per_class, std::vector<int> classes,
                                          std::vector<std::string> sets) {
  SynthOptions options;
  options.sequences_per_class = per_class;
  options.classes = std::move(classes);
  options.sets = std::move(sets);
  options.max_frames = 30;
  std::vector<Interaction> out = synthesise_dataset(options);
  for (Interaction& interaction : out) normalise(interaction);
  return out;
}

// SBU's sizes with B's start and residual decoding, causal with `lead` frames of look-ahead
// and the motion gate seeing that far: the gated models the tests build by hand.
inline ModelConfig causal_gated_config(int lead) {
  ModelConfig config = preset_config("sbu");
  config.condition = "start";
  config.decode = "residual";
  config.causal = true;
  config.lookahead = lead;
  config.class_ids = {3, 4, 5, 7, 8};
  config.motion_gate = true;
  config.motion_gate_lead = lead;
  return config;
}

// Three epochs of a tiny model with B's start, residual decoding and the motion gate, into
// model_dir, batches of 4.
inline TrainRequest tiny_gated_request(const std::string& model_dir) {
  TrainRequest request;
  request.config = preset_config("tiny");
  request.config.condition = "start";
  request.config.decode = "residual";
  request.config.motion_gate = true;
  request.config.batch_size = 4;
  request.model_dir = model_dir;
  request.epochs = 3;
  return request;
}

}  // namespace reactgan::testing

#pragma once
// The reaction generator G (paper 3.1): a part-based encoder (one LSTM per body part over
// A's joints of that part, states concatenated per frame) and an attentive LSTM decoder
// whose input is [x_hat(t-1); r_t], followed by a linear layer that outputs B's pose. The
// output has as many frames as the input. The "seq2seq" and "part" variants of Fig. 4 drop
// the part split or the attention (their context is the last encoder state).
#include <torch/torch.h>

#include <vector>

#include "model/runtime/model_config.h"
#include "model/train/attention.h"

namespace reactgan {

struct GeneratorOutput {
  torch::Tensor poses;      // [B, T, J*3], normalised space
  torch::Tensor attention;  // [B, T, T] (decoder step x encoder step); empty without attention
  torch::Tensor encoded;    // [B, T, E]: the encoder's states h_s, which the decoder attends
};

struct ReactionGeneratorImpl : torch::nn::Module {
  explicit ReactionGeneratorImpl(const ModelConfig& config);

  // a [B, T, J*3], mask [B, T], lengths [B]. start [B, J*3]: B's first pose, for models
  // with condition "start"; undefined means the model's default start (ignored by
  // unconditioned models). noise [B, noise_dims]: z for a model with a sampler; undefined
  // means z = 0, the typical reaction.
  GeneratorOutput forward(const torch::Tensor& a, const torch::Tensor& mask,
                          const torch::Tensor& lengths, const torch::Tensor& start = {},
                          const torch::Tensor& noise = {});
  // The same, before the motion gate (config.motion_gate; the whole of forward without it).
  GeneratorOutput forward_ungated(const torch::Tensor& a, const torch::Tensor& mask,
                                  const torch::Tensor& lengths, const torch::Tensor& start,
                                  const torch::Tensor& noise);
  // The motion gate g_t [B, T, 1] from away [B, T], the mean distance of A's joints from
  // A's first frame (runtime/motion_gate.h).
  torch::Tensor motion_gate(const torch::Tensor& away, const torch::Tensor& mask) const;
  // The path gate [B, T, 1] from A's torso's way over the floor (config.path_gate).
  torch::Tensor path_gate(const torch::Tensor& a, const torch::Tensor& mask) const;
  // The return gate's h_t [B, T, 1]: the share of its farthest distance A holds at frame
  // t + lead (config.return_gate; runtime::MotionGate::held), from away as motion_gate's.
  torch::Tensor held_share(const torch::Tensor& away, const torch::Tensor& mask) const;
  // B's hands [B, T, J*3] moved towards A's [B, T, J*3] by the learnt reach, as strong as
  // the motion gate [B, T, 1] (runtime/hand_reach.h).
  torch::Tensor reach_hands(const torch::Tensor& b, const torch::Tensor& a,
                            const torch::Tensor& gate) const;
  // The learnt lengths (the gates' scales, the hand reach's), those of the above the config
  // has; the rest of parameters() is the network's weights (config.structure_learning_rate).
  std::vector<torch::Tensor> structural_parameters() const;
  // x_hat(-1): the start pose, the default start, or zeros (the paper).
  torch::Tensor initial_pose(const torch::Tensor& a, const torch::Tensor& start) const;
  // Per-frame encoder states h_s [B, T, E].
  torch::Tensor encode(const torch::Tensor& a);
  // The class head's logits [B, T, classes] from each frame's encoder state (config.class_loss;
  // training only: the runtime never reads the head).
  torch::Tensor class_logits(const torch::Tensor& encoded);
  // What the encoder reads of A [B, T, J*3]: its first pose plus config.encoder_motion_gain
  // times its motion since.
  torch::Tensor encoder_view(const torch::Tensor& a) const;
  // The decoder from x_hat(-1) = previous: the fused loop where it applies, else
  // decode_stepwise. z: the decoder's constant input (the sampler's z, then a b_frame
  // model's placement), or undefined.
  GeneratorOutput decode(const torch::Tensor& a, const torch::Tensor& mask,
                         const torch::Tensor& keys, const torch::Tensor& states,
                         const torch::Tensor& fixed_context, const torch::Tensor& z,
                         const torch::Tensor& previous);
  // decode in the config's decoder frame: A's, or B's (config.decoder_frame), the poses
  // coming back to A's frame.
  GeneratorOutput decode_in_frame(const torch::Tensor& a, const torch::Tensor& mask,
                                  const torch::Tensor& keys, const torch::Tensor& states,
                                  const torch::Tensor& fixed_context, const torch::Tensor& z,
                                  const torch::Tensor& previous);
  // The decoder's loop frame by frame in LibTorch's expressions (the unfused path; dropout).
  // context: the seq2seq's fixed context, or undefined with attention; z: undefined or
  // [B, noise_dims]; previous: x_hat(-1).
  GeneratorOutput decode_stepwise(const torch::Tensor& a, const torch::Tensor& mask,
                                  const torch::Tensor& keys, const torch::Tensor& states,
                                  const torch::Tensor& fixed_context, const torch::Tensor& z,
                                  torch::Tensor previous);

  ModelConfig config;
  std::vector<torch::Tensor> part_indices;  // coordinate indices of each part (not parameters)
  torch::nn::ModuleList encoders;
  BahdanauAttention attention{nullptr};
  torch::nn::LSTMCell decoder{nullptr};
  torch::nn::Linear output{nullptr};
  torch::nn::Linear class_head{nullptr};  // with config.class_loss
  torch::Tensor motion_gate_log_scale;    // [1], log metres; with config.motion_gate
  torch::Tensor path_gate_log_scale;      // [1], log metres; with config.path_gate
  // [1] each, log metres; with config.hand_reach (runtime/hand_reach.h)
  torch::Tensor hand_reach_log_radius, hand_reach_log_contact, hand_reach_log_softness;
  int64_t encoder_dim = 0;
  // The part encoders and the attentive decoder loop each run as one operation with a
  // hand-written backward pass (train/internal/fused_encoder.h, fused_decoder.h); false:
  // LibTorch's modules and per-step expressions, the same maths (for the equality tests).
  bool fused = true;
};
TORCH_MODULE(ReactionGenerator);

// The last real frame of each sequence: states [B, T, E], lengths [B] -> [B, E].
torch::Tensor last_valid(const torch::Tensor& states, const torch::Tensor& lengths);

}  // namespace reactgan

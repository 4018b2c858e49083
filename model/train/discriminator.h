#pragma once
// The class-aware dual discriminator (paper 3.2). It sees B only, never A (with
// config.discriminator_sees_a, [B; A] per frame: judged_input below): a
// bidirectional LSTM shared by a binary head D_b (real or synthetic) and a multi-class head
// D_m with N+1 outputs (the N classes plus "synthetic").
#include <torch/torch.h>

#include "model/runtime/model_config.h"

namespace reactgan {

struct DiscriminatorOutput {
  torch::Tensor real_logit;    // [B] D_b's logit of "real"
  torch::Tensor class_logits;  // [B, N+1]; index N is "synthetic"
};

struct DualDiscriminatorImpl : torch::nn::Module {
  explicit DualDiscriminatorImpl(const ModelConfig& config);
  DiscriminatorOutput forward(const torch::Tensor& b, const torch::Tensor& mask,
                              const torch::Tensor& lengths);

  // Two directions as two LSTMs: the backward one runs over each sequence reversed within
  // its own length, so padding never flows into real frames.
  torch::nn::LSTM forward_lstm{nullptr}, backward_lstm{nullptr};
  torch::nn::Linear binary_head{nullptr}, class_head{nullptr};
  // Both directions as fused LSTM operations (internal/fused_encoder.h) where they apply;
  // false: torch::nn::LSTM (the reference the tests compare against).
  bool fused = true;

 private:
  torch::Tensor run(torch::nn::LSTM& lstm, const torch::Tensor& x);
};
TORCH_MODULE(DualDiscriminator);

// What the discriminators judge of a B [batch, T, J*3]: B alone (the paper), or with
// config.discriminator_sees_a B beside the A it answers, [B; A] per frame.
torch::Tensor judged_input(const ModelConfig& config, const torch::Tensor& b,
                           const torch::Tensor& a);

// Reverses each row's first lengths[i] steps in place of order; padding stays at the end.
torch::Tensor reverse_within_length(const torch::Tensor& x, const torch::Tensor& lengths);

}  // namespace reactgan

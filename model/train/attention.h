#pragma once
// Bahdanau attention (paper eq. 2): alpha(s,t) = softmax_s(V tanh(W [h_s ; h_dec(t-1)])).
// W is split into the part that multiplies the encoder states, applied once per sequence
// (project_keys), and the part that multiplies the decoder state, applied once per step:
// the same result as concatenating every step at a fraction of the FLOPs.
#include <torch/torch.h>

namespace reactgan {

struct BahdanauAttentionImpl : torch::nn::Module {
  BahdanauAttentionImpl(int64_t encoder_dim, int64_t decoder_dim, int64_t attention_dim);

  // [B, S, E] -> [B, S, A]; includes W's bias.
  torch::Tensor project_keys(const torch::Tensor& encoder_states);
  // Context r_t [B, E] and weights alpha [B, S] for decoder state h [B, D]. mask [B, S]:
  // padded encoder steps get zero weight. prior (optional) [1, S]: added to the energies
  // (model/runtime/attention_prior.h).
  std::pair<torch::Tensor, torch::Tensor> forward(const torch::Tensor& keys,
                                                  const torch::Tensor& encoder_states,
                                                  const torch::Tensor& decoder_state,
                                                  const torch::Tensor& mask,
                                                  const torch::Tensor& prior = {});

  torch::nn::Linear key_projection{nullptr};    // W's encoder half
  torch::nn::Linear query_projection{nullptr};  // W's decoder half (no bias: one bias suffices)
  torch::nn::Linear score{nullptr};             // V
  // Training runs the generator's whole attentive decoder loop as one operation
  // (train/internal/fused_decoder.h), or where it cannot (dropout), the energy and context
  // as single operations (train/internal/fused_attention.h); false: the plain LibTorch
  // expressions, the same maths.
  bool fused = true;
};
TORCH_MODULE(BahdanauAttention);

}  // namespace reactgan

#include "model/train/attention.h"

#include "model/train/internal/fused_attention.h"

namespace reactgan {

BahdanauAttentionImpl::BahdanauAttentionImpl(int64_t encoder_dim, int64_t decoder_dim,
                                             int64_t attention_dim) {
  key_projection = register_module("key_projection", torch::nn::Linear(encoder_dim, attention_dim));
  query_projection = register_module(
      "query_projection",
      torch::nn::Linear(torch::nn::LinearOptions(decoder_dim, attention_dim).bias(false)));
  score = register_module(
      "score", torch::nn::Linear(torch::nn::LinearOptions(attention_dim, 1).bias(false)));
}

torch::Tensor BahdanauAttentionImpl::project_keys(const torch::Tensor& encoder_states) {
  return key_projection->forward(encoder_states);
}

std::pair<torch::Tensor, torch::Tensor> BahdanauAttentionImpl::forward(
    const torch::Tensor& keys, const torch::Tensor& encoder_states,
    const torch::Tensor& decoder_state, const torch::Tensor& mask, const torch::Tensor& prior) {
  const torch::Tensor query = query_projection->forward(decoder_state);  // [B, A]
  torch::Tensor energy = fused ? fused_attention_energy(keys, query, score->weight)
                               : reference_attention_energy(keys, query, score->weight);  // [B, S]
  if (prior.defined()) energy = energy + prior;
  energy = energy.masked_fill(mask <= 0, -1e9);
  const torch::Tensor weights = torch::softmax(energy, 1);
  // sum_s alpha_s h_s: one pass per sequence (a batch of 1 x S by S x E products is too
  // small for BLAS's batched GEMM, which cost ~4x more here).
  const torch::Tensor context = fused ? fused_attention_context(weights, encoder_states)
                                      : reference_attention_context(weights, encoder_states);
  return {context, weights};
}

}  // namespace reactgan

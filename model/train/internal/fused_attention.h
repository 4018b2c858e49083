#pragma once
// The attention's two per-step pieces as single autograd operations with hand-written
// backward passes (the same maths as the LibTorch expressions they replace, which cost
// ~8 elementwise ops and their backward nodes at every decoder step, most of a training
// step; see BM_TrainStep):
//   energy[b, s]  = sum_a v[a] tanh(keys[b, s, a] + query[b, a])
//   context[b, e] = sum_s weights[b, s] states[b, s, e]
// CPU float32 only; other tensors take the reference expressions.
#include <torch/torch.h>

namespace reactgan {

// keys [B, S, A], query [B, A], score_weight [1, A] (the Linear V's weight) -> [B, S].
torch::Tensor fused_attention_energy(const torch::Tensor& keys, const torch::Tensor& query,
                                     const torch::Tensor& score_weight);
// weights [B, S], states [B, S, E] -> [B, E].
torch::Tensor fused_attention_context(const torch::Tensor& weights, const torch::Tensor& states);

// The LibTorch expressions they replace (for the equality tests).
torch::Tensor reference_attention_energy(const torch::Tensor& keys, const torch::Tensor& query,
                                         const torch::Tensor& score_weight);
torch::Tensor reference_attention_context(const torch::Tensor& weights,
                                          const torch::Tensor& states);

}  // namespace reactgan

#pragma once
// The attentive decoder's whole loop over B's frames as one autograd operation with a
// hand-written backward pass through time: the same maths as ReactionGeneratorImpl's
// per-step LibTorch expressions (attention, LSTM cell, output layer, residual step), which
// cost ~25 small ops and their autograd nodes per frame, most of a training step. The
// weight gradients are summed over all frames in one product each at the end.
// CPU float32 only, without dropout; ReactionGenerator takes the reference loop otherwise.
#include <torch/torch.h>

namespace reactgan {

struct FusedDecoderInputs {
  torch::Tensor keys;    // [B, S, A] projected encoder states (with the key bias)
  torch::Tensor states;  // [B, S, E] encoder states
  torch::Tensor mask;    // [B, S] 1 on real frames of A
  torch::Tensor start;   // [B, P] x_hat(-1)
  torch::Tensor a;       // [B, T, P] A's frames when the decoder sees them, else undefined
  torch::Tensor noise;   // [B, Z] z, or undefined
  // The weights: attention (query W_q [A, D], score v [1, A]), the LSTM cell, the output.
  torch::Tensor query_weight, score_weight;
  torch::Tensor w_ih, w_hh, b_ih, b_hh;
  torch::Tensor w_out, b_out;
  bool residual = false;
  bool causal = false;
  int64_t lookahead = 0;
  double attention_prior = 0;  // sigma in frames (model/runtime/attention_prior.h); 0 none
};

struct FusedDecoderOutputs {
  torch::Tensor poses;      // [B, T, P]
  torch::Tensor attention;  // [B, T, S] (no gradient flows through it)
};

// True when the fused loop can run these inputs (CPU float32 tensors).
bool fused_decoder_applies(const FusedDecoderInputs& in);
FusedDecoderOutputs fused_attentive_decoder(const FusedDecoderInputs& in);

}  // namespace reactgan

#pragma once
// The part encoders (one single-layer LSTM per body part over A's joints of that part),
// each as one autograd operation with a hand-written backward through time: the same maths as
// torch::nn::LSTM over the padded sequences, without its per-step ops and autograd nodes.
// A needs no gradient, so only the weights get one. CPU float32 only.
#include <torch/torch.h>

#include <vector>

namespace reactgan {

struct FusedEncoderPart {
  torch::Tensor input;  // [B, T, in]: A's coordinates of this part
  torch::Tensor w_ih, w_hh, b_ih, b_hh;
};

bool fused_encoder_applies(const std::vector<FusedEncoderPart>& parts);
// The parts' states side by side: [B, T, sum of units].
torch::Tensor fused_part_encoders(const std::vector<FusedEncoderPart>& parts);

}  // namespace reactgan

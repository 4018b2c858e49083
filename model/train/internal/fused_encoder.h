#pragma once
// Single-layer LSTMs over whole padded sequences from zero state (the part encoders, one
// per body part over A's joints of that part, and the discriminator's two directions over
// B), each as one autograd operation with a hand-written backward through time: the same
// maths as torch::nn::LSTM, without its per-step ops and autograd nodes. The input gets a
// gradient only where it needs one (B's, not A's). CPU float32 only.
#include <torch/torch.h>

#include <vector>

namespace reactgan {

struct FusedEncoderPart {
  torch::Tensor input;  // [B, T, in]: A's coordinates of this part
  torch::Tensor w_ih, w_hh, b_ih, b_hh;
};

bool fused_lstm_applies(const FusedEncoderPart& lstm);
bool fused_encoder_applies(const std::vector<FusedEncoderPart>& parts);
// One LSTM's states [B, T, units].
torch::Tensor fused_lstm(const FusedEncoderPart& lstm);
// The parts' states side by side: [B, T, sum of units].
torch::Tensor fused_part_encoders(const std::vector<FusedEncoderPart>& parts);

}  // namespace reactgan

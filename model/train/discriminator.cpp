#include "model/train/discriminator.h"

#include "model/train/internal/fused_encoder.h"

namespace reactgan {

torch::Tensor reverse_within_length(const torch::Tensor& x, const torch::Tensor& lengths) {
  const int64_t frames = x.size(1);
  const torch::Tensor steps = torch::arange(frames, lengths.options()).unsqueeze(0);  // [1, T]
  const torch::Tensor len = lengths.unsqueeze(1);                                     // [B, 1]
  const torch::Tensor index = torch::where(steps < len, len - 1 - steps, steps);      // [B, T]
  return x.gather(1, index.unsqueeze(2).expand({x.size(0), frames, x.size(2)}));
}

torch::Tensor judged_input(const ModelConfig& config, const torch::Tensor& b,
                           const torch::Tensor& a) {
  return config.discriminator_sees_a ? torch::cat({b, a}, 2) : b;
}

DualDiscriminatorImpl::DualDiscriminatorImpl(const ModelConfig& config) {
  const int64_t dims = config.joints * 3 * (config.discriminator_sees_a ? 2 : 1);
  const int64_t units = config.discriminator_units;
  forward_lstm = register_module(
      "forward_lstm", torch::nn::LSTM(torch::nn::LSTMOptions(dims, units).batch_first(true)));
  backward_lstm = register_module(
      "backward_lstm", torch::nn::LSTM(torch::nn::LSTMOptions(dims, units).batch_first(true)));
  binary_head = register_module("binary_head", torch::nn::Linear(2 * units, 1));
  class_head =
      register_module("class_head", torch::nn::Linear(2 * units, config.class_count() + 1));
}

torch::Tensor DualDiscriminatorImpl::run(torch::nn::LSTM& lstm, const torch::Tensor& x) {
  if (fused) {
    const auto weights = lstm->named_parameters();  // one lookup: it builds a dictionary
    const FusedEncoderPart fused_inputs{x, weights["weight_ih_l0"], weights["weight_hh_l0"],
                                        weights["bias_ih_l0"], weights["bias_hh_l0"]};
    if (fused_lstm_applies(fused_inputs)) return fused_lstm(fused_inputs);
  }
  return std::get<0>(lstm->forward(x));
}

DiscriminatorOutput DualDiscriminatorImpl::forward(const torch::Tensor& b,
                                                   const torch::Tensor& mask,
                                                   const torch::Tensor& lengths) {
  const torch::Tensor forward_states = run(forward_lstm, b);
  const torch::Tensor backward_states =
      reverse_within_length(run(backward_lstm, reverse_within_length(b, lengths)), lengths);
  // Masked mean over real frames summarises the whole reaction.
  const torch::Tensor weights = (mask / mask.sum(1, true).clamp_min(1.0f)).unsqueeze(2);
  const torch::Tensor summary = (torch::cat({forward_states, backward_states}, 2) * weights).sum(1);
  return {binary_head->forward(summary).squeeze(1), class_head->forward(summary)};
}

}  // namespace reactgan

#pragma once
// The LSTM cell's elementwise part, forward and backward, on contiguous [B, 4D] rows in
// PyTorch's gate order (i, f, g, o): shared by the fused decoder and the fused encoder.
#include <torch/torch.h>

namespace reactgan {

// pre: the pre-activations x W_ih^T + h W_hh^T + b. Writes the activated gates, c(t)
// and h(t) (all views of preallocated buffers).
void lstm_cell_forward(const torch::Tensor& pre, const torch::Tensor& c_prev, torch::Tensor gates,
                       torch::Tensor c_next, torch::Tensor h_next);
// From d h(t) (grad_h) and d c(t) (grad_c, from step t+1; replaced by d c(t-1)) to the
// pre-activations' gradient grad_pre.
void lstm_cell_backward(const torch::Tensor& grad_h, const torch::Tensor& gates,
                        const torch::Tensor& c_prev, const torch::Tensor& c_now,
                        torch::Tensor& grad_c, torch::Tensor grad_pre);

}  // namespace reactgan

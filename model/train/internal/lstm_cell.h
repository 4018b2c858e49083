#pragma once
// The LSTM cell's elementwise part, forward and backward, on `rows` contiguous rows of a
// batch in PyTorch's gate order (i, f, g, o): shared by the fused decoder and the fused
// encoder, which call it on their own share of the batch from each thread.
#include <cstdint>

namespace reactgan {

// pre: the pre-activations x W_ih^T + h W_hh^T + b, [rows, 4d]. Writes the activated
// gates [rows, 4d], c(t) and h(t) [rows, d].
void lstm_cell_forward(const float* pre, const float* c_prev, float* gates, float* c_next,
                       float* h_next, int64_t rows, int64_t d);
// From d h(t) (grad_h) and d c(t) (grad_c, from step t+1; replaced by d c(t-1)) to the
// pre-activations' gradient grad_pre.
void lstm_cell_backward(const float* grad_h, const float* gates, const float* c_prev,
                        const float* c_now, float* grad_c, float* grad_pre, int64_t rows,
                        int64_t d);

}  // namespace reactgan

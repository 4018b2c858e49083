#include "model/train/internal/fused_encoder.h"

#include "model/runtime/small_gemm.h"
#include "model/train/internal/flush_denormals.h"
#include "model/train/internal/fused_op.h"
#include "model/train/internal/lstm_cell.h"

namespace reactgan {

namespace {

using namespace fused;

// A single-layer LSTM over whole padded sequences from zero state: its states [B, T, U].
struct LstmFunction : torch::autograd::Function<LstmFunction> {
  static torch::Tensor forward(AutogradContext* ctx, const torch::Tensor& input,
                               const torch::Tensor& w_ih, const torch::Tensor& w_hh,
                               const torch::Tensor& b_ih, const torch::Tensor& b_hh) {
    const int64_t batch = input.size(0), steps = input.size(1), in = input.size(2),
                  units = w_hh.size(1);
    // Step-major, so that each step's rows are one contiguous block; A's projections for
    // all steps in one product.
    const torch::Tensor x = input.transpose(0, 1).contiguous();  // [T, B, in]
    const torch::Tensor projected = torch::addmm(b_ih + b_hh, x.view({steps * batch, in}), w_ih.t())
                                        .view({steps, batch, 4 * units});
    torch::Tensor h = torch::empty({steps + 1, batch, units}, x.options());
    torch::Tensor c = torch::empty({steps + 1, batch, units}, x.options());
    torch::Tensor gates = torch::empty({steps, batch, 4 * units}, x.options());
    h[0].zero_(), c[0].zero_();
    const torch::Tensor recurrent = w_hh.contiguous();
    const PackedMatrix recurrent_t(recurrent.data_ptr<float>(), units, 4 * units, 1, units);
    float *pre = projected.data_ptr<float>(), *hp = h.data_ptr<float>(), *cp = c.data_ptr<float>(),
          *gp = gates.data_ptr<float>();
    // Each thread runs the whole loop on its own rows of the batch.
    at::parallel_for(0, batch, 1, [&](int64_t begin, int64_t end) {
      const FlushDenormals flush;
      const int64_t rows = end - begin;
      for (int64_t s = 0; s < steps; ++s) {
        float* pre_s = pre + (s * batch + begin) * 4 * units;  // += h(s-1) W_hh^T, in place
        small_gemm(hp + (s * batch + begin) * units, units, rows, recurrent_t, pre_s, 4 * units,
                   Start::accumulate);
        lstm_cell_forward(pre_s, cp + (s * batch + begin) * units,
                          gp + (s * batch + begin) * 4 * units,
                          cp + ((s + 1) * batch + begin) * units,
                          hp + ((s + 1) * batch + begin) * units, rows, units);
      }
    });
    ctx->save_for_backward({w_ih, w_hh});
    ctx->saved_data["x"] = x;
    ctx->saved_data["h"] = h;
    ctx->saved_data["c"] = c;
    ctx->saved_data["gates"] = gates;
    return h.narrow(0, 1, steps).transpose(0, 1).contiguous();
  }

  static tensor_list backward(AutogradContext* ctx, tensor_list grads) {
    const auto saved = ctx->get_saved_variables();
    const torch::Tensor w_ih = saved[0], w_hh = saved[1];
    const torch::Tensor x = ctx->saved_data["x"].toTensor(), h = ctx->saved_data["h"].toTensor(),
                        c = ctx->saved_data["c"].toTensor(),
                        gates = ctx->saved_data["gates"].toTensor();
    const int64_t steps = gates.size(0), batch = gates.size(1), units = w_hh.size(1),
                  in = x.size(2);
    const torch::Tensor grad_out = grads[0].transpose(0, 1).contiguous();  // [T, B, U]
    torch::Tensor grad_gates = torch::empty_like(gates);
    const torch::Tensor recurrent = w_hh.contiguous();
    const PackedMatrix packed(recurrent.data_ptr<float>(), 4 * units, units, units, 1);
    const float *go = grad_out.data_ptr<float>(), *gp = gates.data_ptr<float>(),
                *cp = c.data_ptr<float>();
    float* dz = grad_gates.data_ptr<float>();
    at::parallel_for(0, batch, 1, [&](int64_t begin, int64_t end) {
      const FlushDenormals flush;
      const int64_t rows = end - begin;
      std::vector<float> grad_h(rows * units, 0.0f), grad_c(rows * units, 0.0f),
          grad_h_now(rows * units);  // grad_h: into h(s) from s+1
      for (int64_t s = steps - 1; s >= 0; --s) {
        const int64_t at = (s * batch + begin) * units;
        for (int64_t i = 0; i < rows * units; ++i) grad_h_now[i] = go[at + i] + grad_h[i];
        float* dz_s = dz + (s * batch + begin) * 4 * units;
        lstm_cell_backward(grad_h_now.data(), gp + (s * batch + begin) * 4 * units, cp + at,
                           cp + at + batch * units, grad_c.data(), dz_s, rows, units);
        small_gemm(dz_s, 4 * units, rows, packed, grad_h.data(), units, Start::zero);
      }
    });
    // The weight gradients over all steps, one product each, and the input's where it needs
    // one (the discriminator's B; the encoders' A needs none).
    const torch::Tensor flat_gates = grad_gates.view({steps * batch, 4 * units});
    const torch::Tensor grad_bias = flat_gates.sum(0);
    const torch::Tensor grad_input =
        ctx->needs_input_grad(0)
            ? torch::mm(flat_gates, w_ih).view({steps, batch, in}).transpose(0, 1).contiguous()
            : torch::Tensor();
    return {grad_input, torch::mm(flat_gates.t(), x.view({steps * batch, in})),
            torch::mm(flat_gates.t(), h.narrow(0, 0, steps).reshape({steps * batch, units})),
            grad_bias, grad_bias.clone()};
  }
};

}  // namespace

bool fused_lstm_applies(const FusedEncoderPart& lstm) {
  for (const torch::Tensor* t : {&lstm.input, &lstm.w_ih, &lstm.w_hh, &lstm.b_ih, &lstm.b_hh})
    if (!t->defined() || !t->device().is_cpu() || t->scalar_type() != torch::kFloat) return false;
  return true;
}

bool fused_encoder_applies(const std::vector<FusedEncoderPart>& parts) {
  for (const FusedEncoderPart& part : parts)
    if (!fused_lstm_applies(part)) return false;
  return !parts.empty();
}

torch::Tensor fused_lstm(const FusedEncoderPart& lstm) {
  return LstmFunction::apply(lstm.input, lstm.w_ih, lstm.w_hh, lstm.b_ih, lstm.b_hh);
}

torch::Tensor fused_part_encoders(const std::vector<FusedEncoderPart>& parts) {
  std::vector<torch::Tensor> states;
  for (const FusedEncoderPart& part : parts) states.push_back(fused_lstm(part));
  return torch::cat(states, 2);  // h_s = h_s^1 (+) ... (+) h_s^5
}

}  // namespace reactgan

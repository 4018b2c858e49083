#include "train/internal/fused_decoder.h"

#include <algorithm>
#include <cmath>

#include "train/internal/fused_op.h"
#include "train/internal/lstm_cell.h"

namespace reactgan {

namespace {

using namespace fused;

// Masked energies, as the reference's masked_fill: their softmax weight is exactly 0.
constexpr float kMaskedEnergy = -1e9f;

// The largest saved activation (T x B x S x A: 40 MB at batch 32, T = 40), kept between
// steps: glibc maps blocks that large afresh on every allocation, and page-faulting and
// zeroing 40 MB per step took half of the fused forward. Reused only once no autograd
// graph holds it (one reference: this cache's own).
torch::Tensor reusable_buffer(at::IntArrayRef sizes, const torch::TensorOptions& options) {
  thread_local torch::Tensor cache;
  if (cache.defined() && cache.use_count() == 1 && cache.sizes() == sizes) return cache;
  cache = torch::empty(sizes, options);
  return cache;
}

struct Sizes {
  int64_t batch, steps, units, width, hidden, pose, seen_a, noise;
  int64_t input() const { return pose + width + seen_a + noise; }  // the LSTM's x
  int64_t fused() const { return input() + hidden; }               // [x ; h_prev]
};

// Whether A's frame s is attended to at decoder step t.
bool attended(const float* mask, int64_t batch_row, int64_t s, int64_t t, const Sizes& n,
              bool causal, int64_t lookahead) {
  return mask[batch_row * n.steps + s] > 0 && (!causal || s <= t + lookahead);
}

struct DecoderFunction : torch::autograd::Function<DecoderFunction> {
  // Tensors in FusedDecoderInputs' order; an absent a or noise is an empty tensor.
  static tensor_list forward(AutogradContext* ctx, torch::Tensor keys_in, torch::Tensor states_in,
                             torch::Tensor mask_in, torch::Tensor start, torch::Tensor a_in,
                             torch::Tensor noise_in, torch::Tensor query_weight,
                             torch::Tensor score_weight, torch::Tensor w_ih, torch::Tensor w_hh,
                             torch::Tensor b_ih, torch::Tensor b_hh, torch::Tensor w_out,
                             torch::Tensor b_out, bool residual, bool causal, int64_t lookahead) {
    const torch::Tensor keys = keys_in.contiguous(), states = states_in.contiguous(),
                        mask = mask_in.contiguous(), a = a_in.contiguous(),
                        noise = noise_in.contiguous(), score = score_weight.contiguous();
    const Sizes n{keys.size(0),
                  keys.size(1),
                  keys.size(2),
                  states.size(2),
                  w_hh.size(1),
                  start.size(1),
                  a.numel() ? start.size(1) : 0,
                  noise.numel() ? noise.size(1) : 0};
    TORCH_CHECK(w_ih.size(1) == n.input(), "fused decoder: the LSTM's input size does not match");
    const torch::Tensor weights = torch::cat({w_ih, w_hh}, 1).contiguous();  // [4D, x + D]
    const torch::Tensor bias = (b_ih + b_hh).contiguous();
    const auto options = keys.options();
    torch::Tensor h = torch::empty({n.steps + 1, n.batch, n.hidden}, options);
    torch::Tensor c = torch::empty({n.steps + 1, n.batch, n.hidden}, options);
    h[0].zero_(), c[0].zero_();  // h(-1) = c(-1) = 0
    torch::Tensor fused_inputs = torch::empty({n.steps, n.batch, n.fused()}, options);
    torch::Tensor gates = torch::empty({n.steps, n.batch, 4 * n.hidden}, options);  // activated
    // tanh(k + q) where attended (the rest is never read), and the weights, for backward.
    torch::Tensor hidden = reusable_buffer({n.steps, n.batch, n.steps, n.units}, options);
    torch::Tensor alpha = torch::empty({n.steps, n.batch, n.steps}, options);
    torch::Tensor poses = torch::empty({n.batch, n.steps, n.pose}, options);
    torch::Tensor previous = start.contiguous().clone();
    torch::Tensor query = torch::empty({n.batch, n.units}, options);
    torch::Tensor pre_gates = torch::empty({n.batch, 4 * n.hidden}, options);
    torch::Tensor step = torch::empty({n.batch, n.pose}, options);
    const torch::Tensor query_t = query_weight.t(), weights_t = weights.t(), out_t = w_out.t();

    const float *k = keys.data_ptr<float>(), *hs = states.data_ptr<float>(),
                *m = mask.data_ptr<float>(), *v = score.data_ptr<float>();
    const float *ap = a.numel() ? a.data_ptr<float>() : nullptr,
                *zp = noise.numel() ? noise.data_ptr<float>() : nullptr;
    for (int64_t t = 0; t < n.steps; ++t) {
      const torch::Tensor h_prev = h[t];
      torch::mm_out(query, h_prev, query_t);  // W_q h_dec(t-1)
      const float *q = query.data_ptr<float>(), *hp = h_prev.data_ptr<float>(),
                  *x_prev = previous.data_ptr<float>();
      float *u = hidden[t].data_ptr<float>(), *w = alpha[t].data_ptr<float>(),
            *x = fused_inputs[t].data_ptr<float>();
      at::parallel_for(0, n.batch, 1, [&](int64_t begin, int64_t end) {
        const ConstVector score_v(v, n.units);
        Eigen::VectorXf energy(n.steps);
        for (int64_t b = begin; b < end; ++b) {
          const ConstVector qb(q + b * n.units, n.units);
          for (int64_t s = 0; s < n.steps; ++s) {
            if (!attended(m, b, s, t, n, causal, lookahead)) {
              energy[s] = kMaskedEnergy;
              continue;
            }
            const int64_t at = (b * n.steps + s) * n.units;
            Vector us(u + at, n.units);
            us = (ConstVector(k + at, n.units) + qb).array().tanh();
            energy[s] = us.dot(score_v);
          }
          Vector wb(w + b * n.steps, n.steps);
          wb = (energy.array() - energy.maxCoeff()).exp();
          wb /= wb.sum();
          // x = [x_prev ; r ; (a_t) ; (z)], then h_prev: one GEMM for all four gates.
          float* xb = x + b * n.fused();
          std::copy(x_prev + b * n.pose, x_prev + (b + 1) * n.pose, xb);
          const Eigen::Map<const Eigen::MatrixXf> states_b(hs + b * n.steps * n.width, n.width,
                                                           n.steps);
          Vector(xb + n.pose, n.width).noalias() = states_b * wb;
          float* rest = xb + n.pose + n.width;
          if (ap)
            rest = std::copy(ap + (b * n.steps + t) * n.pose, ap + (b * n.steps + t + 1) * n.pose,
                             rest);
          if (zp) rest = std::copy(zp + b * n.noise, zp + (b + 1) * n.noise, rest);
          std::copy(hp + b * n.hidden, hp + (b + 1) * n.hidden, rest);
        }
      });
      torch::addmm_out(pre_gates, bias, fused_inputs[t], weights_t);
      lstm_cell_forward(pre_gates, c[t], gates[t], c[t + 1], h[t + 1]);
      torch::addmm_out(step, b_out, h[t + 1], out_t);
      if (residual)
        previous.add_(step);
      else
        previous.copy_(step);
      poses.select(1, t).copy_(previous);
    }
    ctx->save_for_backward({states, query_weight, score, weights, w_out});
    ctx->saved_data["h"] = h;
    ctx->saved_data["c"] = c;
    ctx->saved_data["fused_inputs"] = fused_inputs;
    ctx->saved_data["gates"] = gates;
    ctx->saved_data["hidden"] = hidden;
    ctx->saved_data["alpha"] = alpha;
    ctx->saved_data["mask"] = mask;
    ctx->saved_data["sizes"] = std::vector<int64_t>{n.batch,  n.steps, n.units,  n.width,
                                                    n.hidden, n.pose,  n.seen_a, n.noise};
    ctx->saved_data["residual"] = residual;
    ctx->saved_data["causal"] = causal;
    ctx->saved_data["lookahead"] = lookahead;
    torch::Tensor attention = alpha.transpose(0, 1).contiguous();  // [B, T, S]
    ctx->mark_non_differentiable({attention});
    return {poses, attention};
  }

  static tensor_list backward(AutogradContext* ctx, tensor_list grads) {
    const auto saved = ctx->get_saved_variables();
    const torch::Tensor states = saved[0], query_weight = saved[1], score = saved[2],
                        weights = saved[3], w_out = saved[4];
    const torch::Tensor h = ctx->saved_data["h"].toTensor(), c = ctx->saved_data["c"].toTensor(),
                        fused_inputs = ctx->saved_data["fused_inputs"].toTensor(),
                        gates = ctx->saved_data["gates"].toTensor(),
                        hidden = ctx->saved_data["hidden"].toTensor(),
                        alpha = ctx->saved_data["alpha"].toTensor(),
                        mask = ctx->saved_data["mask"].toTensor();
    const std::vector<int64_t> s = ctx->saved_data["sizes"].toIntVector();
    const Sizes n{s[0], s[1], s[2], s[3], s[4], s[5], s[6], s[7]};
    const bool residual = ctx->saved_data["residual"].toBool(),
               causal = ctx->saved_data["causal"].toBool();
    const int64_t lookahead = ctx->saved_data["lookahead"].toInt();
    const auto options = states.options();
    const torch::Tensor grad_poses = grads[0].defined()
                                         ? grads[0].contiguous()
                                         : torch::zeros({n.batch, n.steps, n.pose}, options);

    // Per-step gradients of the three products' outputs, multiplied with their inputs for
    // the weight gradients after the loop.
    torch::Tensor grad_gates = torch::empty({n.steps, n.batch, 4 * n.hidden}, options);
    torch::Tensor grad_steps = torch::empty({n.steps, n.batch, n.pose}, options);
    torch::Tensor grad_queries = torch::zeros({n.steps, n.batch, n.units}, options);
    torch::Tensor grad_keys = torch::zeros({n.batch, n.steps, n.units}, options);
    torch::Tensor grad_states = torch::zeros({n.batch, n.steps, n.width}, options);
    torch::Tensor grad_score_rows = torch::zeros({n.batch, n.units}, options);
    torch::Tensor grad_h = torch::zeros({n.batch, n.hidden}, options);  // into h(t) from t+1
    torch::Tensor grad_c = torch::zeros({n.batch, n.hidden}, options);
    torch::Tensor grad_previous = torch::zeros({n.batch, n.pose}, options);  // into x_hat(t)
    torch::Tensor grad_fused = torch::empty({n.batch, n.fused()}, options);
    torch::Tensor grad_h_out = torch::empty({n.batch, n.hidden}, options);

    const float *hs = states.data_ptr<float>(), *m = mask.data_ptr<float>(),
                *v = score.data_ptr<float>();
    for (int64_t t = n.steps - 1; t >= 0; --t) {
      // x_hat(t) reaches the loss directly and through step t+1.
      torch::Tensor grad_pose = grad_steps[t];
      torch::add_out(grad_pose, grad_poses.select(1, t), grad_previous);
      torch::mm_out(grad_h_out, grad_pose, w_out);
      grad_h_out.add_(grad_h);
      lstm_cell_backward(grad_h_out, gates[t], c[t], c[t + 1], grad_c, grad_gates[t]);
      torch::mm_out(grad_fused, grad_gates[t], weights);  // d [x ; h_prev]
      const float *gx = grad_fused.data_ptr<float>(), *w = alpha[t].data_ptr<float>(),
                  *u = hidden[t].data_ptr<float>();
      float *gk = grad_keys.data_ptr<float>(), *gh = grad_states.data_ptr<float>(),
            *gv = grad_score_rows.data_ptr<float>(), *gq = grad_queries[t].data_ptr<float>();
      at::parallel_for(0, n.batch, 1, [&](int64_t begin, int64_t end) {
        const ConstVector score_v(v, n.units);
        Eigen::VectorXf grad_alpha(n.steps);
        for (int64_t b = begin; b < end; ++b) {
          const ConstVector grad_r(gx + b * n.fused() + n.pose, n.width);
          const ConstVector wb(w + b * n.steps, n.steps);
          const Eigen::Map<const Eigen::MatrixXf> states_b(hs + b * n.steps * n.width, n.width,
                                                           n.steps);
          grad_alpha.noalias() = states_b.transpose() * grad_r;
          Eigen::Map<Eigen::MatrixXf>(gh + b * n.steps * n.width, n.width, n.steps).noalias() +=
              grad_r * wb.transpose();
          const float expected = wb.dot(grad_alpha);  // softmax: d e = a (d a - sum a d a)
          Vector gqb(gq + b * n.units, n.units), gvb(gv + b * n.units, n.units);
          for (int64_t s = 0; s < n.steps; ++s) {
            if (!attended(m, b, s, t, n, causal, lookahead)) continue;
            const float grad_energy = wb[s] * (grad_alpha[s] - expected);
            const int64_t at = (b * n.steps + s) * n.units;
            const ConstVector us(u + at, n.units);
            Vector gks(gk + at, n.units);
            const Eigen::VectorXf grad_pre =
                grad_energy * (score_v.array() * (1.0f - us.array().square())).matrix();
            gks += grad_pre;
            gqb += grad_pre;
            gvb += grad_energy * us;
          }
        }
      });
      // Into h(t-1): the gates' product and the attention's query.
      grad_h.copy_(grad_fused.narrow(1, n.input(), n.hidden));
      grad_h.addmm_(grad_queries[t], query_weight);
      grad_previous.copy_(grad_fused.narrow(1, 0, n.pose));
      if (residual) grad_previous.add_(grad_pose);  // x_hat(t) = x_hat(t-1) + step
    }

    const int64_t rows = n.steps * n.batch;
    const torch::Tensor grad_weights =
        torch::mm(grad_gates.view({rows, 4 * n.hidden}).t(), fused_inputs.view({rows, n.fused()}));
    const torch::Tensor grad_bias = grad_gates.sum(std::vector<int64_t>{0, 1});
    const torch::Tensor grad_w_out = torch::mm(grad_steps.view({rows, n.pose}).t(),
                                               h.narrow(0, 1, n.steps).reshape({rows, n.hidden}));
    const torch::Tensor grad_query_weight = torch::mm(
        grad_queries.view({rows, n.units}).t(), h.narrow(0, 0, n.steps).reshape({rows, n.hidden}));
    const torch::Tensor none;
    return {grad_keys,
            grad_states,
            none,
            grad_previous,
            none,
            none,
            grad_query_weight,
            grad_score_rows.sum(0, true),
            grad_weights.narrow(1, 0, n.input()).contiguous(),
            grad_weights.narrow(1, n.input(), n.hidden).contiguous(),
            grad_bias,
            grad_bias.clone(),
            grad_w_out,
            grad_steps.sum(std::vector<int64_t>{0, 1}),
            none,
            none,
            none};
  }
};

bool cpu_float(const torch::Tensor& t) {
  return !t.defined() || (t.device().is_cpu() && t.scalar_type() == torch::kFloat);
}

}  // namespace

bool fused_decoder_applies(const FusedDecoderInputs& in) {
  for (const torch::Tensor* t :
       {&in.keys, &in.states, &in.mask, &in.start, &in.a, &in.noise, &in.query_weight,
        &in.score_weight, &in.w_ih, &in.w_hh, &in.b_ih, &in.b_hh, &in.w_out, &in.b_out})
    if (!cpu_float(*t)) return false;
  return in.b_ih.defined() && in.b_hh.defined() && in.keys.size(1) == in.mask.size(1);
}

FusedDecoderOutputs fused_attentive_decoder(const FusedDecoderInputs& in) {
  const torch::Tensor empty = torch::empty({0}, in.keys.options());
  const tensor_list out = DecoderFunction::apply(
      in.keys, in.states, in.mask, in.start, in.a.defined() ? in.a : empty,
      in.noise.defined() ? in.noise : empty, in.query_weight, in.score_weight, in.w_ih, in.w_hh,
      in.b_ih, in.b_hh, in.w_out, in.b_out, in.residual, in.causal, in.lookahead);
  return {out[0], out[1]};
}

}  // namespace reactgan

#include "model/train/internal/fused_decoder.h"

#include <algorithm>
#include <cmath>

#include "model/runtime/attention_prior.h"
#include "model/runtime/small_gemm.h"
#include "model/train/internal/flush_denormals.h"
#include "model/train/internal/fused_op.h"
#include "model/train/internal/lstm_cell.h"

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

// The inputs and weights one call reads, as raw views; every per-step buffer is
// step-major [T, B, ...], so that one thread's rows of a step are one contiguous block.
struct Pass {
  Sizes n;
  bool residual, causal;
  int64_t lookahead;
  float attention_prior;                                  // sigma (model/runtime/attention_prior.h)
  const float *keys, *states, *mask, *score, *a, *noise;  // a, noise: null when absent
  float *h, *c, *fused_inputs, *gates, *hidden, *alpha;   // the saved activations
  bool attended(int64_t b, int64_t s, int64_t t) const {
    return mask[b * n.steps + s] > 0 && (!causal || s <= t + lookahead);
  }
  float* at(float* buffer, int64_t t, int64_t b, int64_t width) const {
    return buffer + (t * n.batch + b) * width;
  }
};

// The products' right-hand sides, packed once per call for all frames.
struct ForwardWeights {
  PackedMatrix query;  // W_q^T [D, A]
  PackedMatrix gates;  // [W_ih W_hh]^T [x + D, 4D]
  PackedMatrix out;    // W_out^T [D, P]
  const float *gate_bias, *out_bias;
};
struct BackwardWeights {
  PackedMatrix query;  // W_q [A, D]
  PackedMatrix gates;  // [W_ih W_hh] [4D, x + D]
  PackedMatrix out;    // W_out [P, D]
};

// Frame t of the attention for batch row b: the weights over A's frames, tanh(k + q) for
// backward, and the LSTM's input [x_prev ; r ; (a_t) ; (z) ; h_prev].
void attend(const Pass& p, int64_t t, int64_t b, const float* query, const float* x_prev,
            Eigen::VectorXf& energy) {
  const Sizes& n = p.n;
  const ConstVector score_v(p.score, n.units), qb(query, n.units);
  float* u = p.at(p.hidden, t, b, n.steps * n.units);
  for (int64_t s = 0; s < n.steps; ++s) {
    if (!p.attended(b, s, t)) {
      energy[s] = kMaskedEnergy;
      continue;
    }
    Vector us(u + s * n.units, n.units);
    us = (ConstVector(p.keys + (b * n.steps + s) * n.units, n.units) + qb).array().tanh();
    energy[s] = us.dot(score_v) + attention_prior_energy(s, t, p.attention_prior);
  }
  Vector wb(p.at(p.alpha, t, b, n.steps), n.steps);
  wb = (energy.array() - energy.maxCoeff()).exp();
  wb /= wb.sum();
  float* xb = p.at(p.fused_inputs, t, b, n.fused());
  std::copy(x_prev, x_prev + n.pose, xb);
  const Eigen::Map<const Eigen::MatrixXf> states_b(p.states + b * n.steps * n.width, n.width,
                                                   n.steps);
  Vector(xb + n.pose, n.width).noalias() = states_b * wb;
  float* rest = xb + n.pose + n.width;
  if (p.a) rest = std::copy_n(p.a + (b * n.steps + t) * n.pose, n.pose, rest);
  if (p.noise) rest = std::copy_n(p.noise + b * n.noise, n.noise, rest);
  std::copy_n(p.at(p.h, t, b, n.hidden), n.hidden, rest);
}

// The whole loop over B's frames for batch rows [begin, end): rows are independent, so
// each thread runs its own share without waiting for the others at any frame.
void forward_rows(const Pass& p, const ForwardWeights& w, float* previous, float* poses,
                  int64_t begin, int64_t end) {
  const Sizes& n = p.n;
  const int64_t rows = end - begin;
  std::vector<float> query(rows * n.units), pre_gates(rows * 4 * n.hidden), step(rows * n.pose);
  Eigen::VectorXf energy(n.steps);
  for (int64_t t = 0; t < n.steps; ++t) {
    small_gemm(p.at(p.h, t, begin, n.hidden), n.hidden, rows, w.query, query.data(), n.units,
               Start::zero);  // W_q h_dec(t-1)
    for (int64_t b = begin; b < end; ++b)
      attend(p, t, b, query.data() + (b - begin) * n.units, previous + b * n.pose, energy);
    small_gemm(p.at(p.fused_inputs, t, begin, n.fused()), n.fused(), rows, w.gates,
               pre_gates.data(), 4 * n.hidden, Start::bias, w.gate_bias);
    lstm_cell_forward(pre_gates.data(), p.at(p.c, t, begin, n.hidden),
                      p.at(p.gates, t, begin, 4 * n.hidden), p.at(p.c, t + 1, begin, n.hidden),
                      p.at(p.h, t + 1, begin, n.hidden), rows, n.hidden);
    small_gemm(p.at(p.h, t + 1, begin, n.hidden), n.hidden, rows, w.out, step.data(), n.pose,
               Start::bias, w.out_bias);
    for (int64_t b = begin; b < end; ++b) {
      Vector x(previous + b * n.pose, n.pose);
      const ConstVector stepped(step.data() + (b - begin) * n.pose, n.pose);
      if (p.residual)
        x += stepped;
      else
        x = stepped;
      std::copy_n(x.data(), n.pose, poses + (b * n.steps + t) * n.pose);
    }
  }
}

// The gradients the loop writes per batch row (all [B, ...] or step-major [T, B, ...]).
struct Gradients {
  const float* poses;  // [B, T, P] from the loss
  float* gates;        // [T, B, 4D]
  float* steps;        // [T, B, P]: into each frame's output layer
  float* queries;      // [T, B, A]
  float* keys;         // [B, S, A]
  float* states;       // [B, S, E]
  float* score_rows;   // [B, A]
  float* previous;     // [B, P]: into x_hat(t) from t+1; at the end into the start
};

// Frame t of the attention's backward for batch row b, from d r (grad_r).
void attend_backward(const Pass& p, const Gradients& g, int64_t t, int64_t b,
                     const float* grad_r_in, Eigen::VectorXf& grad_alpha) {
  const Sizes& n = p.n;
  const ConstVector score_v(p.score, n.units), grad_r(grad_r_in, n.width);
  const ConstVector wb(p.at(p.alpha, t, b, n.steps), n.steps);
  const float* u = p.at(p.hidden, t, b, n.steps * n.units);
  const Eigen::Map<const Eigen::MatrixXf> states_b(p.states + b * n.steps * n.width, n.width,
                                                   n.steps);
  grad_alpha.noalias() = states_b.transpose() * grad_r;
  Eigen::Map<Eigen::MatrixXf>(g.states + b * n.steps * n.width, n.width, n.steps).noalias() +=
      grad_r * wb.transpose();
  const float expected = wb.dot(grad_alpha);  // softmax: d e = a (d a - sum a d a)
  Vector gqb(g.queries + (t * n.batch + b) * n.units, n.units),
      gvb(g.score_rows + b * n.units, n.units);
  for (int64_t s = 0; s < n.steps; ++s) {
    if (!p.attended(b, s, t)) continue;
    const float grad_energy = wb[s] * (grad_alpha[s] - expected);
    const ConstVector us(u + s * n.units, n.units);
    Vector gks(g.keys + (b * n.steps + s) * n.units, n.units);
    const Eigen::VectorXf grad_pre =
        grad_energy * (score_v.array() * (1.0f - us.array().square())).matrix();
    gks += grad_pre;
    gqb += grad_pre;
    gvb += grad_energy * us;
  }
}

// Backward through time for batch rows [begin, end), each thread on its own rows.
void backward_rows(const Pass& p, const BackwardWeights& w, const Gradients& g, int64_t begin,
                   int64_t end) {
  const Sizes& n = p.n;
  const int64_t rows = end - begin, d = n.hidden;
  std::vector<float> grad_h(rows * d, 0.0f), grad_c(rows * d, 0.0f), grad_h_out(rows * d),
      grad_fused(rows * n.fused());
  Eigen::VectorXf grad_alpha(n.steps);
  for (int64_t t = n.steps - 1; t >= 0; --t) {
    // x_hat(t) reaches the loss directly and through step t+1.
    float* grad_pose = g.steps + (t * n.batch + begin) * n.pose;
    for (int64_t b = begin; b < end; ++b)
      Vector(grad_pose + (b - begin) * n.pose, n.pose) =
          ConstVector(g.poses + (b * n.steps + t) * n.pose, n.pose) +
          ConstVector(g.previous + b * n.pose, n.pose);
    grad_h_out = grad_h;
    small_gemm(grad_pose, n.pose, rows, w.out, grad_h_out.data(), d, Start::accumulate);
    float* grad_gates = p.at(g.gates, t, begin, 4 * d);
    lstm_cell_backward(grad_h_out.data(), p.at(p.gates, t, begin, 4 * d), p.at(p.c, t, begin, d),
                       p.at(p.c, t + 1, begin, d), grad_c.data(), grad_gates, rows, d);
    small_gemm(grad_gates, 4 * d, rows, w.gates, grad_fused.data(), n.fused(),
               Start::zero);  // d [x ; h_prev]
    for (int64_t b = begin; b < end; ++b)
      attend_backward(p, g, t, b, grad_fused.data() + (b - begin) * n.fused() + n.pose, grad_alpha);
    // Into h(t-1): the gates' product and the attention's query; into x_hat(t-1).
    for (int64_t r = 0; r < rows; ++r) {
      const float* row = grad_fused.data() + r * n.fused();
      std::copy_n(row + n.input(), d, grad_h.data() + r * d);
      Vector x(g.previous + (begin + r) * n.pose, n.pose);
      x = ConstVector(row, n.pose);
      if (p.residual) x += ConstVector(grad_pose + r * n.pose, n.pose);  // x(t) = x(t-1) + step
    }
    small_gemm(g.queries + (t * n.batch + begin) * n.units, n.units, rows, w.query, grad_h.data(),
               d, Start::accumulate);
  }
}

struct DecoderFunction : torch::autograd::Function<DecoderFunction> {
  // Tensors in FusedDecoderInputs' order; an absent a or noise is an empty tensor.
  static tensor_list forward(AutogradContext* ctx, torch::Tensor keys_in, torch::Tensor states_in,
                             torch::Tensor mask_in, torch::Tensor start, torch::Tensor a_in,
                             torch::Tensor noise_in, torch::Tensor query_weight_in,
                             torch::Tensor score_weight, torch::Tensor w_ih, torch::Tensor w_hh,
                             torch::Tensor b_ih, torch::Tensor b_hh, torch::Tensor w_out_in,
                             torch::Tensor b_out_in, bool residual, bool causal, int64_t lookahead,
                             double attention_prior) {
    const torch::Tensor keys = keys_in.contiguous(), states = states_in.contiguous(),
                        mask = mask_in.contiguous(), a = a_in.contiguous(),
                        noise = noise_in.contiguous(), score = score_weight.contiguous(),
                        query_weight = query_weight_in.contiguous(), w_out = w_out_in.contiguous(),
                        b_out = b_out_in.contiguous();
    const Sizes n = sizes_of(keys, states, w_hh, start, a, noise);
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

    const Pass pass = make_pass(n, residual, causal, lookahead, attention_prior, keys, states, mask,
                                score, a, noise, h, c, fused_inputs, gates, hidden, alpha);
    const float* wp = weights.data_ptr<float>();
    const ForwardWeights packed{
        PackedMatrix(query_weight.data_ptr<float>(), n.hidden, n.units, 1, n.hidden),
        PackedMatrix(wp, n.fused(), 4 * n.hidden, 1, n.fused()),
        PackedMatrix(w_out.data_ptr<float>(), n.hidden, n.pose, 1, n.hidden),
        bias.data_ptr<float>(), b_out.data_ptr<float>()};
    float *previous_p = previous.data_ptr<float>(), *poses_p = poses.data_ptr<float>();
    at::parallel_for(0, n.batch, 1, [&](int64_t begin, int64_t end) {
      const FlushDenormals flush;
      forward_rows(pass, packed, previous_p, poses_p, begin, end);
    });

    ctx->save_for_backward({states, query_weight, score, weights, w_out});
    save_activations(ctx, {h, c, fused_inputs, gates, hidden, alpha, mask}, n);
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
    const Activations act = saved_activations(ctx);
    const torch::Tensor &h = act.h, &c = act.c, &fused_inputs = act.fused_inputs,
                        &gates = act.gates, &hidden = act.hidden, &alpha = act.alpha,
                        &mask = act.mask;
    const Sizes n = saved_sizes(ctx);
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
    torch::Tensor grad_previous = torch::zeros({n.batch, n.pose}, options);

    const Pass pass =
        make_pass(n, ctx->saved_data["residual"].toBool(), ctx->saved_data["causal"].toBool(),
                  ctx->saved_data["lookahead"].toInt(), 0.0, torch::Tensor(), states, mask, score,
                  torch::Tensor(), torch::Tensor(), h, c, fused_inputs, gates, hidden, alpha);
    const BackwardWeights packed{
        PackedMatrix(query_weight.data_ptr<float>(), n.units, n.hidden, n.hidden, 1),
        PackedMatrix(weights.data_ptr<float>(), 4 * n.hidden, n.fused(), n.fused(), 1),
        PackedMatrix(w_out.data_ptr<float>(), n.pose, n.hidden, n.hidden, 1)};
    const Gradients g{grad_poses.data_ptr<float>(),      grad_gates.data_ptr<float>(),
                      grad_steps.data_ptr<float>(),      grad_queries.data_ptr<float>(),
                      grad_keys.data_ptr<float>(),       grad_states.data_ptr<float>(),
                      grad_score_rows.data_ptr<float>(), grad_previous.data_ptr<float>()};
    at::parallel_for(0, n.batch, 1, [&](int64_t begin, int64_t end) {
      const FlushDenormals flush;
      backward_rows(pass, packed, g, begin, end);
    });

    return input_gradients(n, act, grad_gates, grad_steps, grad_queries, grad_keys, grad_states,
                           grad_score_rows, grad_previous);
  }

  // The activations forward keeps for backward (beside the saved variables).
  struct Activations {
    torch::Tensor h, c, fused_inputs, gates, hidden, alpha, mask;
  };

  static Sizes sizes_of(const torch::Tensor& keys, const torch::Tensor& states,
                        const torch::Tensor& w_hh, const torch::Tensor& start,
                        const torch::Tensor& a, const torch::Tensor& noise) {
    return Sizes{keys.size(0),
                 keys.size(1),
                 keys.size(2),
                 states.size(2),
                 w_hh.size(1),
                 start.size(1),
                 a.numel() ? start.size(1) : 0,
                 noise.numel() ? noise.size(1) : 0};
  }

  static void save_activations(AutogradContext* ctx, const Activations& act, const Sizes& n) {
    ctx->saved_data["h"] = act.h;
    ctx->saved_data["c"] = act.c;
    ctx->saved_data["fused_inputs"] = act.fused_inputs;
    ctx->saved_data["gates"] = act.gates;
    ctx->saved_data["hidden"] = act.hidden;
    ctx->saved_data["alpha"] = act.alpha;
    ctx->saved_data["mask"] = act.mask;
    ctx->saved_data["sizes"] = std::vector<int64_t>{n.batch,  n.steps, n.units,  n.width,
                                                    n.hidden, n.pose,  n.seen_a, n.noise};
  }

  static Activations saved_activations(AutogradContext* ctx) {
    auto get = [&](const char* name) { return ctx->saved_data[name].toTensor(); };
    return {get("h"),      get("c"),     get("fused_inputs"), get("gates"),
            get("hidden"), get("alpha"), get("mask")};
  }

  static Sizes saved_sizes(AutogradContext* ctx) {
    const std::vector<int64_t> s = ctx->saved_data["sizes"].toIntVector();
    return Sizes{s[0], s[1], s[2], s[3], s[4], s[5], s[6], s[7]};
  }

  // Every input's gradient, in forward's order: the weight gradients are one product each
  // of the per-step gradients with the inputs of their products, over all frames.
  static tensor_list input_gradients(
      const Sizes& n, const Activations& act, const torch::Tensor& grad_gates,
      const torch::Tensor& grad_steps, const torch::Tensor& grad_queries,
      const torch::Tensor& grad_keys, const torch::Tensor& grad_states,
      const torch::Tensor& grad_score_rows, const torch::Tensor& grad_previous) {
    const int64_t rows = n.steps * n.batch;
    const torch::Tensor grad_weights = torch::mm(grad_gates.view({rows, 4 * n.hidden}).t(),
                                                 act.fused_inputs.view({rows, n.fused()}));
    const torch::Tensor grad_bias = grad_gates.sum(std::vector<int64_t>{0, 1});
    const torch::Tensor grad_w_out = torch::mm(
        grad_steps.view({rows, n.pose}).t(), act.h.narrow(0, 1, n.steps).reshape({rows, n.hidden}));
    const torch::Tensor grad_query_weight =
        torch::mm(grad_queries.view({rows, n.units}).t(),
                  act.h.narrow(0, 0, n.steps).reshape({rows, n.hidden}));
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
            none,
            none};
  }

  // attention_prior only matters forward: backward reads the weights forward saved.
  static Pass make_pass(const Sizes& n, bool residual, bool causal, int64_t lookahead,
                        double attention_prior, const torch::Tensor& keys,
                        const torch::Tensor& states, const torch::Tensor& mask,
                        const torch::Tensor& score, const torch::Tensor& a,
                        const torch::Tensor& noise, const torch::Tensor& h, const torch::Tensor& c,
                        const torch::Tensor& fused_inputs, const torch::Tensor& gates,
                        const torch::Tensor& hidden, const torch::Tensor& alpha) {
    auto read = [](const torch::Tensor& t) {
      return t.defined() && t.numel() ? t.data_ptr<float>() : nullptr;
    };
    return Pass{n,
                residual,
                causal,
                lookahead,
                static_cast<float>(attention_prior),
                read(keys),
                read(states),
                read(mask),
                read(score),
                read(a),
                read(noise),
                h.data_ptr<float>(),
                c.data_ptr<float>(),
                fused_inputs.data_ptr<float>(),
                gates.data_ptr<float>(),
                hidden.data_ptr<float>(),
                alpha.data_ptr<float>()};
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
  const tensor_list out =
      DecoderFunction::apply(in.keys, in.states, in.mask, in.start, in.a.defined() ? in.a : empty,
                             in.noise.defined() ? in.noise : empty, in.query_weight,
                             in.score_weight, in.w_ih, in.w_hh, in.b_ih, in.b_hh, in.w_out,
                             in.b_out, in.residual, in.causal, in.lookahead, in.attention_prior);
  return {out[0], out[1]};
}

}  // namespace reactgan

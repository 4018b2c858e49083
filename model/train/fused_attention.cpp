#include "model/train/internal/fused_attention.h"

#include "model/train/internal/fused_op.h"

namespace reactgan {

namespace {

using namespace fused;

bool fusable(std::initializer_list<const torch::Tensor*> tensors) {
  for (const torch::Tensor* t : tensors)
    if (!t->device().is_cpu() || t->scalar_type() != torch::kFloat) return false;
  return true;
}

struct EnergyFunction : torch::autograd::Function<EnergyFunction> {
  static torch::Tensor forward(AutogradContext* ctx, const torch::Tensor& keys_in,
                               const torch::Tensor& query_in, const torch::Tensor& score_in) {
    const torch::Tensor keys = keys_in.contiguous(), query = query_in.contiguous(),
                        score = score_in.contiguous();
    const int64_t batch = keys.size(0), steps = keys.size(1), units = keys.size(2);
    torch::Tensor hidden = torch::empty_like(keys);  // tanh(keys + query), for backward
    torch::Tensor energy = torch::empty({batch, steps}, keys.options());
    const float *k = keys.data_ptr<float>(), *q = query.data_ptr<float>(),
                *v = score.data_ptr<float>();
    float *t = hidden.data_ptr<float>(), *e = energy.data_ptr<float>();
    at::parallel_for(0, batch, 1, [&](int64_t begin, int64_t end) {
      const ConstVector weights(v, units);
      for (int64_t b = begin; b < end; ++b) {
        const ConstVector qb(q + b * units, units);
        for (int64_t s = 0; s < steps; ++s) {
          const int64_t at = (b * steps + s) * units;
          Vector ts(t + at, units);
          ts = (ConstVector(k + at, units) + qb).array().tanh();
          e[b * steps + s] = ts.dot(weights);
        }
      }
    });
    ctx->save_for_backward({hidden, score});
    return energy;
  }

  static tensor_list backward(AutogradContext* ctx, tensor_list grads) {
    const auto saved = ctx->get_saved_variables();
    const torch::Tensor hidden = saved[0], score = saved[1];
    const torch::Tensor grad = grads[0].contiguous();  // [B, S]
    const int64_t batch = hidden.size(0), steps = hidden.size(1), units = hidden.size(2);
    torch::Tensor grad_keys = torch::empty_like(hidden);
    torch::Tensor grad_query = torch::zeros({batch, units}, hidden.options());
    torch::Tensor grad_score_rows = torch::zeros({batch, units}, hidden.options());
    const float *t = hidden.data_ptr<float>(), *v = score.data_ptr<float>(),
                *g = grad.data_ptr<float>();
    float *gk = grad_keys.data_ptr<float>(), *gq = grad_query.data_ptr<float>(),
          *gv = grad_score_rows.data_ptr<float>();
    at::parallel_for(0, batch, 1, [&](int64_t begin, int64_t end) {
      const ConstVector weights(v, units);
      for (int64_t b = begin; b < end; ++b) {
        Vector gqb(gq + b * units, units), gvb(gv + b * units, units);
        for (int64_t s = 0; s < steps; ++s) {
          const int64_t at = (b * steps + s) * units;
          const float gs = g[b * steps + s];
          const ConstVector ts(t + at, units);
          Vector gks(gk + at, units);
          // d tanh = 1 - tanh^2
          gks = gs * (weights.array() * (1.0f - ts.array().square())).matrix();
          gqb += gks;
          gvb += gs * ts;
        }
      }
    });
    return {grad_keys, grad_query, grad_score_rows.sum(0, true)};
  }
};

struct ContextFunction : torch::autograd::Function<ContextFunction> {
  static torch::Tensor forward(AutogradContext* ctx, const torch::Tensor& weights_in,
                               const torch::Tensor& states_in) {
    const torch::Tensor weights = weights_in.contiguous(), states = states_in.contiguous();
    const int64_t batch = states.size(0), steps = states.size(1), width = states.size(2);
    torch::Tensor context = torch::empty({batch, width}, states.options());
    const float *w = weights.data_ptr<float>(), *h = states.data_ptr<float>();
    float* r = context.data_ptr<float>();
    at::parallel_for(0, batch, 1, [&](int64_t begin, int64_t end) {
      for (int64_t b = begin; b < end; ++b) {
        // states[b] as [E, S] column-major: one column per step.
        const Eigen::Map<const Eigen::MatrixXf> hb(h + b * steps * width, width, steps);
        Vector(r + b * width, width).noalias() = hb * ConstVector(w + b * steps, steps);
      }
    });
    ctx->save_for_backward({weights, states});
    return context;
  }

  static tensor_list backward(AutogradContext* ctx, tensor_list grads) {
    const auto saved = ctx->get_saved_variables();
    const torch::Tensor weights = saved[0], states = saved[1];
    const torch::Tensor grad = grads[0].contiguous();  // [B, E]
    const int64_t batch = states.size(0), steps = states.size(1), width = states.size(2);
    torch::Tensor grad_weights = torch::empty_like(weights);
    torch::Tensor grad_states = torch::empty_like(states);
    const float *w = weights.data_ptr<float>(), *h = states.data_ptr<float>(),
                *g = grad.data_ptr<float>();
    float *gw = grad_weights.data_ptr<float>(), *gh = grad_states.data_ptr<float>();
    at::parallel_for(0, batch, 1, [&](int64_t begin, int64_t end) {
      for (int64_t b = begin; b < end; ++b) {
        const Eigen::Map<const Eigen::MatrixXf> hb(h + b * steps * width, width, steps);
        const ConstVector gb(g + b * width, width);
        Vector(gw + b * steps, steps).noalias() = hb.transpose() * gb;
        Eigen::Map<Eigen::MatrixXf>(gh + b * steps * width, width, steps).noalias() =
            gb * ConstVector(w + b * steps, steps).transpose();
      }
    });
    return {grad_weights, grad_states};
  }
};

}  // namespace

torch::Tensor reference_attention_energy(const torch::Tensor& keys, const torch::Tensor& query,
                                         const torch::Tensor& score_weight) {
  return torch::matmul(torch::tanh(keys + query.unsqueeze(1)), score_weight.t()).squeeze(-1);
}

torch::Tensor reference_attention_context(const torch::Tensor& weights,
                                          const torch::Tensor& states) {
  return (weights.unsqueeze(2) * states).sum(1);
}

torch::Tensor fused_attention_energy(const torch::Tensor& keys, const torch::Tensor& query,
                                     const torch::Tensor& score_weight) {
  if (!fusable({&keys, &query, &score_weight}))
    return reference_attention_energy(keys, query, score_weight);
  return EnergyFunction::apply(keys, query, score_weight);
}

torch::Tensor fused_attention_context(const torch::Tensor& weights, const torch::Tensor& states) {
  if (!fusable({&weights, &states})) return reference_attention_context(weights, states);
  return ContextFunction::apply(weights, states);
}

}  // namespace reactgan

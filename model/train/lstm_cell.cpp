#include "train/internal/lstm_cell.h"

#include "train/internal/fused_op.h"

namespace reactgan {

using namespace fused;

void lstm_cell_forward(const torch::Tensor& pre, const torch::Tensor& c_prev, torch::Tensor gates,
                       torch::Tensor c_next, torch::Tensor h_next) {
  const int64_t batch = pre.size(0), d = pre.size(1) / 4;
  const float *z = pre.data_ptr<float>(), *cp = c_prev.data_ptr<float>();
  float *g = gates.data_ptr<float>(), *cn = c_next.data_ptr<float>(),
        *hn = h_next.data_ptr<float>();
  at::parallel_for(0, batch, 1, [&](int64_t begin, int64_t end) {
    for (int64_t b = begin; b < end; ++b) {
      const ConstArray zb(z + b * 4 * d, 4 * d);
      Array gb(g + b * 4 * d, 4 * d);
      gb = 1.0f / (1.0f + (-zb).exp());  // sigmoid for i, f and o; g's tanh below
      gb.segment(2 * d, d) = zb.segment(2 * d, d).tanh();
      Array cell(cn + b * d, d);
      cell = gb.segment(d, d) * ConstArray(cp + b * d, d) + gb.head(d) * gb.segment(2 * d, d);
      Array(hn + b * d, d) = gb.segment(3 * d, d) * cell.tanh();
    }
  });
}

void lstm_cell_backward(const torch::Tensor& grad_h, const torch::Tensor& gates,
                        const torch::Tensor& c_prev, const torch::Tensor& c_now,
                        torch::Tensor& grad_c, torch::Tensor grad_pre) {
  const int64_t batch = gates.size(0), d = gates.size(1) / 4;
  const float *dh = grad_h.data_ptr<float>(), *g = gates.data_ptr<float>(),
              *cp = c_prev.data_ptr<float>(), *cn = c_now.data_ptr<float>();
  float *dc = grad_c.data_ptr<float>(), *dz = grad_pre.data_ptr<float>();
  at::parallel_for(0, batch, 1, [&](int64_t begin, int64_t end) {
    Eigen::ArrayXf tc(d), dcell(d);
    for (int64_t b = begin; b < end; ++b) {
      const ConstArray gb(g + b * 4 * d, 4 * d), dhb(dh + b * d, d);
      const auto i = gb.head(d), f = gb.segment(d, d), cand = gb.segment(2 * d, d),
                 o = gb.segment(3 * d, d);
      Array dcb(dc + b * d, d), dzb(dz + b * 4 * d, 4 * d);
      tc = ConstArray(cn + b * d, d).tanh();
      dcell = dhb * o * (1.0f - tc.square()) + dcb;
      dzb.head(d) = dcell * cand * i * (1.0f - i);
      dzb.segment(d, d) = dcell * ConstArray(cp + b * d, d) * f * (1.0f - f);
      dzb.segment(2 * d, d) = dcell * i * (1.0f - cand.square());
      dzb.segment(3 * d, d) = dhb * tc * o * (1.0f - o);
      dcb = dcell * f;
    }
  });
}

}  // namespace reactgan

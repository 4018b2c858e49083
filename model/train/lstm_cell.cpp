#include "model/train/internal/lstm_cell.h"

#include <Eigen/Core>

namespace reactgan {

namespace {
using Array = Eigen::Map<Eigen::ArrayXf>;
using ConstArray = Eigen::Map<const Eigen::ArrayXf>;
}  // namespace

void lstm_cell_forward(const float* pre, const float* c_prev, float* gates, float* c_next,
                       float* h_next, int64_t rows, int64_t d) {
  for (int64_t b = 0; b < rows; ++b) {
    const ConstArray zb(pre + b * 4 * d, 4 * d);
    Array gb(gates + b * 4 * d, 4 * d);
    gb = 1.0f / (1.0f + (-zb).exp());  // sigmoid for i, f and o; g's tanh below
    gb.segment(2 * d, d) = zb.segment(2 * d, d).tanh();
    Array cell(c_next + b * d, d);
    cell = gb.segment(d, d) * ConstArray(c_prev + b * d, d) + gb.head(d) * gb.segment(2 * d, d);
    Array(h_next + b * d, d) = gb.segment(3 * d, d) * cell.tanh();
  }
}

void lstm_cell_backward(const float* grad_h, const float* gates, const float* c_prev,
                        const float* c_now, float* grad_c, float* grad_pre, int64_t rows,
                        int64_t d) {
  Eigen::ArrayXf tc(d), dcell(d);
  for (int64_t b = 0; b < rows; ++b) {
    const ConstArray gb(gates + b * 4 * d, 4 * d), dhb(grad_h + b * d, d);
    const auto i = gb.head(d), f = gb.segment(d, d), cand = gb.segment(2 * d, d),
               o = gb.segment(3 * d, d);
    Array dcb(grad_c + b * d, d), dzb(grad_pre + b * 4 * d, 4 * d);
    tc = ConstArray(c_now + b * d, d).tanh();
    dcell = dhb * o * (1.0f - tc.square()) + dcb;
    dzb.head(d) = dcell * cand * i * (1.0f - i);
    dzb.segment(d, d) = dcell * ConstArray(c_prev + b * d, d) * f * (1.0f - f);
    dzb.segment(2 * d, d) = dcell * i * (1.0f - cand.square());
    dzb.segment(3 * d, d) = dhb * tc * o * (1.0f - o);
    dcb = dcell * f;
  }
}

}  // namespace reactgan

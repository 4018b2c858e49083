#include "model/runtime/lstm_weights.h"

namespace reactgan::runtime {

namespace {
template <typename Block>
auto sigmoid(const Block& x) {
  // 0.5 * (1 + tanh(x/2)) is exact and uses the vectorised tanh.
  return (0.5f * (1.0f + (0.5f * x.array()).tanh()));
}
}  // namespace

void lstm_cell_update(const Eigen::Ref<const Eigen::MatrixXf>& z, Eigen::Ref<Eigen::MatrixXf> h,
                      Eigen::Ref<Eigen::MatrixXf> c) {
  const Eigen::Index n = h.rows();
  const auto i = sigmoid(z.topRows(n));
  const auto f = sigmoid(z.middleRows(n, n));
  const auto g = z.middleRows(2 * n, n).array().tanh();
  const auto o = sigmoid(z.bottomRows(n));
  c.array() = f * c.array() + i * g;
  h.array() = o * c.array().tanh();
}

}  // namespace reactgan::runtime

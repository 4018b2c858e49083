#pragma once
// One LSTM layer's weights in PyTorch's layout (gates i, f, g, o stacked in rows), with the
// input and recurrent matrices fused side by side so a step is one matrix product.
#include <Eigen/Core>

#include "model/runtime/small_gemm.h"

namespace reactgan::runtime {

using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct LstmWeights {
  RowMatrix input;                  // [4H, in]
  RowMatrix recurrent;              // [4H, H]
  Eigen::VectorXf bias;             // bias_ih + bias_hh, [4H]
  fused::PackedMatrix recurrent_t;  // recurrent's transpose, packed for small_gemm
  int units() const { return static_cast<int>(recurrent.cols()); }
};

// Gate pre-activations z [4H, B] -> new (h, c) [H, B] in place (vectors bind as B = 1).
void lstm_cell_update(const Eigen::Ref<const Eigen::MatrixXf>& z, Eigen::Ref<Eigen::MatrixXf> h,
                      Eigen::Ref<Eigen::MatrixXf> c);

}  // namespace reactgan::runtime

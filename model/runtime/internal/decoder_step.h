#pragma once
// The attention and decoder step of the generator, shared by the offline forward pass
// (RuntimeGenerator::forward, a batch of whole clips) and the streaming reactor (one frame
// at a time), so the two cannot compute B differently.
#include <Eigen/Core>

#include "model/runtime/runtime_generator.h"
#include "model/runtime/small_gemm.h"

namespace reactgan::runtime {

// out = start + W x for every column of x, with W's transpose packed (Weights::*_t): out is
// [W's rows, x's columns], sized by the caller; bias (W's rows) is read with Start::bias.
template <typename In, typename Out>
void packed_product(const fused::PackedMatrix& w_t, const In& x, Out&& out, fused::Start start,
                    const float* bias = nullptr) {
  eigen_assert(x.rows() == w_t.rows() && out.rows() == w_t.columns() && out.cols() == x.cols());
  fused::small_gemm(x.data(), x.outerStride(), x.cols(), w_t, out.data(), out.outerStride(), start,
                    bias);
}

// Attention of one query over the first `visible` of A's frames: alpha = softmax over s of
// score . tanh(key_s + query). keys: [A, frames], one contiguous column per frame.
// hidden: scratch of A rows (kept by the caller so that no step allocates). step: the
// decoder step t, for the prior on time (prior_sigma, model/runtime/attention_prior.h).
void attention_weights(const Eigen::Ref<const Eigen::MatrixXf>& keys, int visible,
                       const Eigen::Ref<const Eigen::VectorXf>& query, const Eigen::VectorXf& score,
                       Eigen::VectorXf& hidden, Eigen::VectorXf& alpha, int step = 0,
                       float prior_sigma = 0);

// One decoder step for every column of step_input, whose [x_prev ; r ; (a_t)] rows the
// caller has filled: appends h, runs the LSTM cell and the output layer, and writes the
// pose (a step from x_prev for residual models) back as the next x_prev. h and c: the
// decoder state [D, B], updated. Returns the new x_prev [state_dims, B]: the poses, or the decoder
// frames' states.
Eigen::MatrixXf decoder_step(const RuntimeGenerator::Weights& w, const GeneratorShape& shape,
                             Eigen::Ref<Eigen::MatrixXf> step_input, Eigen::Ref<Eigen::MatrixXf> h,
                             Eigen::Ref<Eigen::MatrixXf> c);
// decoder_step with the split weights (Weights::decoder_rest): step_input holds
// [x_prev ; (a_t) ; (z) ; h], without r, and context_term the context's part of the cell's
// input, decoder_context times r [4D, B].
Eigen::MatrixXf decoder_step_folded(const RuntimeGenerator::Weights& w, const GeneratorShape& shape,
                                    Eigen::Ref<Eigen::MatrixXf> step_input,
                                    const Eigen::MatrixXf& context_term,
                                    Eigen::Ref<Eigen::MatrixXf> h, Eigen::Ref<Eigen::MatrixXf> c);

}  // namespace reactgan::runtime

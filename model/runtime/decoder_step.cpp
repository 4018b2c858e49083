#include "model/runtime/internal/decoder_step.h"

#include "model/runtime/attention_prior.h"

namespace reactgan::runtime {

void attention_weights(const Eigen::Ref<const Eigen::MatrixXf>& keys, int visible,
                       const Eigen::Ref<const Eigen::VectorXf>& query, const Eigen::VectorXf& score,
                       Eigen::VectorXf& hidden, Eigen::VectorXf& alpha, int step,
                       float prior_sigma) {
  alpha.resize(visible);
  for (int s = 0; s < visible; ++s) {  // one contiguous column at a time: tanh and dot vectorise
    hidden = keys.col(s) + query;
    alpha[s] =
        hidden.array().tanh().matrix().dot(score) + attention_prior_energy(s, step, prior_sigma);
  }
  const float peak = alpha.maxCoeff();
  alpha = (alpha.array() - peak).exp();
  alpha /= alpha.sum();
}

namespace {

// The cell update from its input z [4D, B], the output layer, and the pose written back as
// the next x_prev (the first dims rows of step_input).
Eigen::MatrixXf finish_step(const RuntimeGenerator::Weights& w, const GeneratorShape& shape,
                            const Eigen::MatrixXf& z, Eigen::Ref<Eigen::MatrixXf> step_input,
                            Eigen::Ref<Eigen::MatrixXf> h, Eigen::Ref<Eigen::MatrixXf> c) {
  const int dims = shape.state_dims();
  lstm_cell_update(z, h, c);
  Eigen::MatrixXf pose(dims, h.cols());
  packed_product(w.output_t, h, pose, fused::Start::bias, w.output_bias.data());
  if (shape.residual) pose += step_input.topRows(dims);  // a step from the previous pose
  step_input.topRows(dims) = pose;
  return pose;
}

}  // namespace

Eigen::MatrixXf decoder_step(const RuntimeGenerator::Weights& w, const GeneratorShape& shape,
                             Eigen::Ref<Eigen::MatrixXf> step_input, Eigen::Ref<Eigen::MatrixXf> h,
                             Eigen::Ref<Eigen::MatrixXf> c) {
  step_input.bottomRows(shape.decoder_units) = h;
  Eigen::MatrixXf z(w.decoder.rows(), step_input.cols());
  packed_product(w.decoder_t, step_input, z, fused::Start::bias, w.decoder_bias.data());
  return finish_step(w, shape, z, step_input, h, c);
}

Eigen::MatrixXf decoder_step_folded(const RuntimeGenerator::Weights& w, const GeneratorShape& shape,
                                    Eigen::Ref<Eigen::MatrixXf> step_input,
                                    const Eigen::MatrixXf& context_term,
                                    Eigen::Ref<Eigen::MatrixXf> h, Eigen::Ref<Eigen::MatrixXf> c) {
  step_input.bottomRows(shape.decoder_units) = h;
  Eigen::MatrixXf z = context_term.colwise() + w.decoder_bias;
  packed_product(w.decoder_rest_t, step_input, z, fused::Start::accumulate);
  return finish_step(w, shape, z, step_input, h, c);
}

}  // namespace reactgan::runtime

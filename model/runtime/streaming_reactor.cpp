#include "model/runtime/streaming_reactor.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>

#include "core/error.h"
#include "model/runtime/internal/decoder_step.h"

namespace reactgan::runtime {

StreamingReactor::StreamingReactor(const RuntimeGenerator& generator) : generator_(generator) {
  if (!generator.shape().causal || generator.shape().generator != "part_attentive")
    throw InputError(
        "this model attends to the whole of A and cannot stream; train one with --preset "
        "sbu_streaming");
  reset();
}

void StreamingReactor::reset() {
  const GeneratorShape& s = generator_.shape();
  part_h_.assign(generator_.weights().encoders.size(), Eigen::VectorXf::Zero(s.part_units));
  part_c_ = part_h_;
  states_.resize(s.encoder_dim(), 64);
  keys_.resize(s.decoder_units, 64);
  a_.resize(s.dims(), 64);
  h_ = Eigen::VectorXf::Zero(s.decoder_units);
  c_ = h_;
  step_input_ = Eigen::VectorXf::Zero(s.decoder_input());
  frames_ = decoded_ = 0;
  start_world_.clear();
  b_frame_ = {};
  gate_ = MotionGate(s.motion_gate_lead, generator_.weights().motion_gate_scale);
  path_gate_ =
      MotionGate(s.motion_gate_lead, generator_.weights().path_gate_scale, GateMeasure::torso_path);
}

void StreamingReactor::set_start(const float* b_world) {
  if (frames_ > 0) throw std::logic_error("StreamingReactor::set_start after the first frame");
  start_world_.assign(b_world, b_world + generator_.shape().dims());
}

void StreamingReactor::set_noise(const float* z) {
  if (frames_ > 0) throw std::logic_error("StreamingReactor::set_noise after the first frame");
  const GeneratorShape& s = generator_.shape();
  step_input_.segment(s.noise_offset(), s.noise_dims) =
      Eigen::Map<const Eigen::VectorXf>(z, s.noise_dims);
}

std::optional<std::vector<float>> StreamingReactor::push(const float* a_world) {
  const GeneratorShape& s = generator_.shape();
  const auto& w = generator_.weights();
  Motion frame(1, s.joints, 15.0f);
  std::copy(a_world, a_world + s.dims(), frame.positions.begin());
  if (frames_ == 0) {
    transform_ = normalising_transform(frame);
    // B's start state lives in A's frame, which the first frame of A has just fixed.
    Eigen::VectorXf start(s.dims());
    for (int j = 0; j < s.joints && !start_world_.empty(); ++j)
      start.segment<3>(3 * j) =
          transform_.apply(Eigen::Map<const Eigen::Vector3f>(start_world_.data() + 3 * j));
    start_ = generator_.initial_pose(start_world_.empty() ? nullptr : start.data());
    step_input_.head(s.dims()) = start_;  // A's frame
    if (s.b_frame) enter_decoder_frame(s, step_input_.data(), b_frame_);
  }
  Eigen::VectorXf a(s.dims());
  for (int j = 0; j < s.joints; ++j) a.segment<3>(3 * j) = transform_.apply(frame.at(0, j));
  if (frames_ == 0) first_a_ = a;
  if (s.motion_gate) gate_.push(a.data(), s.dims());
  if (s.path_gate) path_gate_.push(a.data(), s.dims());
  // The encoder reads A's first pose plus the gain times its motion since, as offline.
  const Eigen::VectorXf heard =
      s.encoder_motion_gain == 1.0f ? a : first_a_ + s.encoder_motion_gain * (a - first_a_);

  if (frames_ == states_.cols()) {  // grow the history
    states_.conservativeResize(Eigen::NoChange, 2 * states_.cols());
    keys_.conservativeResize(Eigen::NoChange, 2 * keys_.cols());
    a_.conservativeResize(Eigen::NoChange, 2 * a_.cols());
  }
  int row = 0;
  for (size_t p = 0; p < w.encoders.size(); ++p) {
    const LstmWeights& lstm = w.encoders[p];
    Eigen::VectorXf x(static_cast<Eigen::Index>(w.part_coordinates[p].size()));
    for (size_t i = 0; i < w.part_coordinates[p].size(); ++i)
      x[i] = heard[w.part_coordinates[p][i]];
    Eigen::VectorXf z = lstm.input * x + lstm.bias;
    packed_product(lstm.recurrent_t, part_h_[p], z, fused::Start::accumulate);
    lstm_cell_update(z, part_h_[p], part_c_[p]);
    states_.col(frames_).segment(row, lstm.units()) = part_h_[p];
    row += lstm.units();
  }
  packed_product(w.key_t, states_.col(frames_), keys_.col(frames_), fused::Start::bias,
                 w.key_bias.data());
  a_.col(frames_) = a;
  ++frames_;
  if (frames_ - 1 - s.lookahead < decoded_) return std::nullopt;
  return decode_step(frames_);
}

std::vector<std::vector<float>> StreamingReactor::finish() {
  std::vector<std::vector<float>> out;
  while (decoded_ < frames_) out.push_back(decode_step(frames_));
  return out;
}

std::vector<float> StreamingReactor::decode_step(int visible) {
  const GeneratorShape& s = generator_.shape();
  const auto& w = generator_.weights();
  visible = static_cast<int>(std::min<int64_t>(visible, int64_t{decoded_} + s.lookahead + 1));
  Eigen::VectorXf query(w.query_projection.rows());
  packed_product(w.query_t, h_, query, fused::Start::zero);
  attention_weights(keys_, visible, query, w.score, hidden_, alpha_, decoded_, s.attention_prior);
  step_input_.segment(s.state_dims(), s.encoder_dim()) = states_.leftCols(visible) * alpha_;
  if (s.decoder_sees_a) step_input_.segment(s.a_offset(), s.dims()) = a_.col(decoded_);
  const Eigen::VectorXf state = decoder_step(w, s, step_input_, h_, c_);
  Eigen::VectorXf pose(s.dims());
  pose_of_state(s, b_frame_, state.data(), pose.data());
  if (s.motion_gate) gate_pose(gate_.at(decoded_), start_.data(), s.dims(), pose.data());
  if (s.path_gate) gate_path(path_gate_.at(decoded_), start_.data(), s.dims(), pose.data());
  if (s.return_gate) return_pose(gate_.held(decoded_), start_.data(), s.dims(), pose.data());
  if (s.hand_reach) w.hand_reach.apply(gate_.at(decoded_), a_.col(decoded_).data(), pose.data());
  ++decoded_;
  std::vector<float> world(s.dims());
  for (int j = 0; j < s.joints; ++j) {
    const Eigen::Vector3f p = transform_.invert(pose.segment<3>(3 * j));
    world[3 * j] = p.x(), world[3 * j + 1] = p.y(), world[3 * j + 2] = p.z();
  }
  return world;
}

}  // namespace reactgan::runtime

#include "model/runtime/runtime_generator.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/error.h"
#include "core/motion.h"
#include "core/skeleton.h"
#include "model/runtime/internal/decoder_step.h"
#include "model/runtime/model_config.h"
#include "model/runtime/motion_gate.h"
#include "model/runtime/safetensors.h"

namespace reactgan::runtime {

namespace {

const NamedTensor& tensor(const SafetensorsFile& file, const std::string& path,
                          const std::string& name, std::vector<int64_t> shape) {
  const auto found = file.tensors.find(name);
  if (found == file.tensors.end())
    throw InputError(at_place(path, 0, "missing tensor '" + name + "'"));
  if (found->second.shape != shape)
    throw InputError(at_place(path, 0, "tensor '" + name + "' has an unexpected shape"));
  return found->second;
}

RowMatrix matrix(const NamedTensor& t) {
  return Eigen::Map<const RowMatrix>(t.values.data(), t.shape[0], t.shape[1]);
}
Eigen::VectorXf vector(const NamedTensor& t) {
  return Eigen::Map<const Eigen::VectorXf>(t.values.data(),
                                           static_cast<Eigen::Index>(t.values.size()));
}

LstmWeights lstm(const SafetensorsFile& file, const std::string& path, const std::string& prefix,
                 const std::string& suffix, int64_t input, int64_t units) {
  LstmWeights w;
  w.input = matrix(tensor(file, path, prefix + "weight_ih" + suffix, {4 * units, input}));
  w.recurrent = matrix(tensor(file, path, prefix + "weight_hh" + suffix, {4 * units, units}));
  w.bias = vector(tensor(file, path, prefix + "bias_ih" + suffix, {4 * units})) +
           vector(tensor(file, path, prefix + "bias_hh" + suffix, {4 * units}));
  return w;
}

fused::PackedMatrix packed_transpose(const RowMatrix& w) {
  return fused::PackedMatrix(w.data(), w.cols(), w.rows(), 1, w.cols());
}

void pack_transposes(RuntimeGenerator::Weights& w) {
  for (LstmWeights& encoder : w.encoders) encoder.recurrent_t = packed_transpose(encoder.recurrent);
  w.key_t = packed_transpose(w.key_projection);
  w.query_t = packed_transpose(w.query_projection);
  w.decoder_t = packed_transpose(w.decoder);
  w.decoder_context_t = packed_transpose(w.decoder_context);
  w.decoder_rest_t = packed_transpose(w.decoder_rest);
  w.output_t = packed_transpose(w.output);
}

// The shape from the model's config (the one reader of it: runtime/model_config.h), which
// also bounds every size before anything is allocated from it.
GeneratorShape read_shape(const std::string& json, const std::string& path) {
  const ModelConfig config = ModelConfig::from_json(json, path);
  GeneratorShape shape;
  shape.generator = config.generator;
  shape.joints = config.joints;
  shape.part_units = config.part_units;
  shape.decoder_units = config.decoder_units;
  shape.causal = config.causal;
  shape.lookahead = config.lookahead;
  shape.attention_prior = config.attention_prior;
  shape.conditioned = config.conditioned();
  shape.residual = config.residual();
  shape.decoder_sees_a = config.decoder_sees_a;
  shape.encoder_motion_gain = config.encoder_motion_gain;
  shape.noise_dims = config.noise_dims;
  shape.b_frame = config.b_frame();
  shape.b_path_in_a = config.decoder_frame == "b-pose";
  shape.both_frames = config.decoder_frame == "a+b";
  shape.default_start = config.default_start;
  shape.motion_gate = config.motion_gate;
  shape.motion_gate_lead = config.motion_gate_lead;
  shape.hand_reach = config.hand_reach;
  shape.path_gate = config.path_gate;
  shape.return_gate = config.return_gate;
  shape.fps = config.fps;
  return shape;
}

}  // namespace

RuntimeGenerator RuntimeGenerator::load(const std::string& path) {
  const SafetensorsFile file = read_safetensors(path);
  const auto config = file.metadata.find("config");
  if (config == file.metadata.end())
    throw InputError(at_place(path, 0, "no reactgan config in the metadata"));
  RuntimeGenerator g;
  g.config_json_ = config->second;
  g.shape_ = read_shape(config->second, path);
  const GeneratorShape& s = g.shape_;
  const int64_t dims = s.dims(), encoder = s.encoder_dim(), decoder = s.decoder_units;
  const int64_t state = s.state_dims();
  Weights& w = g.weights_;
  if (s.generator == "seq2seq") {
    w.encoders.push_back(lstm(file, path, "encoders.0.", "_l0", dims, encoder));
  } else {
    for (int p = 0; p < 5; ++p) {
      std::vector<int> coordinates;
      for (int joint : sbu_skeleton().part_joints(static_cast<BodyPart>(p)))
        for (int axis = 0; axis < 3; ++axis) coordinates.push_back(joint * 3 + axis);
      w.part_coordinates.push_back(coordinates);
      w.encoders.push_back(lstm(file, path, "encoders." + std::to_string(p) + ".", "_l0",
                                static_cast<int64_t>(coordinates.size()), s.part_units));
    }
  }
  if (s.generator == "part_attentive") {
    w.key_projection =
        matrix(tensor(file, path, "attention.key_projection.weight", {decoder, encoder}));
    w.key_bias = vector(tensor(file, path, "attention.key_projection.bias", {decoder}));
    w.query_projection =
        matrix(tensor(file, path, "attention.query_projection.weight", {decoder, decoder}));
    w.score = vector(tensor(file, path, "attention.score.weight", {1, decoder}));
  }
  const LstmWeights cell = lstm(file, path, "decoder.", "", s.hidden_offset(), decoder);
  w.decoder.resize(4 * decoder, s.decoder_input());
  w.decoder << cell.input, cell.recurrent;
  w.decoder_bias = cell.bias;
  if (s.generator == "part_attentive") {
    const Eigen::Index rest = s.decoder_input() - encoder;
    w.decoder_context = w.decoder.middleCols(state, encoder);
    w.decoder_rest.resize(4 * decoder, rest);
    w.decoder_rest << w.decoder.leftCols(state), w.decoder.rightCols(rest - state);
  }
  w.output = matrix(tensor(file, path, "output.weight", {state, decoder}));
  w.output_bias = vector(tensor(file, path, "output.bias", {state}));
  // The structural lengths are stored as logs (metres), so that training keeps them positive.
  auto length = [&](const char* name) {
    const float value = std::exp(tensor(file, path, name, {1}).values[0]);
    if (!std::isfinite(value) || value <= 0)
      throw InputError(
          at_place(path, 0, std::string("tensor '") + name + "' is not a finite length"));
    return value;
  };
  if (s.motion_gate) w.motion_gate_scale = length("motion_gate_log_scale");
  if (s.path_gate) w.path_gate_scale = length("path_gate_log_scale");
  if (s.hand_reach) {
    w.hand_reach.radius = length("hand_reach_log_radius");
    w.hand_reach.contact = length("hand_reach_log_contact");
    w.hand_reach.softness = length("hand_reach_log_softness");
  }
  pack_transposes(w);
  return g;
}

Eigen::VectorXf RuntimeGenerator::initial_pose(const float* start) const {
  const int dims = shape_.dims();
  if (!shape_.conditioned) return Eigen::VectorXf::Zero(dims);
  if (start) return Eigen::Map<const Eigen::VectorXf>(start, dims);
  if (!shape_.default_start.empty())
    return Eigen::Map<const Eigen::VectorXf>(shape_.default_start.data(), dims);
  return Eigen::VectorXf::Zero(dims);
}

namespace {

using Weights = RuntimeGenerator::Weights;

// Frames of A that causal step t sees: t + lookahead + 1, in 64 bits (a config's lookahead may
// be as large as an int), at most all of them.
int visible_frames(int frames, int t, int lookahead) {
  return static_cast<int>(std::min<int64_t>(frames, int64_t{t} + lookahead + 1));
}

// A, step-major: column t * batch + k is sequence k's frame t.
Eigen::MatrixXf step_major_input(const std::vector<const float*>& a, int frames, int dims) {
  const int batch = static_cast<int>(a.size());
  Eigen::MatrixXf input(dims, static_cast<Eigen::Index>(frames) * batch);
  for (int k = 0; k < batch; ++k)
    for (int t = 0; t < frames; ++t)
      input.col(static_cast<Eigen::Index>(t) * batch + k) =
          Eigen::Map<const Eigen::VectorXf>(a[k] + static_cast<size_t>(t) * dims, dims);
  return input;
}

// What the encoder reads of A, step-major: each sequence's first frame plus gain times its
// motion since (ModelConfig::encoder_motion_gain).
Eigen::MatrixXf encoder_view(const Eigen::MatrixXf& input, int batch, float gain) {
  if (gain == 1.0f) return input;
  const Eigen::MatrixXf first = input.leftCols(batch);  // frame 0 of every sequence
  Eigen::MatrixXf view(input.rows(), input.cols());
  for (Eigen::Index column = 0; column < input.cols(); column += batch)
    view.middleCols(column, batch) = first + gain * (input.middleCols(column, batch) - first);
  return view;
}

// One part's LSTM over all frames: the input projections in one product, then the
// recurrence; its states go to rows [row, row + units) of step_states (step-major).
void encode_part(const LstmWeights& lstm, const Eigen::MatrixXf& part_input, int frames, int batch,
                 int row, Eigen::MatrixXf& step_states) {
  const Eigen::MatrixXf projected = (lstm.input * part_input).colwise() + lstm.bias;
  const int units = lstm.units();
  Eigen::MatrixXf h = Eigen::MatrixXf::Zero(units, batch), c = h;
  Eigen::MatrixXf z(4 * units, batch);
  for (int t = 0; t < frames; ++t) {
    z = projected.middleCols(static_cast<Eigen::Index>(t) * batch, batch);
    packed_product(lstm.recurrent_t, h, z, fused::Start::accumulate);
    lstm_cell_update(z, h, c);
    step_states.block(row, static_cast<Eigen::Index>(t) * batch, units, batch) = h;
  }
}

// The encoder's states of every part, stacked, sequence-major: column k * frames + t.
Eigen::MatrixXf encode(const Weights& w, const Eigen::MatrixXf& input, int frames, int batch,
                       int encoder_dim) {
  const Eigen::Index columns = input.cols();
  Eigen::MatrixXf step_states(encoder_dim, columns);
  int row = 0;
  for (size_t p = 0; p < w.encoders.size(); ++p) {
    if (w.part_coordinates.empty()) {
      encode_part(w.encoders[p], input, frames, batch, row, step_states);
    } else {
      Eigen::MatrixXf part_input(static_cast<Eigen::Index>(w.part_coordinates[p].size()), columns);
      for (size_t i = 0; i < w.part_coordinates[p].size(); ++i)
        part_input.row(i) = input.row(w.part_coordinates[p][i]);
      encode_part(w.encoders[p], part_input, frames, batch, row, step_states);
    }
    row += w.encoders[p].units();
  }
  Eigen::MatrixXf states(encoder_dim, columns);
  for (int k = 0; k < batch; ++k)
    for (int t = 0; t < frames; ++t)
      states.col(static_cast<Eigen::Index>(k) * frames + t) =
          step_states.col(static_cast<Eigen::Index>(t) * batch + k);
  return states;
}

}  // namespace

Eigen::MatrixXf RuntimeGenerator::first_step_input(const Eigen::MatrixXf& states, int frames,
                                                   const std::vector<const float*>& starts,
                                                   const std::vector<const float*>& noises,
                                                   bool attentive,
                                                   std::vector<DecoderFrame>& b_frames) const {
  const int batch = static_cast<int>(states.cols() / frames), dims = shape_.dims(),
            state_dims = shape_.state_dims(), encoder_dim = shape_.encoder_dim();
  Eigen::MatrixXf step_input =
      Eigen::MatrixXf::Zero(shape_.decoder_input(), batch);  // [x_prev ; r ; (a_t) ; (z) ; h]
  if (!attentive)  // seq2seq: the context is the encoder's last state throughout
    for (int k = 0; k < batch; ++k)
      step_input.col(k).segment(state_dims, encoder_dim) =
          states.col(static_cast<Eigen::Index>(k) * frames + frames - 1);
  for (int k = 0; k < batch; ++k) {
    step_input.col(k).head(dims) =
        initial_pose(k < static_cast<int>(starts.size()) ? starts[k] : nullptr);
    // z and the placement are the same at every frame; the steps never overwrite their rows.
    if (shape_.noise_dims > 0 && k < static_cast<int>(noises.size()) && noises[k])
      step_input.col(k).segment(shape_.noise_offset(), shape_.noise_dims) =
          Eigen::Map<const Eigen::VectorXf>(noises[k], shape_.noise_dims);
    if (shape_.b_frame) enter_decoder_frame(shape_, step_input.col(k).data(), b_frames[k]);
  }
  return step_input;
}

void enter_decoder_frame(const GeneratorShape& shape, float* step_input, DecoderFrame& frame) {
  frame = DecoderFrame::of_start(step_input, shape.joints, shape.b_path_in_a);
  float* pose_in_b = step_input;
  if (shape.both_frames) {  // [0 ; start in B's frame]: the sum starts where B stands
    pose_in_b = step_input + shape.dims();
    std::copy_n(step_input, shape.dims(), pose_in_b);
    std::fill_n(step_input, shape.dims(), 0.0f);
  }
  frame.to_frame(pose_in_b, shape.joints);
  const auto placement = frame.placement();
  std::copy(placement.begin(), placement.end(), step_input + shape.placement_offset());
}

void pose_of_state(const GeneratorShape& shape, const DecoderFrame& frame, const float* state,
                   float* pose) {
  const int dims = shape.dims();
  if (!shape.b_frame) {
    std::copy_n(state, dims, pose);
    return;
  }
  std::copy_n(state + (shape.both_frames ? dims : 0), dims, pose);
  frame.from_frame(pose, shape.joints);
  if (shape.both_frames)
    for (int i = 0; i < dims; ++i) pose[i] += state[i];  // plus B's motion in A's frame
}

int RuntimeGenerator::step_attention(const Eigen::MatrixXf& keys, const Eigen::MatrixXf& query,
                                     int k, int frames, int t, Eigen::VectorXf& hidden,
                                     Eigen::VectorXf& alpha, std::vector<float>* attention) const {
  const int visible = shape_.causal ? visible_frames(frames, t, shape_.lookahead) : frames;
  attention_weights(keys.middleCols(static_cast<Eigen::Index>(k) * frames, frames), visible,
                    query.col(k), weights_.score, hidden, alpha, t, shape_.attention_prior);
  if (attention && k == 0)
    std::copy(alpha.data(), alpha.data() + visible,
              attention->data() + static_cast<size_t>(t) * frames);
  return visible;
}

void RuntimeGenerator::attend(const Eigen::MatrixXf& keys, const Eigen::MatrixXf& states,
                              const Eigen::MatrixXf& h, int frames, int t,
                              Eigen::MatrixXf& step_input, std::vector<float>* attention) const {
  Eigen::MatrixXf query(weights_.query_projection.rows(), h.cols());  // uses h_dec(t-1)
  packed_product(weights_.query_t, h, query, fused::Start::zero);
  Eigen::VectorXf alpha, hidden;
  for (int k = 0; k < h.cols(); ++k) {
    const int visible = step_attention(keys, query, k, frames, t, hidden, alpha, attention);
    step_input.col(k).segment(shape_.state_dims(), shape_.encoder_dim()).noalias() =
        states.middleCols(static_cast<Eigen::Index>(k) * frames, visible) * alpha;
  }
}

void RuntimeGenerator::attend_folded(const Eigen::MatrixXf& keys,
                                     const Eigen::MatrixXf& context_states,
                                     const Eigen::MatrixXf& h, int frames, int t,
                                     Eigen::MatrixXf& context_term,
                                     std::vector<float>* attention) const {
  Eigen::MatrixXf query(weights_.query_projection.rows(), h.cols());
  packed_product(weights_.query_t, h, query, fused::Start::zero);
  Eigen::VectorXf alpha, hidden;
  for (int k = 0; k < h.cols(); ++k) {
    const int visible = step_attention(keys, query, k, frames, t, hidden, alpha, attention);
    // decoder_context * (states * alpha), as (decoder_context * states) * alpha.
    context_term.col(k).noalias() =
        context_states.middleCols(static_cast<Eigen::Index>(k) * frames, visible) * alpha;
  }
}

namespace {

// Up to this many clips the split decoder is faster (sbu, T = 40, one core: 1.35 -> 0.96 ms
// at batch 1); at batch 32 one GEMM over the fused weights is.
constexpr int kFoldedBatch = 4;

void store_poses(const Eigen::MatrixXf& pose, int t, int dims,
                 std::vector<std::vector<float>>& out) {
  for (Eigen::Index k = 0; k < pose.cols(); ++k)
    Eigen::Map<Eigen::VectorXf>(out[k].data() + static_cast<size_t>(t) * dims, dims) = pose.col(k);
}

}  // namespace

void RuntimeGenerator::decode_fused(const Eigen::MatrixXf& input, const Eigen::MatrixXf& states,
                                    const Eigen::MatrixXf& keys, Eigen::MatrixXf step_input,
                                    int frames, std::vector<float>* attention,
                                    std::vector<std::vector<float>>& out) const {
  const int batch = static_cast<int>(step_input.cols()), dims = shape_.dims(),
            state_dims = shape_.state_dims();
  Eigen::MatrixXf h = Eigen::MatrixXf::Zero(shape_.decoder_units, batch), c = h;
  for (int t = 0; t < frames; ++t) {
    if (keys.size() > 0) attend(keys, states, h, frames, t, step_input, attention);
    if (shape_.decoder_sees_a)
      step_input.middleRows(shape_.a_offset(), dims) =
          input.middleCols(static_cast<Eigen::Index>(t) * batch, batch);
    store_poses(decoder_step(weights_, shape_, step_input, h, c), t, state_dims, out);
  }
}

void RuntimeGenerator::decode_folded(const Eigen::MatrixXf& input, const Eigen::MatrixXf& states,
                                     const Eigen::MatrixXf& keys, const Eigen::MatrixXf& step_input,
                                     int frames, std::vector<float>* attention,
                                     std::vector<std::vector<float>>& out) const {
  const int batch = static_cast<int>(step_input.cols()), dims = shape_.dims(),
            state_dims = shape_.state_dims();
  const int encoder_dim = shape_.encoder_dim(), rest = shape_.decoder_input() - encoder_dim;
  Eigen::MatrixXf context_states(weights_.decoder_context.rows(), states.cols());  // one GEMM
  packed_product(weights_.decoder_context_t, states, context_states, fused::Start::zero);
  Eigen::MatrixXf compact(rest, batch);  // step_input without r
  compact << step_input.topRows(state_dims), step_input.bottomRows(rest - state_dims);
  Eigen::MatrixXf h = Eigen::MatrixXf::Zero(shape_.decoder_units, batch), c = h;
  Eigen::MatrixXf context_term(4 * shape_.decoder_units, batch);
  for (int t = 0; t < frames; ++t) {
    attend_folded(keys, context_states, h, frames, t, context_term, attention);
    if (shape_.decoder_sees_a)
      compact.middleRows(shape_.a_offset() - encoder_dim, dims) =
          input.middleCols(static_cast<Eigen::Index>(t) * batch, batch);
    store_poses(decoder_step_folded(weights_, shape_, compact, context_term, h, c), t, state_dims,
                out);
  }
}

std::vector<std::vector<float>> RuntimeGenerator::forward(
    const std::vector<const float*>& a, int frames, std::vector<float>* attention,
    const std::vector<const float*>& starts, const std::vector<const float*>& noises) const {
  const int batch = static_cast<int>(a.size()), dims = shape_.dims();
  const Weights& w = weights_;
  const Eigen::MatrixXf input = step_major_input(a, frames, dims);
  const Eigen::MatrixXf states = encode(w, encoder_view(input, batch, shape_.encoder_motion_gain),
                                        frames, batch, shape_.encoder_dim());
  const bool attentive = w.key_projection.size() > 0;
  Eigen::MatrixXf keys;
  if (attentive) {  // [A, B*T], sequence-major
    keys.resize(w.key_projection.rows(), states.cols());
    packed_product(w.key_t, states, keys, fused::Start::bias, w.key_bias.data());
  }

  std::vector<DecoderFrame> b_frames(batch);  // the identity unless shape_.b_frame
  const Eigen::MatrixXf step_input =
      first_step_input(states, frames, starts, noises, attentive, b_frames);
  if (attention) attention->assign(static_cast<size_t>(frames) * frames, 0.0f);
  const size_t state_dims = shape_.state_dims();
  std::vector<std::vector<float>> out(batch, std::vector<float>(frames * state_dims));
  if (attentive && batch <= kFoldedBatch)
    decode_folded(input, states, keys, step_input, frames, attention, out);
  else
    decode_fused(input, states, keys, step_input, frames, attention, out);
  if (shape_.b_frame) {
    for (int k = 0; k < batch; ++k) {  // the decoder's states, one frame after another -> poses
      std::vector<float> poses(static_cast<size_t>(frames) * dims);
      for (int t = 0; t < frames; ++t)
        pose_of_state(shape_, b_frames[k], out[k].data() + t * state_dims, poses.data() + t * dims);
      out[k] = std::move(poses);
    }
  }
  if (shape_.motion_gate) gate_motion(a, frames, starts, out);
  return out;
}

void RuntimeGenerator::gate_motion(const std::vector<const float*>& a, int frames,
                                   const std::vector<const float*>& starts,
                                   std::vector<std::vector<float>>& out) const {
  const int dims = shape_.dims();
  for (size_t k = 0; k < out.size(); ++k) {
    MotionGate gate(shape_.motion_gate_lead, weights_.motion_gate_scale);
    MotionGate path_gate(shape_.motion_gate_lead, weights_.path_gate_scale,
                         GateMeasure::torso_path);
    for (int t = 0; t < frames; ++t) {
      gate.push(a[k] + static_cast<size_t>(t) * dims, dims);
      if (shape_.path_gate) path_gate.push(a[k] + static_cast<size_t>(t) * dims, dims);
    }
    const Eigen::VectorXf start = initial_pose(k < starts.size() ? starts[k] : nullptr);
    for (int t = 0; t < frames; ++t) {
      float* pose = out[k].data() + static_cast<size_t>(t) * dims;
      gate_pose(gate.at(t), start.data(), dims, pose);
      if (shape_.path_gate) gate_path(path_gate.at(t), start.data(), dims, pose);
      if (shape_.return_gate) return_pose(gate.held(t), start.data(), dims, pose);
      if (shape_.hand_reach)
        weights_.hand_reach.apply(gate.at(t), a[k] + static_cast<size_t>(t) * dims, pose);
    }
  }
}

}  // namespace reactgan::runtime

#pragma once
// The trained generator's forward pass in Eigen alone, from the model's
// generator.safetensors: no LibTorch at build or run time, for game engines (the CMake
// option REACTGAN_RUNTIME_ONLY builds just this and its dependencies). Read-only after
// loading; one instance can serve many threads.
#include <string>
#include <vector>

#include "model/runtime/decoder_frame.h"
#include "model/runtime/hand_reach.h"
#include "model/runtime/lstm_weights.h"

namespace reactgan::runtime {

struct GeneratorShape {
  std::string generator = "part_attentive";  // seq2seq | part | part_attentive
  int joints = 15;
  int part_units = 40;
  int decoder_units = 200;
  bool causal = false;
  int lookahead = 0;
  float attention_prior = 0;         // sigma in frames (model/runtime/attention_prior.h)
  bool conditioned = false;          // condition "start": x_hat(-1) is B's start pose
  bool residual = false;             // decode "residual": each frame adds to the previous
  bool decoder_sees_a = false;       // the decoder's input also holds A's current frame
  float encoder_motion_gain = 1.0f;  // the encoder reads a_0 + gain (a_t - a_0)
  int noise_dims = 0;                // z's size for a model with a sampler (0: none)
  bool b_frame = false;              // the decoder works in B's frame (runtime/decoder_frame.h)
  bool b_path_in_a = false;          // ... but for B's path ("b-pose")
  bool both_frames = false;          // "a+b": the decoder's state holds B in both frames
  std::vector<float> default_start;  // the start without one given (conditioned models)
  bool motion_gate = false;          // B's motion gated by A's (runtime/motion_gate.h)
  int motion_gate_lead = 0;          // frames
  bool hand_reach = false;           // B's hands reach A's (runtime/hand_reach.h)
  bool path_gate = false;            // B's path gated by A's torso's (runtime/motion_gate.h)
  bool return_gate = false;          // B's pose eases back as A's does (runtime/motion_gate.h)
  float fps = 15.0f;                 // the frame rate it was trained at (SBU's without one)
  int dims() const { return joints * 3; }
  int encoder_dim() const { return 5 * part_units; }
  // The decoder's fused input [x_prev ; r ; (a_t) ; (z) ; (placement) ; h] and where its
  // pieces start. x_prev is in B's frame for a b_frame model.
  // The decoder's own state x_prev: B's pose, or for both_frames B's motion in A's frame
  // and B's pose in B's frame one after the other (runtime/decoder_frame.h).
  int state_dims() const { return both_frames ? 2 * dims() : dims(); }
  int a_offset() const { return state_dims() + encoder_dim(); }
  int noise_offset() const { return a_offset() + (decoder_sees_a ? dims() : 0); }
  int placement_offset() const { return noise_offset() + noise_dims; }
  int placement_dims() const { return b_frame ? 4 : 0; }
  int hidden_offset() const { return placement_offset() + placement_dims(); }
  int decoder_input() const { return hidden_offset() + decoder_units; }
};

// For a b_frame model: B's frame from the x_hat(-1) at the head of one column of the
// decoder's input (A's frame), which it turns into B's frame, and the placement's rows.
void enter_decoder_frame(const GeneratorShape& shape, float* step_input, DecoderFrame& frame);
// The pose (dims values, A's frame) of a decoder state (state_dims values).
void pose_of_state(const GeneratorShape& shape, const DecoderFrame& frame, const float* state,
                   float* pose);

class RuntimeGenerator {
 public:
  // Throws InputError naming the file when a tensor is missing or mis-shaped.
  static RuntimeGenerator load(const std::string& safetensors_path);

  // A batch of normalised sequences of equal length: a[k] is frames x dims (row-major,
  // frame after frame). Returns B for each, same layout. attention (optional) receives,
  // for sequence 0, frames x frames weights (row t: B's frame t over A's frames).
  // starts[k]: B's start pose (dims values, normalised) for conditioned models; empty or
  // null entries use the model's default start. noises[k]: z for sequence k (noise_dims
  // values, runtime/reaction_noise.h) for models with a sampler; empty or null: z = 0, the
  // model's typical reaction.
  std::vector<std::vector<float>> forward(const std::vector<const float*>& a, int frames,
                                          std::vector<float>* attention = nullptr,
                                          const std::vector<const float*>& starts = {},
                                          const std::vector<const float*>& noises = {}) const;
  std::vector<float> forward(const float* a, int frames, std::vector<float>* attention = nullptr,
                             const float* start = nullptr, const float* noise = nullptr) const {
    return std::move(forward(std::vector<const float*>{a}, frames, attention,
                             std::vector<const float*>{start},
                             std::vector<const float*>{noise})[0]);
  }
  // x_hat(-1) for one sequence: start, the default start, or zeros (the paper's mode).
  Eigen::VectorXf initial_pose(const float* start) const;

  const GeneratorShape& shape() const { return shape_; }
  const std::string& config_json() const { return config_json_; }

  // The pieces, for the streaming reactor.
  struct Weights {
    std::vector<LstmWeights> encoders;  // 5 parts, or 1 for seq2seq
    std::vector<std::vector<int>> part_coordinates;
    RowMatrix key_projection;    // [A, E]
    Eigen::VectorXf key_bias;    // [A]
    RowMatrix query_projection;  // [A, D]
    Eigen::VectorXf score;       // [A]
    RowMatrix decoder;           // [4D, decoder_input()]: [x_prev ; r ; (a_t) ; (z) ; h] fused
    Eigen::VectorXf decoder_bias;
    // The same weights split for a few whole clips at once (forward at small batches): the
    // context's columns, multiplied into every encoder state once per clip as a GEMM, and
    // the rest ([x_prev ; (a_t) ; (z) ; h]), what each step still multiplies. Per step, the
    // weights read drop from 1.4 to 0.8 MB (sbu), which then stay in a 1 MB L2 cache.
    RowMatrix decoder_context;  // [4D, E]
    RowMatrix decoder_rest;     // [4D, decoder_input() - E]
    RowMatrix output;           // [dims, D]
    Eigen::VectorXf output_bias;
    float motion_gate_scale = 0;  // metres (runtime/motion_gate.h), with shape().motion_gate
    HandReach hand_reach;         // with shape().hand_reach
    float path_gate_scale = 0;    // metres, with shape().path_gate
    // The transposes of the matrices above, packed once at load for small_gemm
    // (model/runtime/small_gemm.h): a product with a few columns then reads the weights in
    // the order the AVX-512 kernel uses them, where Eigen's GEMV reduces across every row
    // (sbu, T = 40, one core: batch 1 0.97 -> 0.77 ms, batch 32 20.5 -> 12.7 ms).
    fused::PackedMatrix key_t, query_t, decoder_t, decoder_context_t, decoder_rest_t, output_t;
  };
  const Weights& weights() const { return weights_; }

 private:
  // B's motion gated by A's (shape().motion_gate): out[k] from starts[k] by a[k]'s motion;
  // then B's path by A's torso's (shape().path_gate), B's pose eased back as A comes back
  // (shape().return_gate), and B's hands reach A's as far as the motion gate lets B move
  // (shape().hand_reach).
  void gate_motion(const std::vector<const float*>& a, int frames,
                   const std::vector<const float*>& starts,
                   std::vector<std::vector<float>>& out) const;
  // The decoder's input before step 0: [x_hat(-1) ; context ; (a_t) ; (z) ; (placement)]
  // per sequence; b_frames[k] receives sequence k's frame for a b_frame model.
  Eigen::MatrixXf first_step_input(const Eigen::MatrixXf& states, int frames,
                                   const std::vector<const float*>& starts,
                                   const std::vector<const float*>& noises, bool attentive,
                                   std::vector<DecoderFrame>& b_frames) const;
  // Step t's attention over A's encoder states: the context goes into step_input.
  void attend(const Eigen::MatrixXf& keys, const Eigen::MatrixXf& states, const Eigen::MatrixXf& h,
              int frames, int t, Eigen::MatrixXf& step_input, std::vector<float>* attention) const;
  // The same attention for the split decoder: context_term receives the decoder's context
  // weights times r, from context_states (decoder_context times each encoder state).
  void attend_folded(const Eigen::MatrixXf& keys, const Eigen::MatrixXf& context_states,
                     const Eigen::MatrixXf& h, int frames, int t, Eigen::MatrixXf& context_term,
                     std::vector<float>* attention) const;
  // One sequence's attention weights at step t (alpha over its visible frames).
  int step_attention(const Eigen::MatrixXf& keys, const Eigen::MatrixXf& query, int k, int frames,
                     int t, Eigen::VectorXf& hidden, Eigen::VectorXf& alpha,
                     std::vector<float>* attention) const;
  // The decoding loops: the fused weights (any batch), or split (few clips, attentive).
  void decode_fused(const Eigen::MatrixXf& input, const Eigen::MatrixXf& states,
                    const Eigen::MatrixXf& keys, Eigen::MatrixXf step_input, int frames,
                    std::vector<float>* attention, std::vector<std::vector<float>>& out) const;
  void decode_folded(const Eigen::MatrixXf& input, const Eigen::MatrixXf& states,
                     const Eigen::MatrixXf& keys, const Eigen::MatrixXf& step_input, int frames,
                     std::vector<float>* attention, std::vector<std::vector<float>>& out) const;

  GeneratorShape shape_;
  Weights weights_;
  std::string config_json_;
};

}  // namespace reactgan::runtime

#pragma once
// Live reactions: A arrives one frame at a time and B's frame comes back at once (after
// the model's look-ahead). Needs a streaming model (causal attention, e.g. the
// sbu_streaming preset): the paper's attention over the whole of A cannot stream.
#include <optional>
#include <vector>

#include "core/normalisation.h"
#include "model/runtime/motion_gate.h"
#include "model/runtime/runtime_generator.h"

namespace reactgan::runtime {

class StreamingReactor {
 public:
  // Throws InputError when the generator is not causal.
  explicit StreamingReactor(const RuntimeGenerator& generator);

  // A's next frame in world space (joints x 3, metres). The first frame fixes the
  // normalisation (A faces +Z at its pelvis). Returns B's frame in world space when one
  // became ready: frame (frames pushed - 1 - lookahead).
  std::optional<std::vector<float>> push(const float* a_world);
  // B's start state (joints x 3, world space) for a start-conditioned model: call before
  // the first push. Without it the model's default start is used.
  void set_start(const float* b_world);
  // z for a model with a sampler (noise_dims values, runtime/reaction_noise.h): call before
  // the first push. Without it z = 0, the model's typical reaction. reset() clears it.
  void set_noise(const float* z);
  // B's remaining frames once A has ended (the look-ahead's worth).
  std::vector<std::vector<float>> finish();
  void reset();
  int frames_pushed() const { return frames_; }
  // B's frames not returned yet: what finish() would give now.
  int frames_pending() const { return frames_ - decoded_; }

 private:
  std::vector<float> decode_step(int visible);

  const RuntimeGenerator& generator_;
  NormalisingTransform transform_;
  DecoderFrame b_frame_;  // B's frame, for a b_frame model (runtime/decoder_frame.h)
  std::vector<Eigen::VectorXf> part_h_, part_c_;
  Eigen::MatrixXf states_, keys_, a_;  // columns: A's frames so far (capacity grows)
  Eigen::VectorXf first_a_;            // A's first frame, normalised (the encoder's view)
  Eigen::VectorXf start_;              // B's start in A's frame (the motion gate's origin)
  MotionGate gate_{0, 0.0f};           // with shape().motion_gate
  MotionGate path_gate_{0, 0.0f};      // with shape().path_gate
  Eigen::VectorXf h_, c_, step_input_;
  Eigen::VectorXf hidden_, alpha_;  // attention scratch
  std::vector<float> start_world_;  // empty: none given
  int frames_ = 0, decoded_ = 0;
};

}  // namespace reactgan::runtime

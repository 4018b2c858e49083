#pragma once
// A batch's B frames for a generator whose decoder works in B's frame
// (ModelConfig::decoder_frame "b", model/runtime/decoder_frame.h): the same frames as the
// runtime's, one per clip, with the way back into A's frame as tensor operations so that
// the losses' gradients reach the decoder.
#include <torch/torch.h>

namespace reactgan {

struct DecoderFrames {
  torch::Tensor start;                   // [B, dims]: x_hat(-1) in B's frame
  torch::Tensor placement;               // [B, 4]: where A stands and faces, in B's frame
  torch::Tensor sin_yaw, cos_yaw, x, z;  // [B, 1, 1] each
  bool path_in_a = false;
  torch::Tensor torso_x, torso_z;  // [B, 1]: the start's torso in B's frame
};

// From x_hat(-1) [B, dims] in A's frame (no gradient flows into it: it is data).
// path_in_a: "b-pose" (runtime::DecoderFrame::of_start).
DecoderFrames decoder_frames_of(const torch::Tensor& initial_pose, int joints, bool path_in_a);
// poses [B, T, dims] in B's frame -> A's frame.
torch::Tensor from_decoder_frames(const torch::Tensor& poses, const DecoderFrames& frames);

}  // namespace reactgan

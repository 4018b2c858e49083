#pragma once
// Padded tensors for a batch of normalised interactions. Sequences vary in length (SBU:
// 10-46 frames); mask marks real frames so that padding never reaches attention, losses
// or metrics.
#include <torch/torch.h>

#include <vector>

#include "core/interaction.h"
#include "model/runtime/model_config.h"

namespace reactgan {

struct Batch {
  torch::Tensor a;        // [B, T, J*3]
  torch::Tensor b;        // [B, T, J*3]
  torch::Tensor mask;     // [B, T] float, 1 on real frames
  torch::Tensor lengths;  // [B] int64
  torch::Tensor labels;   // [B] int64, index into config.class_ids (-1: not a model class)
  torch::Tensor start;    // [B, J*3] B's first pose (the start state); undefined: none given
};

Batch make_batch(const std::vector<const Interaction*>& items, const ModelConfig& config);
Batch to_device(const Batch& batch, const torch::Device& device);
// The batch `times` over, one copy after another along the batch (a sampler's training
// step reacts to every clip with several z at once).
Batch repeated(const Batch& batch, int times);
// The batch with Gaussian noise of sd metres on every coordinate of A's real frames (the
// padding stays zero); B, its start and the rest unchanged (train --sensor-noise).
Batch with_sensor_noise(Batch batch, float sd);
// CUDA when this LibTorch build has a GPU, else the CPU.
torch::Device preferred_device();
// A single motion of A (for reacting), batch of one.
Batch make_input_batch(const Motion& a);
// Several motions of A (no B, no labels), padded to the longest; with starts (one pose of
// B each, joints x 3 values, or all null for none), the start states.
Batch make_input_batch(const std::vector<const Motion*>& a,
                       const std::vector<const float*>& starts = {});
// Row b of a [B, T, J*3] tensor, cut to its length, as a Motion.
Motion tensor_to_motion(const torch::Tensor& poses, int row, int frames, int joints, float fps);

}  // namespace reactgan

#pragma once
// Comparing the Eigen runtime with LibTorch, shared by the runtime and conditioning tests.
#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/normalisation.h"
#include "model/runtime/streaming_reactor.h"
#include "model/train/batch.h"
#include "model/train/generator.h"

// After the LibTorch headers: c10's logging defines a CHECK macro of its own.
#include <catch2/catch.hpp>

namespace reactgan::testing {

// A world-space pair brought into A's normalised frame, and LibTorch's one-clip batch of it
// (B's start from the pair's B): what the runtime-agreement tests feed LibTorch.
struct NormalisedClip {
  Interaction pair;  // normalised
  NormalisingTransform transform;
  Batch batch;
};

inline NormalisedClip normalised_clip(const Interaction& world) {
  NormalisedClip clip{world, {}, {}};
  clip.transform = normalise(clip.pair);
  clip.batch = make_input_batch({&clip.pair.a}, {clip.pair.b.positions.data()});
  return clip;
}

// LibTorch's B for the clip [T, J*3], normalised.
inline torch::Tensor generated_poses(ReactionGenerator& generator, const NormalisedClip& clip) {
  const Batch& batch = clip.batch;
  return generator->forward(batch.a, batch.mask, batch.lengths, batch.start).poses[0];
}

// The largest |reference - values| over all elements (values in the tensor's order).
inline float max_difference(const torch::Tensor& reference, const std::vector<float>& values) {
  const torch::Tensor flat = reference.contiguous().view({-1});
  float worst = 0;
  for (int64_t i = 0; i < flat.numel(); ++i)
    worst = std::max(worst, std::abs(flat[i].item<float>() - values[i]));
  return worst;
}

// The largest difference between streamed frames (world space, 15 joints) brought into A's
// normalised frame and the offline output (normalised, frames x 45).
inline float streamed_vs_offline(const std::vector<std::vector<float>>& streamed,
                                 const std::vector<float>& offline,
                                 const NormalisingTransform& transform) {
  float worst = 0;
  for (size_t f = 0; f < streamed.size(); ++f)
    for (int j = 0; j < 15; ++j) {
      const Eigen::Vector3f normalised = transform.apply(
          Eigen::Vector3f(streamed[f][3 * j], streamed[f][3 * j + 1], streamed[f][3 * j + 2]));
      for (int axis = 0; axis < 3; ++axis)
        worst = std::max(worst, std::abs(normalised[axis] - offline[f * 45 + 3 * j + axis]));
    }
  return worst;
}

// Every frame of B the reactor gives for A (world space, 15 joints), pushed one frame at a
// time and finished.
inline std::vector<std::vector<float>> streamed_reaction(runtime::StreamingReactor& reactor,
                                                         const Motion& a_world) {
  std::vector<std::vector<float>> streamed;
  for (int f = 0; f < a_world.frames; ++f)
    if (auto b = reactor.push(&a_world.positions[static_cast<size_t>(f) * 45]))
      streamed.push_back(*b);
  for (auto& b : reactor.finish()) streamed.push_back(b);
  return streamed;
}

// How far the runtime's three paths are from LibTorch's poses [T, 45] for one clip: one
// clip offline, six at once (the fused decoder) and streamed from A in world space with
// B's start (world), against the normalised pair LibTorch saw.
struct RuntimeAgreement {
  std::vector<float> offline;  // the runtime's B for the clip, normalised
  float offline_error = 0, batched_error = 0, streamed_error = 0;
  size_t streamed_frames = 0;
};

inline RuntimeAgreement runtime_agreement(const torch::Tensor& poses,
                                          const runtime::RuntimeGenerator& runtime,
                                          const Interaction& world, const NormalisedClip& clip) {
  RuntimeAgreement agreement;
  const Interaction& normalised = clip.pair;
  const NormalisingTransform& transform = clip.transform;
  const Motion& a = normalised.a;
  agreement.offline =
      runtime.forward(a.positions.data(), a.frames, nullptr, normalised.b.positions.data());
  agreement.offline_error = max_difference(poses, agreement.offline);
  const auto batched =
      runtime.forward(std::vector<const float*>(6, a.positions.data()), a.frames, nullptr,
                      std::vector<const float*>(6, normalised.b.positions.data()));
  agreement.batched_error = max_difference(poses, batched[5]);
  runtime::StreamingReactor reactor(runtime);
  reactor.set_start(world.b.positions.data());
  const auto streamed = streamed_reaction(reactor, world.a);
  agreement.streamed_frames = streamed.size();
  agreement.streamed_error = streamed_vs_offline(streamed, agreement.offline, transform);
  return agreement;
}

// The runtime gives LibTorch's poses for the clip one clip offline and six at once (to 1e-5;
// several clips take the fused decoder) and every frame of it streamed (to 2e-5).
inline void check_runtime_agreement(const torch::Tensor& poses,
                                    const runtime::RuntimeGenerator& runtime,
                                    const Interaction& world, const NormalisedClip& clip) {
  const RuntimeAgreement agreement = runtime_agreement(poses, runtime, world, clip);
  CHECK(agreement.offline_error <= 1e-5f);
  CHECK(agreement.batched_error <= 1e-5f);
  REQUIRE(agreement.streamed_frames == static_cast<size_t>(world.a.frames));
  CHECK(agreement.streamed_error <= 2e-5f);
}

}  // namespace reactgan::testing

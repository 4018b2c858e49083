#include "model/train/reaction_model.h"

#include <filesystem>

#include "core/body_size.h"
#include "core/error.h"
#include "core/interaction.h"
#include "core/normalisation.h"
#include "model/runtime/reaction_pipeline.h"
#include "model/train/batch.h"
#include "model/train/generator_io.h"

namespace reactgan {

namespace {

// Sequence i's attention [frames, frames] from a batch's [B, T, T] (undefined: none).
std::vector<float> attention_of(const torch::Tensor& batch_attention, int i, int frames) {
  if (!batch_attention.defined()) return {};
  const torch::Tensor weights =
      batch_attention[i].narrow(0, 0, frames).narrow(1, 0, frames).contiguous().to(torch::kCPU);
  return std::vector<float>(weights.data_ptr<float>(), weights.data_ptr<float>() + weights.numel());
}

}  // namespace

struct ReactionModel::Impl {
  ReactionGenerator generator{nullptr};
  torch::Device device = torch::kCPU;
};

ReactionModel ReactionModel::load(const std::string& model_dir) {
  const std::string path = (std::filesystem::path(model_dir) / kGeneratorFile).string();
  if (!std::filesystem::exists(path))
    throw InputError(
        at_place(path, 0, "no generator weights; train a model into " + model_dir + " first"));
  ReactionModel model;
  model.impl_ = std::make_shared<Impl>();
  model.impl_->generator = load_generator_safetensors(path);
  model.impl_->device = preferred_device();
  model.impl_->generator->to(model.impl_->device);
  return model;
}

const ModelConfig& ReactionModel::config() const { return impl_->generator->config; }

Reaction ReactionModel::react(const Motion& a_world, const Motion* start_world) const {
  if (a_world.joints != config().joints)
    throw InputError("the model expects " + std::to_string(config().joints) +
                     " joints, the input has " + std::to_string(a_world.joints));
  torch::NoGradGuard no_grad;
  const runtime::ForwardPass forward = [this](const float* a, int frames,
                                              std::vector<float>* attention, const float* start) {
    Motion a_motion(frames, config().joints, config().fps);
    std::copy(a, a + static_cast<size_t>(frames) * config().joints * 3, a_motion.positions.begin());
    const Batch batch = to_device(make_input_batch({&a_motion}, {start}), impl_->device);
    const GeneratorOutput out =
        impl_->generator->forward(batch.a, batch.mask, batch.lengths, batch.start);
    if (attention && out.attention.defined()) {
      const torch::Tensor weights = out.attention[0].contiguous().to(torch::kCPU);
      attention->assign(weights.data_ptr<float>(), weights.data_ptr<float>() + weights.numel());
    }
    return tensor_to_motion(out.poses, 0, frames, config().joints, config().fps).positions;
  };
  runtime::WorldReaction world =
      runtime::react_in_world(forward,
                              {config().fps, config().conditioned(),
                               config().generator == "part_attentive", config().default_start},
                              a_world, start_world, true);
  return {std::move(world.b), std::move(world.b_normalised), std::move(world.attention)};
}

std::vector<Motion> ReactionModel::react_normalised(
    const std::vector<const Motion*>& a, const std::vector<const float*>& starts,
    const std::vector<float>& noise, std::vector<std::vector<float>>* attention) const {
  torch::NoGradGuard no_grad;
  if (attention) attention->clear();
  const bool keep_bodies = config().conditioned();  // as react_in_world
  std::vector<Motion> out;
  for (size_t begin = 0; begin < a.size(); begin += 64) {
    const size_t end = std::min(a.size(), begin + 64);
    const std::vector<const Motion*> chunk(a.begin() + begin, a.begin() + end);
    const std::vector<const float*> chunk_starts =
        starts.empty() ? std::vector<const float*>{}
                       : std::vector<const float*>(starts.begin() + begin, starts.begin() + end);
    const Batch batch = to_device(make_input_batch(chunk, chunk_starts), impl_->device);
    torch::Tensor z;
    if (!noise.empty() && config().noise_dims > 0)
      z = torch::tensor(noise)
              .to(batch.a.options())
              .view({1, -1})
              .expand({batch.a.size(0), config().noise_dims});
    const GeneratorOutput output =
        impl_->generator->forward(batch.a, batch.mask, batch.lengths, batch.start, z);
    const torch::Tensor& poses = output.poses;
    if (attention)
      for (size_t i = 0; i < chunk.size(); ++i)
        attention->push_back(attention_of(output.attention, static_cast<int>(i), chunk[i]->frames));
    for (size_t i = 0; i < chunk.size(); ++i) {
      Motion b = tensor_to_motion(poses, static_cast<int>(i), chunk[i]->frames, config().joints,
                                  chunk[i]->fps);
      if (keep_bodies)
        b = chunk_starts.empty()
                ? on_own_first_body(b)
                : from_start(b, pose_motion(chunk_starts[i], config().joints, b.fps));
      out.push_back(std::move(b));
    }
  }
  return out;
}

}  // namespace reactgan

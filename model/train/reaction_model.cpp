#include "train/reaction_model.h"

#include <filesystem>

#include "core/error.h"
#include "core/interaction.h"
#include "core/normalisation.h"
#include "train/batch.h"
#include "train/generator_io.h"

namespace reactgan {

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

Reaction ReactionModel::react(const Motion& a_world) const {
  if (a_world.joints != config().joints)
    throw InputError("the model expects " + std::to_string(config().joints) +
                     " joints, the input has " + std::to_string(a_world.joints));
  const NormalisingTransform transform = normalising_transform(a_world);
  const Motion a = apply_transform(transform, a_world);
  torch::NoGradGuard no_grad;
  const Batch batch = to_device(make_input_batch(a), impl_->device);
  const GeneratorOutput out = impl_->generator->forward(batch.a, batch.mask, batch.lengths);
  Reaction reaction;
  reaction.b_normalised = tensor_to_motion(out.poses, 0, a.frames, a.joints, a_world.fps);
  reaction.b = invert_transform(transform, reaction.b_normalised);
  if (out.attention.defined()) {
    const torch::Tensor weights = out.attention[0].contiguous().to(torch::kCPU);
    reaction.attention.assign(weights.data_ptr<float>(),
                              weights.data_ptr<float>() + weights.numel());
  }
  return reaction;
}

std::vector<Motion> ReactionModel::react_normalised(const std::vector<const Motion*>& a) const {
  torch::NoGradGuard no_grad;
  std::vector<Motion> out;
  std::vector<Interaction> holders;
  for (size_t begin = 0; begin < a.size(); begin += 64) {
    holders.clear();
    for (size_t i = begin; i < std::min(a.size(), begin + 64); ++i) {
      Interaction holder;
      holder.a = *a[i];
      holder.b = *a[i];
      holders.push_back(std::move(holder));
    }
    std::vector<const Interaction*> items;
    for (const Interaction& holder : holders) items.push_back(&holder);
    const Batch batch = to_device(make_batch(items, config()), impl_->device);
    const torch::Tensor poses = impl_->generator->forward(batch.a, batch.mask, batch.lengths).poses;
    for (size_t i = 0; i < holders.size(); ++i)
      out.push_back(tensor_to_motion(poses, static_cast<int>(i), holders[i].a.frames,
                                     config().joints, holders[i].a.fps));
  }
  return out;
}

}  // namespace reactgan

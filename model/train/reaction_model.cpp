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
  for (size_t begin = 0; begin < a.size(); begin += 64) {
    const std::vector<const Motion*> chunk(a.begin() + begin,
                                           a.begin() + std::min(a.size(), begin + 64));
    const Batch batch = to_device(make_input_batch(chunk), impl_->device);
    const torch::Tensor poses = impl_->generator->forward(batch.a, batch.mask, batch.lengths).poses;
    for (size_t i = 0; i < chunk.size(); ++i)
      out.push_back(tensor_to_motion(poses, static_cast<int>(i), chunk[i]->frames, config().joints,
                                     chunk[i]->fps));
  }
  return out;
}

}  // namespace reactgan

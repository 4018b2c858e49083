#include "model/train/generator_io.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "model/runtime/safetensors.h"

namespace reactgan {

void save_generator_safetensors(ReactionGenerator& generator, const std::string& path) {
  SafetensorsFile file;
  for (const auto& item : generator->named_parameters()) {
    const torch::Tensor value = item.value().detach().to(torch::kCPU).contiguous();
    NamedTensor tensor;
    tensor.shape = value.sizes().vec();
    tensor.values.assign(value.data_ptr<float>(), value.data_ptr<float>() + value.numel());
    file.tensors.emplace(item.key(), std::move(tensor));
  }
  file.metadata["format"] = "reactgan-generator-1";
  file.metadata["config"] = generator->config.to_json();
  write_safetensors(path, file);
}

ReactionGenerator load_generator_safetensors(const std::string& path) {
  const SafetensorsFile file = read_safetensors(path);
  const auto config_entry = file.metadata.find("config");
  if (config_entry == file.metadata.end())
    throw InputError(at_place(path, 0, "no reactgan config in the safetensors metadata"));
  ReactionGenerator generator(ModelConfig::from_json(config_entry->second, path + " (metadata)"));
  torch::NoGradGuard no_grad;
  for (auto& item : generator->named_parameters()) {
    const auto found = file.tensors.find(item.key());
    if (found == file.tensors.end())
      throw InputError(at_place(path, 0, "missing tensor '" + item.key() + "'"));
    if (found->second.shape != item.value().sizes().vec())
      throw InputError(
          at_place(path, 0, "tensor '" + item.key() + "' has the wrong shape for its config"));
    item.value().copy_(
        torch::from_blob(const_cast<float*>(found->second.values.data()), item.value().sizes()));
  }
  generator->eval();
  return generator;
}

ModelConfig read_model_config(const std::string& model_dir) {
  const std::string path = (std::filesystem::path(model_dir) / kConfigFile).string();
  std::ifstream in(path);
  if (!in)
    throw InputError(
        at_place(path, 0, "no model config here; is " + model_dir + " a reactgan model folder?"));
  std::stringstream text;
  text << in.rdbuf();
  return ModelConfig::from_json(text.str(), path);
}

}  // namespace reactgan

#pragma once
// The generator's weights as safetensors (the model folder's generator.safetensors, with
// the config in its metadata) and the model folder's file names.
#include <string>

#include "model/train/generator.h"

namespace reactgan {

inline constexpr const char* kConfigFile = "config.json";
inline constexpr const char* kCheckpointFile = "checkpoint.pt";
inline constexpr const char* kGeneratorFile = "generator.safetensors";

void save_generator_safetensors(ReactionGenerator& generator, const std::string& path);
// Reads config (from the metadata) and weights; throws InputError naming the file.
ReactionGenerator load_generator_safetensors(const std::string& path);
ModelConfig read_model_config(const std::string& model_dir);

}  // namespace reactgan

#include "model/runtime/model_config.h"

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/motion.h"

namespace reactgan {

// One field per line: clang-format cannot settle on a layout for this list.
// clang-format off
#define REACTGAN_CONFIG_FIELDS(X) \
  X(preset) \
  X(generator) \
  X(part_units) \
  X(decoder_units) \
  X(discriminator_units) \
  X(joints) \
  X(causal) \
  X(lookahead) \
  X(attention_prior) \
  X(class_ids) \
  X(reference_bones) \
  X(condition) \
  X(decode) \
  X(default_start) \
  X(decoder_sees_a) \
  X(dropout) \
  X(ema_decay) \
  X(noise_dims) \
  X(diversity_weight) \
  X(diversity_target) \
  X(adversarial) \
  X(multiclass) \
  X(bone_loss) \
  X(continuity_loss) \
  X(l1_loss) \
  X(alpha) \
  X(beta) \
  X(gamma) \
  X(real_label) \
  X(continuity_k) \
  X(continuity_dt) \
  X(continuity_lambda) \
  X(interaction_loss) \
  X(l2_loss) \
  X(l2_weight) \
  X(ground_loss) \
  X(interaction_weight) \
  X(interaction_reach) \
  X(ground_weight) \
  X(motion_loss) \
  X(motion_weight) \
  X(velocity_loss) \
  X(velocity_weight) \
  X(learning_rate) \
  X(batch_size) \
  X(seed) \
  X(fps) \
  X(mirror) \
  X(window) \
  X(window_stride)
// clang-format on

std::string ModelConfig::to_json() const {
  nlohmann::json j;
#define WRITE_FIELD(name) j[#name] = name;
  REACTGAN_CONFIG_FIELDS(WRITE_FIELD)
#undef WRITE_FIELD
  return j.dump(2);
}

ModelConfig ModelConfig::from_json(const std::string& text, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& error) {
    throw InputError(at_place(source, 0, std::string("not valid JSON: ") + error.what()));
  }
  ModelConfig config;
  std::string field;
  try {
#define READ_FIELD(name) \
  field = #name;         \
  if (j.contains(#name)) j.at(#name).get_to(config.name);
    REACTGAN_CONFIG_FIELDS(READ_FIELD)
#undef READ_FIELD
  } catch (const nlohmann::json::exception& error) {
    throw InputError(at_place(source, 0, "field '" + field + "': " + error.what()));
  }
  if (config.generator != "seq2seq" && config.generator != "part" &&
      config.generator != "part_attentive")
    throw InputError(at_place(source, 0,
                              "field 'generator' is '" + config.generator +
                                  "'; expected seq2seq, part or part_attentive"));
  if (!plausible_frame_rate(config.fps))
    throw InputError(at_place(source, 0, "field 'fps' must be from 0.1 to 10000"));
  // Bounded before any module is built from them: 1e9 units would die inside LibTorch.
  if (config.lookahead < 0 || config.joints <= 0 || config.joints > 1000 ||
      config.part_units <= 0 || config.part_units > 100000 || config.decoder_units <= 0 ||
      config.decoder_units > 100000 || config.discriminator_units <= 0 || config.noise_dims < 0 ||
      config.noise_dims > 10000 || config.discriminator_units > 100000 || config.batch_size <= 0)
    throw InputError(at_place(source, 0,
                              "fields 'joints' (1-1000), 'part_units', 'decoder_units', "
                              "'discriminator_units' (1-100000), 'noise_dims' (0-10000), "
                              "'batch_size' (> 0) and 'lookahead' (>= 0) are out of range"));
  if (!(config.attention_prior >= 0 && config.attention_prior <= 1000))
    throw InputError(at_place(source, 0, "field 'attention_prior' must be from 0 to 1000 frames"));
  if (config.condition != "none" && config.condition != "start")
    throw InputError(at_place(
        source, 0, "field 'condition' is '" + config.condition + "'; expected none or start"));
  if (config.decode != "absolute" && config.decode != "residual")
    throw InputError(at_place(
        source, 0, "field 'decode' is '" + config.decode + "'; expected absolute or residual"));
  if (!config.default_start.empty() &&
      config.default_start.size() != static_cast<size_t>(config.joints) * 3)
    throw InputError(at_place(source, 0, "field 'default_start' needs joints x 3 values"));
  return config;
}

int ModelConfig::class_index(int class_id) const {
  for (int i = 0; i < class_count(); ++i)
    if (class_ids[i] == class_id) return i;
  return -1;
}

const std::vector<ModelPreset>& model_presets() {
  static const std::vector<ModelPreset> presets = [] {
    std::vector<ModelPreset> list;
    auto add = [&list](const char* name, const char* description, int part, int decoder,
                       auto&& adjust) {
      ModelConfig config;
      config.preset = name;
      config.part_units = part, config.decoder_units = decoder;
      adjust(config);
      list.push_back({name, description, config});
    };
    auto as_is = [](ModelConfig&) {};
    add("sbu", "the paper's SBU sizes (40/200)", 40, 200, as_is);
    add("sbu_streaming", "sbu with causal attention and a 2-frame look-ahead, for live use", 40,
        200, [](ModelConfig& c) { c.causal = true, c.lookahead = 2; });
    add("hhoi", "the paper's HHOI sizes (60/300)", 60, 300, as_is);
    add("2c", "the paper's 2C sizes (200/1000)", 200, 1000, as_is);
    add("tiny", "for tests (8/32)", 8, 32, [](ModelConfig& c) { c.discriminator_units = 8; });
    return list;
  }();
  return presets;
}

std::vector<std::string> preset_names() {
  std::vector<std::string> names;
  for (const ModelPreset& preset : model_presets()) names.push_back(preset.name);
  return names;
}

ModelConfig preset_config(const std::string& name) {
  std::string names;
  for (const ModelPreset& preset : model_presets()) {
    if (preset.name == name) return preset.config;
    names += (names.empty() ? "" : ", ") + preset.name;
  }
  throw InputError("unknown preset '" + name + "'; expected " + names);
}

}  // namespace reactgan

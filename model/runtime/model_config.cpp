#include "model/runtime/model_config.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <type_traits>

#include "core/error.h"
#include "core/json_depth.h"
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
  X(encoder_motion_gain) \
  X(discriminator_sees_a) \
  X(decoder_frame) \
  X(dropout) \
  X(ema_decay) \
  X(average_from_epoch) \
  X(noise_dims) \
  X(diversity_weight) \
  X(diversity_target) \
  X(variety_loss) \
  X(variety_samples) \
  X(motion_gate) \
  X(motion_gate_lead) \
  X(hand_reach) \
  X(hand_reach_start_contact) \
  X(hand_reach_start_radius) \
  X(path_gate) \
  X(return_gate) \
  X(adversarial) \
  X(multiclass) \
  X(bone_loss) \
  X(continuity_loss) \
  X(l1_loss) \
  X(alpha) \
  X(beta) \
  X(gamma) \
  X(l1_shift) \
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
  X(peak_speed_loss) \
  X(peak_speed_weight) \
  X(peak_classes) \
  X(velocity_loss) \
  X(velocity_weight) \
  X(timing_loss) \
  X(timing_weight) \
  X(timing_about_torso) \
  X(timing_classes) \
  X(articulation_loss) \
  X(articulation_weight) \
  X(class_loss) \
  X(class_weight) \
  X(reach_loss) \
  X(reach_weight) \
  X(learning_rate) \
  X(structure_learning_rate) \
  X(batch_size) \
  X(seed) \
  X(fps) \
  X(roles) \
  X(mirror) \
  X(both_ways) \
  X(time_warps) \
  X(body_scales) \
  X(b_turns) \
  X(idle_pads) \
  X(still_pairs) \
  X(sensor_noise) \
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

namespace {

// Each value as its type demands, exactly: 2.7 is not an integer (get_to would truncate it),
// 2^33 + 200 is no int (it was read as 200), "1" is not a number, and a number must be
// finite and fit the type (1e77 as an int or 1e39 as a float is undefined behaviour).
template <typename T>
void check_value(const nlohmann::json& value) {
  if constexpr (std::is_same_v<T, bool>) {
    if (!value.is_boolean()) throw std::invalid_argument("expected true or false");
  } else if constexpr (std::is_integral_v<T>) {
    if (!value.is_number_integer()) throw std::invalid_argument("expected a whole number");
    const bool fits =
        value.is_number_unsigned()
            ? value.get<uint64_t>() <= static_cast<uint64_t>(std::numeric_limits<T>::max())
            : value.get<int64_t>() >= static_cast<int64_t>(std::numeric_limits<T>::min()) &&
                  (std::is_unsigned_v<T> ||
                   value.get<int64_t>() <= static_cast<int64_t>(std::numeric_limits<T>::max()));
    if (!fits || (std::is_unsigned_v<T> && !value.is_number_unsigned() && value.get<int64_t>() < 0))
      throw std::invalid_argument("a whole number out of range");
  } else if constexpr (std::is_floating_point_v<T>) {
    if (!value.is_number() || !std::isfinite(value.get<double>()) ||
        std::abs(value.get<double>()) > std::numeric_limits<T>::max())
      throw std::invalid_argument("expected a finite number");
  } else if constexpr (std::is_same_v<T, std::string>) {
    if (!value.is_string()) throw std::invalid_argument("expected a string");
  }
}

template <typename T>
void read_field(const nlohmann::json& value, T& out) {
  if constexpr (std::is_same_v<T, std::vector<int>> || std::is_same_v<T, std::vector<float>>) {
    if (!value.is_array()) throw std::invalid_argument("expected a list");
    if (value.size() > 100000) throw std::invalid_argument("a list of over 100000 values");
    for (const nlohmann::json& element : value) check_value<typename T::value_type>(element);
  } else {
    check_value<T>(value);
  }
  value.get_to(out);
}

// The generator's weights, roughly, in floats: what loading or training it would allocate.
double parameter_count(const ModelConfig& c) {
  const double dims = 3.0 * c.joints, parts = 5.0 * c.part_units, d = c.decoder_units;
  const double encoder = 4.0 * parts * (dims + c.part_units);
  const double decoder =
      4.0 * d * (dims + c.decoder_state_dims() + parts + c.noise_dims + c.placement_dims() + d);
  const double attention = d * parts + d * d;
  const double discriminator = 8.0 * c.discriminator_units *
                               ((c.discriminator_sees_a ? 3 : 2) * dims + c.discriminator_units);
  // The class head (class_loss): a linear map from each frame's encoder state to the classes.
  const double class_head =
      c.class_loss ? (parts + 1) * static_cast<double>(c.class_ids.size()) : 0;
  return encoder + decoder + attention + discriminator + class_head;
}

// Ranges of the numbers that train and react use: past them, training diverges or a model
// allocates gigabytes (decoder_units 100000 asked for 40 GB).
void check_ranges(const ModelConfig& c, const std::string& source) {
  auto require = [&](bool ok, const std::string& message) {
    if (!ok) throw InputError(at_place(source, 0, message));
  };
  require(parameter_count(c) <= 1e8,
          "the sizes ('part_units', 'decoder_units', 'discriminator_units', 'joints', "
          "'noise_dims') make a model of over 100 million weights (400 MB)");
  require(c.dropout >= 0 && c.dropout < 1, "field 'dropout' must be from 0 to below 1");
  require(c.ema_decay >= 0 && c.ema_decay < 1, "field 'ema_decay' must be from 0 to below 1");
  require(c.average_from_epoch >= 0 && c.average_from_epoch <= 10'000'000,
          "field 'average_from_epoch' must be from 0 (off) to 10000000");
  require(c.encoder_motion_gain >= 0.1f && c.encoder_motion_gain <= 100.0f,
          "field 'encoder_motion_gain' must be from 0.1 to 100");
  require(c.learning_rate > 0 && c.learning_rate <= 1, "field 'learning_rate' must be in (0, 1]");
  require(c.structure_learning_rate >= 0 && c.structure_learning_rate <= 1,
          "field 'structure_learning_rate' must be from 0 (learning_rate) to 1");
  require(c.real_label > 0 && c.real_label <= 1, "field 'real_label' must be in (0, 1]");
  for (float weight :
       {c.alpha, c.beta, c.gamma, c.continuity_lambda, c.l2_weight, c.interaction_weight,
        c.interaction_reach, c.ground_weight, c.motion_weight, c.peak_speed_weight,
        c.velocity_weight, c.timing_weight, c.articulation_weight, c.reach_weight, c.class_weight,
        c.diversity_weight, c.diversity_target})
    require(weight >= 0 && weight <= 1e6, "loss weights and targets must be from 0 to 1e6");
  require(c.hand_reach_start_contact >= 0.005f && c.hand_reach_start_contact <= 0.5f,
          "field 'hand_reach_start_contact' must be from 0.005 to 0.5 (metres)");
  require(c.hand_reach_start_radius >= 0.05f && c.hand_reach_start_radius <= 1.5f,
          "field 'hand_reach_start_radius' must be from 0.05 to 1.5 (metres)");
  require(c.l1_shift >= 0 && c.l1_shift <= 30, "field 'l1_shift' must be from 0 to 30 frames");
  require(c.continuity_k >= 1 && c.continuity_dt >= 1 && c.window >= 0 && c.window_stride >= 1,
          "fields 'continuity_k', 'continuity_dt', 'window_stride' must be at least 1 and "
          "'window' at least 0");
  for (float x : c.default_start)
    require(std::abs(x) <= 100, "field 'default_start' holds a coordinate beyond 100 m");
  for (float bone : c.reference_bones)
    require(bone >= 0 && bone <= 10, "field 'reference_bones' holds a bone beyond 10 m");
  for (int id : c.class_ids) require(id >= 0 && id <= 1000, "field 'class_ids' holds a bad id");
  for (int id : c.timing_classes)
    require(id >= 0 && id <= 1000, "field 'timing_classes' holds a bad id");
  for (int id : c.peak_classes)
    require(id >= 0 && id <= 1000, "field 'peak_classes' holds a bad id");
  for (float warp : c.time_warps)
    require(warp >= 0.25f && warp <= 4, "field 'time_warps' holds a factor outside 0.25-4");
  require(c.sensor_noise >= 0 && c.sensor_noise <= 0.5f,
          "field 'sensor_noise' must be from 0 to 0.5 (metres)");
  for (float turn : c.b_turns)
    require(turn >= -90 && turn <= 90, "field 'b_turns' holds an angle outside -90 to 90 degrees");
  for (float scale : c.body_scales)
    require(scale >= 0.5f && scale <= 2, "field 'body_scales' holds a scale outside 0.5-2");
  for (float idle : c.idle_pads)
    require(idle >= 0 && idle <= 5, "field 'idle_pads' holds a pad outside 0-5 seconds");
  require(c.still_pairs >= 0 && c.still_pairs <= 1,
          "field 'still_pairs' must be a share from 0 to 1");
  require(c.variety_samples >= 2 && c.variety_samples <= 8,
          "field 'variety_samples' must be from 2 to 8");
}

}  // namespace

ModelConfig ModelConfig::from_json(const std::string& text, const std::string& source) {
  require_json_depth(text, source);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& error) {
    throw InputError(at_place(source, 0, std::string("not valid JSON: ") + error.what()));
  }
  // [], 42 or {} is no model's config: without these checks each read as every default.
  if (!j.is_object() || !j.contains("generator"))
    throw InputError(at_place(source, 0,
                              "not a reactgan model config (expected a JSON object with "
                              "\"generator\" and the model's sizes)"));
  ModelConfig config;
  std::string field;
  try {
#define READ_FIELD(name) \
  field = #name;         \
  if (j.contains(#name)) read_field(j.at(#name), config.name);
    REACTGAN_CONFIG_FIELDS(READ_FIELD)
#undef READ_FIELD
  } catch (const std::exception& error) {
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
  if (config.roles != "recorded" && config.roles != "actor-first")
    throw InputError(at_place(
        source, 0, "field 'roles' is '" + config.roles + "'; expected recorded or actor-first"));
  if (config.decoder_frame != "a" && config.decoder_frame != "b" &&
      config.decoder_frame != "b-pose" && config.decoder_frame != "a+b")
    throw InputError(at_place(
        source, 0,
        "field 'decoder_frame' is '" + config.decoder_frame + "'; expected a, b, b-pose or a+b"));
  if (config.decoder_frame == "a+b" && config.decoder_sees_a)
    throw InputError(
        at_place(source, 0, "field 'decoder_frame' a+b does not go with 'decoder_sees_a'"));
  if (config.motion_gate && !config.conditioned())
    throw InputError(at_place(source, 0,
                              "field 'motion_gate' gates B's motion from its start: it needs "
                              "'condition' start"));
  if (config.motion_gate_lead < 0 || config.motion_gate_lead > 1000 ||
      (config.motion_gate && config.causal && config.motion_gate_lead > config.lookahead))
    throw InputError(at_place(source, 0,
                              "field 'motion_gate_lead' must be from 0 to 1000 frames, and for "
                              "a causal model at most its 'lookahead'"));
  if (config.hand_reach && (!config.motion_gate || config.joints != 15))
    throw InputError(at_place(source, 0,
                              "field 'hand_reach' moves SBU's hands (15 joints) as far as the "
                              "motion gate lets B move: it needs 'joints' 15 and 'motion_gate'"));
  if (config.path_gate && (!config.motion_gate || config.joints != 15))
    throw InputError(at_place(source, 0,
                              "field 'path_gate' gates the way of SBU's torso (15 joints) "
                              "beside the motion gate: it needs 'joints' 15 and 'motion_gate'"));
  if (config.return_gate && (!config.motion_gate || config.joints != 15))
    throw InputError(at_place(source, 0,
                              "field 'return_gate' eases SBU's pose (15 joints) about its torso "
                              "by the motion gate's measure: it needs 'joints' 15 and "
                              "'motion_gate'"));
  if (!config.default_start.empty() &&
      config.default_start.size() != static_cast<size_t>(config.joints) * 3)
    throw InputError(at_place(source, 0, "field 'default_start' needs joints x 3 values"));
  check_ranges(config, source);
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

#include "retarget/joint_mapping.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/json_depth.h"
#include "core/regular_file.h"
#include "core/skeleton.h"

namespace reactgan {

namespace {

// Lower case without prefixes and separators: "mixamorig:LeftArm" -> "leftarm",
// "upper_arm.L" -> "upperarml".
std::string canonical(std::string name) {
  // Namespaces (FBX/Maya "Character1:LeftArm", "mixamorig:LeftArm") say nothing of the joint.
  if (const size_t colon = name.rfind(':'); colon != std::string::npos && colon + 1 < name.size())
    name = name.substr(colon + 1);
  for (const char* prefix : {"mixamorig:", "mixamorig_", "mixamorig", "bip01 ", "bip01_", "def-"}) {
    std::string lower;
    for (char c : name) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (lower.rfind(prefix, 0) == 0) {
      name = name.substr(std::string(prefix).size());
      break;
    }
  }
  std::string out;
  for (char c : name)
    if (std::isalnum(static_cast<unsigned char>(c)))
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// Candidates per SBU joint, best first (already canonical).
const std::vector<std::vector<std::string>>& candidates() {
  static const std::vector<std::vector<std::string>> table = {
      {"head"},
      {"neck", "neck1", "neck01"},
      {"torso", "spine1", "chest", "spine2", "spine01", "spine", "upperchest"},
      {"leftarm", "upperarml", "upperarmleft", "lupperarm", "leftupperarm", "upperarm01l",
       "leftshoulder"},
      {"leftelbow", "leftforearm", "forearml", "lowerarml", "lforearm", "leftlowerarm",
       "lowerarm01l"},
      {"lefthand", "handl", "lhand", "lefthandwrist", "leftwrist", "wristl"},
      {"rightarm", "upperarmr", "upperarmright", "rupperarm", "rightupperarm", "upperarm01r",
       "rightshoulder"},
      {"rightelbow", "rightforearm", "forearmr", "lowerarmr", "rforearm", "rightlowerarm",
       "lowerarm01r"},
      {"righthand", "handr", "rhand", "righthandwrist", "rightwrist", "wristr"},
      {"lefthip", "leftupleg", "thighl", "upperlegl", "lthigh", "leftupperleg", "upperleg01l"},
      {"leftknee", "leftleg", "shinl", "calfl", "lowerlegl", "lcalf", "leftlowerleg",
       "lowerleg01l"},
      {"leftfoot", "footl", "lfoot", "leftankle", "anklel"},
      {"righthip", "rightupleg", "thighr", "upperlegr", "rthigh", "rightupperleg", "upperleg01r"},
      {"rightknee", "rightleg", "shinr", "calfr", "lowerlegr", "rcalf", "rightlowerleg",
       "lowerleg01r"},
      {"rightfoot", "footr", "rfoot", "rightankle", "ankler"},
  };
  return table;
}

}  // namespace

void apply_joint_map(const std::vector<std::string>& names, const std::string& source,
                     const JointMapOverride& overrides, std::vector<int>& mapping) {
  const Skeleton& skeleton = sbu_skeleton();
  mapping.resize(skeleton.joint_count(), -1);
  for (const auto& [sbu_name, file_name] : overrides) {
    const auto joint =
        std::find(skeleton.joint_names.begin(), skeleton.joint_names.end(), sbu_name);
    if (joint == skeleton.joint_names.end()) {
      std::string known;
      for (const std::string& name : skeleton.joint_names)
        known += (known.empty() ? "" : ", ") + name;
      throw InputError(at_place(
          source, 0,
          "joint map: '" + sbu_name + "' is not one of reactgan's joints (" + known + ")"));
    }
    const auto match = std::find(names.begin(), names.end(), file_name);
    if (match == names.end())
      throw InputError(at_place(
          source, 0,
          "joint map: '" + file_name + "' (for " + sbu_name + ") is not a joint of this file"));
    mapping[joint - skeleton.joint_names.begin()] = static_cast<int>(match - names.begin());
  }
}

std::vector<int> map_to_sbu_joints(const std::vector<std::string>& names, const std::string& source,
                                   const JointMapOverride& overrides) {
  std::vector<std::string> given;
  for (const std::string& name : names) given.push_back(canonical(name));
  // reactgan's own files name the upper-arm joint "left_shoulder"; CMU's "LeftShoulder" is
  // a clavicle, so "LeftArm" comes first and "left_shoulder" only when there is none.
  const Skeleton& skeleton = sbu_skeleton();
  std::vector<int> mapping(skeleton.joint_count(), -1);
  apply_joint_map(names, source, overrides, mapping);
  std::string missing;
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    if (mapping[j] >= 0) continue;  // given by the override
    // Exact names first; then names that end with one ("a_lefthip", "char_leftupleg").
    for (const bool suffix : {false, true})
      for (const std::string& candidate : candidates()[j]) {
        for (size_t i = 0; i < given.size() && mapping[j] < 0; ++i)
          if (suffix ? given[i].size() > candidate.size() &&
                           given[i].compare(given[i].size() - candidate.size(), candidate.size(),
                                            candidate) == 0
                     : given[i] == candidate)
            mapping[j] = static_cast<int>(i);
        if (mapping[j] >= 0) break;
      }
    if (mapping[j] < 0) missing += (missing.empty() ? "" : ", ") + skeleton.joint_names[j];
  }
  if (!missing.empty()) {
    // A handful of the file's names, each cut short: a 6,000-bone rig or binary junk in a
    // name must not make a megabyte-long message.
    std::string all;
    constexpr size_t kShown = 8;
    for (size_t i = 0; i < names.size() && i < kShown; ++i)
      all += (all.empty() ? "" : ", ") + printable(names[i]);
    if (names.size() > kShown) all += ", ... " + std::to_string(names.size() - kShown) + " more";
    throw InputError(at_place(
        source, 0, "cannot map these joints: " + missing + " (the file's joints: " + all + ")"));
  }
  return mapping;
}

JointMapOverride read_joint_map(const std::string& path) {
  require_regular_file(path);
  const std::optional<std::string> text = read_json_text(path);
  if (!text) throw InputError(path + ": cannot open the joint map");
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(*text);
  } catch (const nlohmann::json::exception& error) {
    throw InputError(path + ": not valid JSON (" + error.what() + ")");
  }
  if (!json.is_object())
    throw InputError(path +
                     ": a joint map is a JSON object {\"left_shoulder\": \"upperarm_L\", ...}");
  JointMapOverride map;
  for (const auto& [key, value] : json.items()) {
    if (!value.is_string())
      throw InputError(path + ": \"" + key + "\" must name a joint of the rig (a string)");
    map[key] = value.get<std::string>();
  }
  return map;
}

}  // namespace reactgan

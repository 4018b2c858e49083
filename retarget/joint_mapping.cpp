#include "joint_mapping.h"

#include <algorithm>
#include <cctype>

#include "core/error.h"
#include "core/skeleton.h"

namespace reactgan {

namespace {

// Lower case without prefixes and separators: "mixamorig:LeftArm" -> "leftarm",
// "upper_arm.L" -> "upperarml".
std::string canonical(std::string name) {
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

std::vector<int> map_to_sbu_joints(const std::vector<std::string>& names,
                                   const std::string& source) {
  std::vector<std::string> given;
  for (const std::string& name : names) given.push_back(canonical(name));
  // reactgan's own files name the upper-arm joint "left_shoulder"; CMU's "LeftShoulder" is
  // a clavicle, so "LeftArm" comes first and "left_shoulder" only when there is none.
  const Skeleton& skeleton = sbu_skeleton();
  std::vector<int> mapping(skeleton.joint_count(), -1);
  std::string missing;
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    for (const std::string& candidate : candidates()[j]) {
      for (size_t i = 0; i < given.size() && mapping[j] < 0; ++i)
        if (given[i] == candidate) mapping[j] = static_cast<int>(i);
      if (mapping[j] >= 0) break;
    }
    if (mapping[j] < 0) missing += (missing.empty() ? "" : ", ") + skeleton.joint_names[j];
  }
  if (!missing.empty()) {
    std::string all;
    for (const std::string& name : names) all += (all.empty() ? "" : ", ") + name;
    throw InputError(at_place(
        source, 0, "cannot map these joints: " + missing + " (the file's joints: " + all + ")"));
  }
  return mapping;
}

}  // namespace reactgan

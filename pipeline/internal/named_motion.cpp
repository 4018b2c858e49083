#include "pipeline/internal/named_motion.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "core/error.h"
#include "core/json_depth.h"
#include "core/skeleton.h"
#include "retarget/joint_mapping.h"
#include "retarget/skeleton_structure.h"

namespace reactgan::pipeline {

namespace {

// As the 15-joint readers (datasets/motion_io.cpp): past 100 km is no capture, and would
// overflow to inf in the maths after.
bool plausible_point(const std::vector<float>& xyz) {
  if (xyz.size() != 3) return false;
  for (float v : xyz)
    if (!std::isfinite(v) || std::abs(v) > 1e5f) return false;
  return true;
}

std::vector<Eigen::Vector3f> points(const nlohmann::json& list, size_t count,
                                    const std::string& path, const char* what) {
  if (!list.is_array() || list.size() != count)
    throw InputError(path + ": '" + what + "' must list " + std::to_string(count) +
                     " [x, y, z], one per joint name");
  std::vector<Eigen::Vector3f> out;
  for (const nlohmann::json& p : list) {
    const auto xyz = p.get<std::vector<float>>();
    if (!plausible_point(xyz))
      throw InputError(path + ": '" + what +
                       "': expected [x, y, z] of finite metres within 100 km");
    out.emplace_back(xyz[0], xyz[1], xyz[2]);
  }
  return out;
}

// With "parents" (and "rest", the rest pose, else the first frame) the humanoid is found
// from the hierarchy as for rigs; without, by the joints' names.
std::vector<int> map_joints(const nlohmann::json& json, const std::vector<std::string>& names,
                            const std::string& path) {
  if (!json.contains("parents")) return map_to_sbu_joints(names, path);
  SkeletonGraph skeleton;
  skeleton.names = names;
  const nlohmann::json& parents = json.at("parents");
  if (!parents.is_array() || parents.size() != names.size())
    throw InputError(path + ": 'parents' must give one parent index (or -1) per joint name");
  for (size_t j = 0; j < names.size(); ++j) {
    // Whole numbers only, checked before converting: 1.7e43 as an int is undefined.
    const nlohmann::json& parent = parents[j];
    if (!parent.is_number_integer() || parent.get<long long>() < -1 ||
        parent.get<long long>() >= static_cast<long long>(j))
      throw InputError(path + ": 'parents'[" + std::to_string(j) +
                       "] must be -1 or the index of an earlier joint");
    skeleton.parents.push_back(static_cast<int>(parent.get<long long>()));
  }
  skeleton.positions = points(json.contains("rest") ? json.at("rest") : json.at("frames").at(0),
                              names.size(), path, json.contains("rest") ? "rest" : "frames");
  return map_humanoid(skeleton, path).sbu_joints;
}

}  // namespace

std::optional<Motion> read_named_motion(const std::string& path, float fps) {
  const std::optional<std::string> text = read_json_text(path);
  if (!text) return std::nullopt;
  const nlohmann::json json = nlohmann::json::parse(*text, nullptr, false);
  if (!json.is_object() || !json.contains("joint_names") || !json.contains("frames"))
    return std::nullopt;  // another format (or not JSON): read_interaction_input says which
  try {
    const std::vector<std::string> names = json.at("joint_names").get<std::vector<std::string>>();
    const nlohmann::json& frames = json.at("frames");
    if (!frames.is_array() || frames.empty())
      throw InputError(path + ": 'frames' must be a non-empty array");
    const std::vector<int> mapping = map_joints(json, names, path);
    Motion motion(static_cast<int>(frames.size()), sbu::kJointCount, json.value("fps", fps));
    if (!plausible_frame_rate(motion.fps))
      throw InputError(path + ": 'fps' must be from 0.1 to 10000");
    for (int f = 0; f < motion.frames; ++f) {
      const nlohmann::json& frame = frames[f];
      if (!frame.is_array() || frame.size() != names.size())
        throw InputError(path + ": frame " + std::to_string(f) + " has " +
                         std::to_string(frame.size()) + " joints, 'joint_names' " +
                         std::to_string(names.size()));
      for (int j = 0; j < sbu::kJointCount; ++j) {
        const auto xyz = frame[mapping[j]].get<std::vector<float>>();
        if (!plausible_point(xyz))
          throw InputError(path + ": frame " + std::to_string(f) + ", joint " + names[mapping[j]] +
                           ": expected [x, y, z] of finite metres within 100 km");
        motion.at(f, j) = Eigen::Vector3f(xyz[0], xyz[1], xyz[2]);
      }
    }
    return motion;
  } catch (const nlohmann::json::exception& error) {
    throw InputError(path + ": " + error.what());
  }
}

}  // namespace reactgan::pipeline

#include "cli/named_motion.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "core/error.h"
#include "core/skeleton.h"
#include "retarget/joint_mapping.h"

namespace reactgan::cli {

std::optional<Motion> read_named_motion(const std::string& path, float fps) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  const nlohmann::json json = nlohmann::json::parse(in, nullptr, false);
  if (!json.is_object() || !json.contains("joint_names") || !json.contains("frames"))
    return std::nullopt;  // another format (or not JSON): read_interaction_input says which
  try {
    const std::vector<std::string> names = json.at("joint_names").get<std::vector<std::string>>();
    const std::vector<int> mapping = map_to_sbu_joints(names, path);
    const nlohmann::json& frames = json.at("frames");
    if (!frames.is_array() || frames.empty())
      throw InputError(path + ": 'frames' must be a non-empty array");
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
        if (xyz.size() != 3 || !std::isfinite(xyz[0]) || !std::isfinite(xyz[1]) ||
            !std::isfinite(xyz[2]))
          throw InputError(path + ": frame " + std::to_string(f) + ", joint " + names[mapping[j]] +
                           ": expected [x, y, z] of finite numbers");
        motion.at(f, j) = Eigen::Vector3f(xyz[0], xyz[1], xyz[2]);
      }
    }
    return motion;
  } catch (const nlohmann::json::exception& error) {
    throw InputError(path + ": " + error.what());
  }
}

}  // namespace reactgan::cli

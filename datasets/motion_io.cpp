#include "datasets/motion_io.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/file_names.h"
#include "core/json_depth.h"
#include "core/skeleton.h"
#include "datasets/sbu_reader.h"

namespace reactgan {

// Joint positions past 100 km are no capture: they would overflow to inf in later maths.
constexpr float kMaxCoordinate = 1e5f;

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(
        at_place(path, 0, std::filesystem::exists(path) ? "cannot be opened" : "no such file"));
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

bool parse_number(std::string_view field, float& value) {
  while (!field.empty() && (field.front() == ' ' || field.front() == '\t')) field.remove_prefix(1);
  while (!field.empty() && (field.back() == ' ' || field.back() == '\t' || field.back() == '\r'))
    field.remove_suffix(1);
  const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
  return !field.empty() && error == std::errc() && end == field.data() + field.size();
}

constexpr int kDims = sbu::kJointCount * 3;

// One frame of JSON: 45 numbers, or 15 [x,y,z] triples.
void json_frame(const nlohmann::json& frame, const std::string& where, std::vector<float>& out) {
  std::vector<float> values;
  if (!frame.is_array()) throw InputError(where + ": a frame must be an array");
  for (const auto& item : frame) {
    if (item.is_array()) {
      if (item.size() != 3) throw InputError(where + ": a joint must be [x, y, z]");
      for (const auto& v : item) values.push_back(v.get<float>());
    } else {
      values.push_back(item.get<float>());
    }
  }
  if (values.size() != kDims)
    throw InputError(where + ": expected 15 joints (45 numbers), found " +
                     std::to_string(values.size()) + " numbers");
  for (float v : values)
    if (!std::isfinite(v) || std::abs(v) > kMaxCoordinate)
      throw InputError(where + ": not a finite number within 100 km");
  out.insert(out.end(), values.begin(), values.end());
}

Motion json_motion(const nlohmann::json& frames, const std::string& path, const char* key,
                   float fps) {
  if (!frames.is_array() || frames.empty())
    throw InputError(
        at_place(path, 0, std::string("'") + key + "' must be a non-empty array of frames"));
  Motion motion(0, sbu::kJointCount, fps);
  for (size_t f = 0; f < frames.size(); ++f)
    json_frame(frames[f], at_place(path, 0, std::string(key) + "[" + std::to_string(f) + "]"),
               motion.positions);
  motion.frames = static_cast<int>(frames.size());
  return motion;
}

nlohmann::json frames_json(const Motion& motion) {
  nlohmann::json frames = nlohmann::json::array();
  for (int f = 0; f < motion.frames; ++f) {
    const auto pose = motion.pose(f);
    frames.push_back(std::vector<float>(pose.data(), pose.data() + pose.size()));
  }
  return frames;
}

}  // namespace

Motion read_motion_csv(const std::string& path, float fps) {
  std::string text = read_text(path);
  // A UTF-8 byte order mark (Excel writes one) is no part of the first value.
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.erase(0, 3);
  std::istringstream in(text);
  Motion motion(0, sbu::kJointCount, fps);
  std::string line;
  long line_number = 0;
  std::vector<float> values;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    values.clear();
    size_t numbers = 0, fields = 0;
    std::string_view rest(line);
    while (true) {
      const size_t comma = rest.find(',');
      float value = 0;
      numbers += parse_number(rest.substr(0, comma), value);
      ++fields;
      values.push_back(value);
      if (comma == std::string_view::npos) break;
      rest.remove_prefix(comma + 1);
    }
    if (numbers != fields) {
      // A header names the columns: no number in it. A first line with some numbers is a
      // broken frame, not a header to skip.
      if (motion.frames == 0 && line_number == 1 && numbers == 0) continue;
      throw InputError(at_place(path, line_number, "a value is not a number"));
    }
    if (values.size() == kDims + 1) values.erase(values.begin());  // leading frame number
    if (values.size() != kDims)
      throw InputError(at_place(
          path, line_number,
          "expected 45 values (x,y,z of 15 joints), found " + std::to_string(values.size())));
    for (float v : values)
      if (!std::isfinite(v) || std::abs(v) > kMaxCoordinate)
        throw InputError(
            at_place(path, line_number, "NaN, inf or beyond 100 km; expected finite metres"));
    motion.positions.insert(motion.positions.end(), values.begin(), values.end());
    ++motion.frames;
  }
  if (motion.frames == 0) throw InputError(at_place(path, 0, "no frames"));
  return motion;
}

Interaction read_interaction_json(const std::string& path, float fps) {
  nlohmann::json j;
  const std::string text = read_text(path);
  require_json_depth(text, path);
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& error) {
    throw InputError(at_place(path, 0, std::string("not valid JSON: ") + error.what()));
  }
  try {
    if (j.contains("fps")) fps = j.at("fps").get<float>();
    if (!plausible_frame_rate(fps))
      throw InputError(at_place(path, 0, "'fps' must be from 0.1 to 10000"));
    Interaction interaction;
    interaction.source_path = path;
    if (j.contains("a")) {
      interaction.a = json_motion(j.at("a"), path, "a", fps);
      if (j.contains("b")) interaction.b = json_motion(j.at("b"), path, "b", fps);
    } else if (j.contains("frames")) {
      interaction.a = json_motion(j.at("frames"), path, "frames", fps);
    } else {
      throw InputError(at_place(path, 0, "expected a 'frames' array (or 'a' and 'b')"));
    }
    return interaction;
  } catch (const nlohmann::json::exception& error) {
    throw InputError(at_place(path, 0, error.what()));
  }
}

Interaction read_interaction_input(const std::string& path, float fps) {
  const std::string ext = lowercase_extension(path);
  if (ext == ".txt") return read_sbu_file(path, fps);
  if (ext == ".json") return read_interaction_json(path, fps);
  if (ext == ".csv") {
    Interaction interaction;
    interaction.a = read_motion_csv(path, fps);
    interaction.source_path = path;
    return interaction;
  }
  throw InputError(
      at_place(path, 0, "unknown input format '" + ext + "'; expected .txt (SBU), .csv or .json"));
}

void write_interaction_json(const std::string& path, const Interaction& interaction) {
  nlohmann::json j;
  j["fps"] = interaction.a.fps;
  j["joint_names"] = sbu_skeleton().joint_names;
  j["units"] = "metres, +Y up";
  j["a"] = frames_json(interaction.a);
  if (!interaction.b.empty()) j["b"] = frames_json(interaction.b);
  write_file_atomically(path, j.dump());
}

}  // namespace reactgan

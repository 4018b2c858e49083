#include "datasets/sbu_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/skeleton.h"
#include "datasets/sbu_format.h"

namespace fs = std::filesystem;

namespace reactgan {

namespace {

std::string_view trim(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\r'))
    text.remove_suffix(1);
  return text;
}

// Splits one line into exactly kValuesPerLine finite floats or throws naming the place.
void parse_line(std::string_view line, const std::string& path, long line_number,
                std::vector<float>& values) {
  values.clear();
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    const std::string_view field =
        trim(line.substr(start, comma == std::string_view::npos ? line.npos : comma - start));
    const int column = static_cast<int>(values.size()) + 1;
    float value = 0.0f;
    const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
    if (field.empty() || error != std::errc() || end != field.data() + field.size())
      throw InputError(at_place(
          path, line_number,
          "value " + std::to_string(column) + " '" + std::string(field) + "' is not a number"));
    // SBU's values are normalised image coordinates and depth (about 0 to 5): past 1e6
    // the conversion to millimetres would overflow to inf.
    if (!std::isfinite(value) || std::abs(value) > 1e6f)
      throw InputError(at_place(path, line_number,
                                "value " + std::to_string(column) + " is " +
                                    printable(std::string(field)) +
                                    "; expected a finite number within 1e6"));
    values.push_back(value);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  if (values.size() != static_cast<size_t>(sbu_format::kValuesPerLine))
    throw InputError(at_place(
        path, line_number,
        "expected " + std::to_string(sbu_format::kValuesPerLine) +
            " comma-separated values (frame number, then x,y,z of A's 15 joints and B's 15), "
            "found " +
            std::to_string(values.size())));
}

// Fills set, class and sequence from .../sAAsBB/CC/NNN/skeleton_pos.txt.
void read_layout(const fs::path& file, Interaction& interaction) {
  const fs::path sequence_dir = file.parent_path();
  const fs::path class_dir = sequence_dir.parent_path();
  const fs::path set_dir = class_dir.parent_path();
  int subject_a = 0, subject_b = 0;
  if (!sbu_format::parse_set_name(set_dir.filename().string(), subject_a, subject_b)) return;
  const int label = sbu_format::class_id_from_name(class_dir.filename().string());
  if (label == 0) return;
  interaction.set_name = set_dir.filename().string();
  interaction.subject_a = subject_a;
  interaction.subject_b = subject_b;
  interaction.label = label;
  interaction.sequence = sequence_dir.filename().string();
}

bool is_directory(const fs::path& path) {
  std::error_code error;
  return fs::is_directory(path, error);
}

// A folder that cannot be listed (no permission, a link loop) is a bad file naming it: the
// scan goes on with the rest.
std::vector<fs::path> sorted_subdirectories(const fs::path& dir, std::vector<BadFile>& bad) {
  std::vector<fs::path> out;
  std::error_code error;
  for (fs::directory_iterator entry(dir, error); !error && entry != fs::directory_iterator();
       entry.increment(error)) {
    std::error_code status;
    if (entry->is_directory(status)) out.push_back(entry->path());
  }
  if (error)
    bad.push_back({dir.string(), "cannot list this folder (" + error.message() +
                                     "): its sequences were skipped"});
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

Interaction read_sbu_file(const std::string& path, float fps) {
  std::error_code kind_error;
  // A FIFO or device named skeleton_pos.txt would block the read forever.
  if (fs::exists(path, kind_error) && !fs::is_regular_file(path, kind_error))
    throw InputError(at_place(path, 0, "not a regular file"));
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::error_code error;
    throw InputError(at_place(
        path, 0, fs::exists(path, error) ? "cannot be opened for reading" : "no such file"));
  }
  constexpr int joints = sbu::kJointCount;
  std::vector<float> a_values, b_values, values;
  std::string line;
  long line_number = 0;
  int frames = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (trim(line).empty()) continue;  // tolerate blank lines, e.g. a trailing one
    parse_line(line, path, line_number, values);
    for (int j = 0; j < joints; ++j) {
      const float* a = &values[1 + 3 * j];
      const float* b = &values[1 + 3 * (joints + j)];
      const Eigen::Vector3f pa = sbu_format::to_metres(a[0], a[1], a[2]);
      const Eigen::Vector3f pb = sbu_format::to_metres(b[0], b[1], b[2]);
      a_values.insert(a_values.end(), pa.data(), pa.data() + 3);
      b_values.insert(b_values.end(), pb.data(), pb.data() + 3);
    }
    ++frames;
  }
  if (frames == 0) throw InputError(at_place(path, 0, "the file has no frames"));

  Interaction interaction;
  interaction.a = Motion(frames, joints, fps);
  interaction.b = Motion(frames, joints, fps);
  interaction.a.positions = std::move(a_values);
  interaction.b.positions = std::move(b_values);
  interaction.source_path = path;
  read_layout(fs::path(path), interaction);
  return interaction;
}

DatasetScan scan_sbu_dataset(const std::string& root, float fps) {
  if (!is_directory(root))
    throw InputError(at_place(root, 0,
                              "no such folder; expected an SBU-layout dataset "
                              "(<set>/<class>/<seq>/skeleton_pos.txt)"));
  DatasetScan scan;
  scan.root = root;
  int set_count = 0;
  for (const fs::path& set_dir : sorted_subdirectories(root, scan.bad_files)) {
    int subject_a = 0, subject_b = 0;
    if (!sbu_format::parse_set_name(set_dir.filename().string(), subject_a, subject_b)) continue;
    ++set_count;
    for (const fs::path& class_dir : sorted_subdirectories(set_dir, scan.bad_files)) {
      if (sbu_format::class_id_from_name(class_dir.filename().string()) == 0) {
        scan.bad_files.push_back(
            {class_dir.string(),
             at_place(class_dir.string(), 0, "not a class folder (expected 01..08)")});
        continue;
      }
      for (const fs::path& sequence_dir : sorted_subdirectories(class_dir, scan.bad_files)) {
        const fs::path file = sequence_dir / sbu_format::kSkeletonFile;
        try {
          scan.interactions.push_back(read_sbu_file(file.string(), fps));
        } catch (const InputError& error) {
          scan.bad_files.push_back({file.string(), error.what()});
        }
      }
    }
  }
  if (set_count == 0)
    throw InputError(at_place(root, 0,
                              "no set folders (sAAsBB) found; expected "
                              "<set>/<class>/<seq>/skeleton_pos.txt"));
  return scan;
}

}  // namespace reactgan

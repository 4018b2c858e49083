#include "datasets/sbu_format.h"

#include <cctype>
#include <cstdio>

namespace reactgan::sbu_format {

namespace {
struct ClassEntry {
  int id;
  const char* name;
  const char* short_name;
};
constexpr ClassEntry kClasses[] = {
    {1, "approaching", "approach"}, {2, "departing", "depart"},    {3, "kicking", "kick"},
    {4, "pushing", "push"},         {5, "shaking_hands", "shake"}, {6, "hugging", "hug"},
    {7, "exchanging", "exchange"},  {8, "punching", "punch"},
};
}  // namespace

std::string class_name(int class_id) {
  for (const auto& entry : kClasses)
    if (entry.id == class_id) return entry.name;
  return "class_" + std::to_string(class_id);
}

int class_id_from_name(const std::string& name) {
  bool digits = !name.empty() && name.size() <= 2;
  for (char c : name) digits = digits && std::isdigit(static_cast<unsigned char>(c));
  if (digits) {
    const int id = std::stoi(name);
    for (const auto& entry : kClasses)
      if (entry.id == id) return id;
    return 0;
  }
  for (const auto& entry : kClasses)
    if (name == entry.name || name == entry.short_name) return entry.id;
  return 0;
}

const std::vector<int>& all_class_ids() {
  static const std::vector<int> ids = {1, 2, 3, 4, 5, 6, 7, 8};
  return ids;
}

const std::vector<int>& paper_class_ids() {
  static const std::vector<int> ids = {3, 4, 8, 6, 5, 7};
  return ids;
}

Eigen::Vector3f to_metres(float x, float y, float z) {
  return {(1280.0f - 2560.0f * x) / 1000.0f, (960.0f - 1920.0f * y) / 1000.0f,
          (10000.0f * z / 7.8125f) / 1000.0f};
}

Eigen::Vector3f from_metres(const Eigen::Vector3f& m) {
  return {(1280.0f - 1000.0f * m.x()) / 2560.0f, (960.0f - 1000.0f * m.y()) / 1920.0f,
          1000.0f * m.z() * 7.8125f / 10000.0f};
}

bool parse_set_name(const std::string& name, int& subject_a, int& subject_b) {
  if (name.size() != 6 || name[0] != 's' || name[3] != 's') return false;
  for (int i : {1, 2, 4, 5})
    if (!std::isdigit(static_cast<unsigned char>(name[i]))) return false;
  subject_a = (name[1] - '0') * 10 + (name[2] - '0');
  subject_b = (name[4] - '0') * 10 + (name[5] - '0');
  return true;
}

std::string set_name(int subject_a, int subject_b) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "s%02ds%02d", subject_a, subject_b);
  return buffer;
}

}  // namespace reactgan::sbu_format

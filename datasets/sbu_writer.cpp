#include "datasets/sbu_writer.h"

#include <cstdio>
#include <stdexcept>

#include "core/atomic_file.h"
#include "core/skeleton.h"
#include "datasets/sbu_format.h"

namespace reactgan {

std::string format_sbu_text(const Interaction& interaction, int first_frame) {
  const Motion& a = interaction.a;
  const Motion& b = interaction.b;
  if (a.joints != sbu::kJointCount || b.joints != sbu::kJointCount || a.frames != b.frames)
    throw std::invalid_argument("SBU text needs A and B with 15 joints and equal frame counts");
  std::string text;
  text.reserve(static_cast<size_t>(a.frames) * 1100);
  char buffer[64];
  for (int f = 0; f < a.frames; ++f) {
    text += std::to_string(first_frame + f);
    for (const Motion* motion : {&a, &b}) {
      for (int j = 0; j < sbu::kJointCount; ++j) {
        const Eigen::Vector3f v = sbu_format::from_metres(motion->at(f, j));
        // 8 significant digits keep positions to well under a micrometre.
        std::snprintf(buffer, sizeof buffer, ",%.8g,%.8g,%.8g", v.x(), v.y(), v.z());
        text += buffer;
      }
    }
    text += '\n';
  }
  return text;
}

void write_sbu_file(const std::string& path, const Interaction& interaction, int first_frame) {
  write_file_atomically(path, format_sbu_text(interaction, first_frame));
}

}  // namespace reactgan

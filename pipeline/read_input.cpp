#include "pipeline/read_input.h"

#include <optional>

#include "core/file_names.h"
#include "core/regular_file.h"
#include "datasets/motion_io.h"
#include "exporters/bvh.h"
#include "pipeline/internal/bvh_motion.h"
#include "pipeline/internal/named_motion.h"

namespace reactgan::pipeline {

Interaction read_any_input(const std::string& path, float fps) {
  require_regular_file(path);
  const std::string ext = lowercase_extension(path);
  Interaction interaction;
  interaction.source_path = path;
  if (ext == ".bvh")
    interaction.a = sbu_motion_from_bvh(read_bvh(path), path);
  else if (std::optional<Motion> named =
               ext == ".json" ? read_named_motion(path, fps) : std::nullopt)
    interaction.a = std::move(*named);
  else
    return read_interaction_input(path, fps);
  return interaction;
}

}  // namespace reactgan::pipeline

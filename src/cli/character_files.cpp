#include "cli/character_files.h"

#include <filesystem>

#include "bvh.h"
#include "bvh_motion.h"
#include "core/error.h"
#include "datasets/motion_io.h"
#include "gltf_writer.h"
#include "retarget/humanoid_fit.h"

namespace reactgan::cli {

std::vector<WrittenCharacter> write_bvh_pair(const Interaction& interaction,
                                             const std::string& out) {
  namespace fs = std::filesystem;
  const fs::path base(out);
  const fs::path stem = base.parent_path() / base.stem();
  std::vector<WrittenCharacter> written;
  for (const auto& [motion, name] : {std::pair{&interaction.a, "A"}, {&interaction.b, "B"}}) {
    if (motion->empty()) continue;
    const IkResult fit = fit_humanoid(*motion);
    const std::string path = stem.string() + "_" + name + ".bvh";
    write_bvh(path, fit.rig, fit.animation);
    written.push_back({path, name, fit.mean_error_m, fit.max_error_m});
  }
  return written;
}

std::vector<WrittenCharacter> write_gltf_file(const Interaction& interaction,
                                              const std::string& out) {
  std::vector<GltfCharacter> characters;
  std::vector<WrittenCharacter> written;
  for (const auto& [motion, name, color] :
       {std::tuple{&interaction.a, "A", kColorA}, std::tuple{&interaction.b, "B", kColorB}}) {
    if (motion->empty()) continue;
    const IkResult fit = fit_humanoid(*motion);
    characters.push_back({name, fit.rig, fit.animation, color});
    written.push_back({out, name, fit.mean_error_m, fit.max_error_m});
  }
  write_gltf(out, characters, std::filesystem::path(out).extension() != ".gltf");
  return written;
}

bool is_character_format(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  return ext == ".bvh" || ext == ".glb" || ext == ".gltf";
}

std::vector<WrittenCharacter> write_character_files(const Interaction& interaction,
                                                    const std::string& out) {
  const std::string ext = std::filesystem::path(out).extension().string();
  if (ext == ".bvh") return write_bvh_pair(interaction, out);
  if (ext == ".glb" || ext == ".gltf") return write_gltf_file(interaction, out);
  throw InputError(out + ": unknown format '" + ext + "'; use .glb, .gltf or .bvh");
}

Interaction read_any_input(const std::string& path, float fps) {
  if (std::filesystem::path(path).extension() != ".bvh") return read_interaction_input(path, fps);
  Interaction interaction;
  interaction.a = sbu_motion_from_bvh(read_bvh(path), path);
  interaction.source_path = path;
  return interaction;
}

}  // namespace reactgan::cli

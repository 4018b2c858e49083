#include "pipeline/character_files.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include "core/error.h"
#include "exporters/bvh.h"
#include "exporters/exr.h"
#include "exporters/gltf_writer.h"
#include "retarget/contact_solver.h"
#include "retarget/humanoid_fit.h"
#include "retarget/rig_retarget.h"

namespace reactgan::pipeline {

namespace {

// The rig's joint positions per frame (FK), in rig order: what a joint texture stores.
Motion rig_positions(const IkResult& fit) {
  Motion out(fit.animation.frames, fit.rig.joint_count(), fit.animation.fps);
  for (int f = 0; f < fit.animation.frames; ++f) {
    const std::vector<Eigen::Vector3f> positions = forward_kinematics(fit.rig, fit.animation, f);
    for (int j = 0; j < fit.rig.joint_count(); ++j) out.at(f, j) = positions[j];
  }
  return out;
}

// One file per character: stem_A.ext, stem_B.ext.
template <typename WriteOne>
std::vector<WrittenCharacter> write_per_character(const Interaction& interaction,
                                                  const std::string& out,
                                                  const ExportOptions& options,
                                                  WriteOne write_one) {
  namespace fs = std::filesystem;
  const fs::path base(out);
  const fs::path stem = base.parent_path() / base.stem();
  auto path_of = [&](const char* name) {
    return stem.string() + "_" + name + base.extension().string();
  };
  for (const char* name : {"A", "B"}) require_not_source(interaction, path_of(name));
  std::vector<WrittenCharacter> written;
  for (const auto& [motion, name] : {std::pair{&interaction.a, "A"}, {&interaction.b, "B"}}) {
    if (motion->empty()) continue;
    const IkResult fit = fit_character(*motion, options, name);
    const std::string path = path_of(name);
    write_one(path, fit);
    written.push_back({path, name, fit.mean_error_m, fit.max_error_m});
  }
  return written;
}

}  // namespace

void require_not_source(const Interaction& interaction, const std::string& path) {
  std::error_code error;
  if (!interaction.source_path.empty() &&
      std::filesystem::equivalent(interaction.source_path, path, error))
    throw InputError(path +
                     ": is the file the motion was read from, which writing would "
                     "destroy; choose another output name");
}

void load_export_rig(ExportOptions& options) {
  if (options.rig_path.empty()) {
    if (!options.map_path.empty()) throw InputError("--map needs --rig (the rig it maps)");
    return;
  }
  const JointMapOverride map =
      options.map_path.empty() ? JointMapOverride{} : read_joint_map(options.map_path);
  options.rig = std::make_shared<const UserRig>(load_user_rig(options.rig_path, map));
}

void require_finite_motion(const Motion& motion, const std::string& what) {
  for (size_t i = 0; i < motion.positions.size(); ++i)
    if (!std::isfinite(motion.positions[i]))
      throw InputError(what + ": frame " + std::to_string(i / (3 * std::max(motion.joints, 1))) +
                       " is not finite; nothing was written");
}

IkResult fit_character(const Motion& motion, const ExportOptions& options,
                       const std::string& character) {
  require_finite_motion(motion, character);
  IkOptions ik = options.ik;
  ik.body_from_first_frame = options.generated_b && character == "B";
  IkResult fit = options.rig ? retarget_to_rig(motion, *options.rig, ik) : fit_humanoid(motion, ik);
  // Every number written comes from here: none may be NaN or infinite (a broken rig or
  // model would otherwise reach the files as "OFFSET nan nan nan").
  bool finite = std::isfinite(fit.mean_error_m);
  for (const Eigen::Vector3f& offset : fit.rig.offsets) finite = finite && offset.allFinite();
  for (const Eigen::Vector3f& root : fit.animation.root_translation)
    finite = finite && root.allFinite();
  for (const auto& frame : fit.animation.rotations)
    for (const Eigen::Quaternionf& q : frame) finite = finite && q.coeffs().allFinite();
  if (!finite)
    throw InputError(character + ": the IK fit onto " +
                     (options.rig ? options.rig->source : std::string("reactgan's humanoid")) +
                     " is not finite (the rig's transforms are broken); nothing was written");
  return fit;
}

std::vector<WrittenCharacter> write_bvh_pair(const Interaction& interaction, const std::string& out,
                                             const ExportOptions& options) {
  return write_per_character(interaction, out, options,
                             [](const std::string& path, const IkResult& fit) {
                               write_bvh(path, fit.rig, fit.animation);
                             });
}

std::vector<WrittenCharacter> write_exr_pair(const Interaction& interaction, const std::string& out,
                                             const ExportOptions& options) {
  return write_per_character(
      interaction, out, options, [](const std::string& path, const IkResult& fit) {
        write_joint_texture_exr(path, rig_positions(fit), fit.rig.joint_names);
      });
}

std::vector<WrittenCharacter> write_gltf_file(const Interaction& interaction,
                                              const std::string& out,
                                              const ExportOptions& options) {
  require_not_source(interaction, out);
  std::vector<GltfCharacter> characters;
  std::vector<WrittenCharacter> written;
  for (const auto& [motion, name, color] :
       {std::tuple{&interaction.a, "A", kColorA}, std::tuple{&interaction.b, "B", kColorB},
        std::tuple{options.ground_truth, "ground_truth", kColorTruth}}) {
    if (!motion || motion->empty()) continue;
    const IkResult fit = fit_character(*motion, options, name);
    characters.push_back({name, fit.rig, fit.animation, color});
    written.push_back({out, name, fit.mean_error_m, fit.max_error_m});
  }
  write_gltf(out, characters, lowercase_extension(out) != ".gltf");
  return written;
}

bool is_character_format(const std::string& path) {
  const std::string ext = lowercase_extension(path);
  return !ext.empty() && std::find(kCharacterFormats.begin(), kCharacterFormats.end(),
                                   ext.substr(1)) != kCharacterFormats.end();
}

int distinct_files(const std::vector<WrittenCharacter>& written) {
  std::vector<std::string> paths;
  for (const WrittenCharacter& file : written) paths.push_back(file.path);
  std::sort(paths.begin(), paths.end());
  return static_cast<int>(std::unique(paths.begin(), paths.end()) - paths.begin());
}

std::vector<std::string> parse_formats(const std::string& list,
                                       const std::vector<std::string>& known) {
  std::string names;
  for (const std::string& name : known) names += (names.empty() ? "" : ", ") + name;
  std::vector<std::string> formats;
  size_t begin = 0;
  while (begin <= list.size()) {
    const size_t end = std::min(list.find(',', begin), list.size());
    std::string format = lowercase_extension("x." + list.substr(begin, end - begin));
    format.erase(0, 1);
    if (!format.empty() && format[0] == '.') format.erase(0, 1);
    if (std::find(known.begin(), known.end(), format) == known.end())
      throw InputError("--formats: unknown format '" + list.substr(begin, end - begin) + "'; use " +
                       names);
    if (std::find(formats.begin(), formats.end(), format) == formats.end())
      formats.push_back(format);
    begin = end + 1;
  }
  return formats;
}

Interaction with_contacts(const Interaction& interaction, const ExportOptions& options) {
  if (!options.contacts || interaction.b.empty()) return interaction;
  Interaction out = interaction;
  ContactOptions contact;
  contact.hand_reach_m = options.contact_reach_m;
  contact.hand_approach_m = std::max(options.contact_approach_m, options.contact_reach_m);
  out.b = solve_contacts(interaction.a, interaction.b, contact);
  return out;
}

std::vector<WrittenCharacter> write_character_files(const Interaction& original,
                                                    const std::string& out,
                                                    const ExportOptions& options) {
  const Interaction interaction = with_contacts(original, options);
  const std::string ext = lowercase_extension(out);
  if (ext == ".bvh") return write_bvh_pair(interaction, out, options);
  if (ext == ".exr") return write_exr_pair(interaction, out, options);
  if (ext == ".glb" || ext == ".gltf") return write_gltf_file(interaction, out, options);
  throw InputError(out + ": unknown format '" + ext + "'; use .glb, .gltf, .bvh or .exr");
}

}  // namespace reactgan::pipeline

#pragma once
// Writes an interaction's characters as animators' files: fits each onto the humanoid rig
// by IK, then writes one BVH or EXR joint texture per character, or both characters (and
// optionally the ground truth) in one glTF file.
#include <memory>
#include <string>
#include <vector>

#include "core/file_names.h"
#include "core/interaction.h"
#include "retarget/humanoid_fit.h"
#include "retarget/rig_import.h"

namespace reactgan::pipeline {

struct WrittenCharacter {
  std::string path;
  std::string character;                     // "A", "B" or "ground_truth"
  double mean_error_m = 0, max_error_m = 0;  // IK fit against the input positions
};

struct ExportOptions {
  IkOptions ik;
  // The user's rig to retarget onto (--rig, --map); none: reactgan's humanoid.
  std::shared_ptr<const UserRig> rig;
  std::string rig_path, map_path;  // as given; load_export_rig reads them
  // --contacts: B's hands meet A's where they come within 10 cm, B's feet stay on the floor.
  bool contacts = false;
  float contact_reach_m = 0.25f;    // --contact-reach
  float contact_approach_m = 0.6f;  // --contact-approach
  // glTF only: B's recorded motion, drawn green beside the generated B (react --truth).
  const Motion* ground_truth = nullptr;
  // B is a reaction that starts exactly as B stood and keeps that body: its rig's
  // proportions come from its first frame (IkOptions::body_from_first_frame), so that the
  // character starts where it stood. react sets it; export and convert fit recorded motion.
  bool generated_b = false;
};
// Throws InputError when path is the file interaction was read from (its source_path):
// `react --input x.json --out x.json` must not destroy the input.
void require_not_source(const Interaction& interaction, const std::string& path);
// Reads rig_path (and map_path) into rig; none: reactgan's humanoid. Throws InputError.
void load_export_rig(ExportOptions& options);
// Throws InputError naming what when a position is NaN or infinite.
void require_finite_motion(const Motion& motion, const std::string& what);
// The character fitted onto the chosen rig; character: "A", "B" or "ground_truth". Throws
// InputError when the motion or the fit holds a NaN or an infinity.
IkResult fit_character(const Motion& motion, const ExportOptions& options,
                       const std::string& character = "A");

// out: "clip.bvh" writes clip_A.bvh and clip_B.bvh (B only when the interaction has one).
std::vector<WrittenCharacter> write_bvh_pair(const Interaction& interaction, const std::string& out,
                                             const ExportOptions& options = {});
// out: "clip.exr" writes clip_A.exr and clip_B.exr: joint textures of the fitted rig.
std::vector<WrittenCharacter> write_exr_pair(const Interaction& interaction, const std::string& out,
                                             const ExportOptions& options = {});
// out: .glb or .gltf: both characters in one file (A red, B blue, ground truth green).
// Returns one entry per character, all with the same path.
std::vector<WrittenCharacter> write_gltf_file(const Interaction& interaction,
                                              const std::string& out,
                                              const ExportOptions& options = {});
// B with --contacts applied (unchanged without it or without a B).
Interaction with_contacts(const Interaction& interaction, const ExportOptions& options);
// By extension: .bvh, .exr, .glb or .gltf, after with_contacts. Throws InputError for others.
std::vector<WrittenCharacter> write_character_files(const Interaction& interaction,
                                                    const std::string& out,
                                                    const ExportOptions& options = {});
bool is_character_format(const std::string& path);  // by extension, any case
// The files among written, each path once (a glTF holds both characters: one entry each).
int distinct_files(const std::vector<WrittenCharacter>& written);
// "glb,bvh" -> {"glb", "bvh"} (case-insensitive, a leading dot allowed); throws InputError
// naming one that is not in known.
inline const std::vector<std::string> kCharacterFormats = {"glb", "gltf", "bvh", "exr"};
std::vector<std::string> parse_formats(const std::string& list,
                                       const std::vector<std::string>& known = kCharacterFormats);
}  // namespace reactgan::pipeline

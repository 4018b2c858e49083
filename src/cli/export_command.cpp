// reactgan export: one interaction to animators' files.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <memory>

#include "core/error.h"
#include "datasets/motion_io.h"
#include "pipeline/character_files.h"
#include "pipeline/read_input.h"
#include "src/cli/commands.h"
#include "src/cli/export_options.h"

namespace reactgan::cli {

void add_export_command(CLI::App& app) {
  struct Options {
    std::string input, out;
    float fps = 15.0f;
    pipeline::ExportOptions exporting;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand("export",
                                         "Fit an interaction's characters onto a humanoid rig by "
                                         "IK and write them as glTF, BVH or EXR");
  command
      ->add_option("--input", options->input,
                   "the interaction: SBU skeleton_pos.txt, or .json with a (and b)")
      ->required();
  command
      ->add_option(
          "--out", options->out,
          "FILE.glb or FILE.gltf (both characters), FILE.bvh (writes FILE_A.bvh and FILE_B.bvh) "
          "or FILE.exr (joint textures FILE_A.exr and FILE_B.exr: width joints, height frames, "
          "RGB = xyz metres)")
      ->required();
  command->add_option("--fps", options->fps, "frame rate of inputs that do not state one")
      ->check(CLI::Range(0.1f, 10000.0f))
      ->capture_default_str();
  add_export_options(*command, options->exporting);
  command->callback([options] {
    pipeline::load_export_rig(options->exporting);
    if (!pipeline::is_character_format(options->out))
      throw InputError(options->out + ": export writes .glb, .gltf, .bvh or .exr");
    const Interaction interaction = pipeline::read_any_input(options->input, options->fps);
    for (const pipeline::WrittenCharacter& file :
         pipeline::write_character_files(interaction, options->out, options->exporting))
      std::printf("wrote %s: %s (IK error: mean %.1f mm, max %.1f mm)\n",
                  for_terminal(file.path).c_str(), file.character.c_str(), 1000 * file.mean_error_m,
                  1000 * file.max_error_m);
  });
}

}  // namespace reactgan::cli

// reactgan convert: a whole dataset to glTF, BVH and EXR files, on all cores.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>

#include "core/error.h"
#include "pipeline/batch_convert.h"
#include "src/cli/commands.h"
#include "src/cli/export_options.h"
#include "src/cli/progress.h"

namespace reactgan::cli {

void add_convert_command(CLI::App& app) {
  struct Options {
    pipeline::ConvertRequest request;
    std::string formats = "glb,bvh";
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "convert",
      "Convert a whole dataset (SBU layout, or a folder of .bvh/.json/.csv motions) to glTF, "
      "BVH and EXR files, mirroring its folders; bad files are reported and skipped");
  command->add_option("--data", options->request.data_dir, "the dataset folder")->required();
  command->add_option("--out", options->request.out_dir, "where to write the files")->required();
  command
      ->add_option("--formats", options->formats,
                   "comma-separated: glb, gltf, bvh (one file per character), exr (joint "
                   "textures, one per character)")
      ->capture_default_str();
  command->add_option("--jobs", options->request.jobs, "worker threads (0: one per core)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command->add_option("--fps", options->request.fps, "frame rate of inputs that do not state one")
      ->check(CLI::Range(0.1f, 10000.0f))
      ->capture_default_str();
  add_export_options(*command, options->request.exporting);
  command->callback([options] {
    pipeline::load_export_rig(options->request.exporting);
    pipeline::ConvertRequest& request = options->request;
    request.formats = pipeline::parse_formats(options->formats);
    std::unique_ptr<ProgressBar> bar;
    request.on_progress = [&bar](int done, int total) {
      if (!bar) bar = std::make_unique<ProgressBar>("converting", total);
      bar->update(done);
    };
    const pipeline::ConvertReport report = pipeline::convert_dataset(request);
    if (bar) bar->finish();
    std::printf("converted %d of %d sequences to %s: %d files in %s (%.1f s)\n", report.converted,
                report.inputs, options->formats.c_str(), report.files_written,
                request.out_dir.c_str(), report.seconds);
    if (report.failures.empty()) return;
    std::printf("%zu failed (skipped; the rest were converted):\n", report.failures.size());
    for (const pipeline::ConvertFailure& failure : report.failures)
      std::printf("  %s: %s\n", for_terminal(failure.input).c_str(),
                  for_terminal(failure.reason).c_str());
    throw InputError(std::to_string(report.failures.size()) + " of " +
                     std::to_string(report.inputs) +
                     " sequences could not be converted (listed above)");
  });
}

}  // namespace reactgan::cli

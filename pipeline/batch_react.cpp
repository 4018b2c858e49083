#include "pipeline/batch_react.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>

#include "core/error.h"
#include "model/runtime/runtime_generator.h"
#include "pipeline/internal/input_errors.h"

namespace reactgan::pipeline {

namespace {

// OUT/.../001 -> OUT/.../001.txt, 001.glb, ... (BVH and EXR add _A and _B themselves).
std::vector<std::string> output_paths(const std::filesystem::path& stem,
                                      const std::vector<std::string>& formats) {
  std::vector<std::string> outs;
  for (const std::string& format : formats) outs.push_back(stem.string() + "." + format);
  return outs;
}

}  // namespace

BatchReactReport react_batch(const runtime::RuntimeGenerator& model,
                             const BatchReactRequest& request) {
  const auto start = std::chrono::steady_clock::now();
  if (request.formats.empty()) throw InputError("--formats: name at least one format");
  if (request.inputs.empty()) throw InputError("--input: name at least one file or folder");
  const InputList list = list_inputs(request.inputs, request.out_dir, request.reacting.fps);
  ReactOptions reacting = request.reacting;
  load_start_pose(reacting);  // once, for every input
  std::atomic<int> placed_by_model{0};
  // Checked before any input is read: a model without a sampler refuses --samples.
  sample_runs(model.shape(), reacting, {});
  auto react = [&](const InputJob& job) {
    int files = 0;
    bool placed = false;
    const Interaction input =
        job.interaction ? *job.interaction : read_reaction_input(job.input, reacting);
    for (const SampleRun& run :
         sample_runs(model.shape(), reacting, output_paths(job.output_stem, request.formats))) {
      ReactedInput reacted;
      naming_input(job.input, [&] { reacted = react_to_interaction(model, input, run.options); });
      placed = reacted.placed_by_model;
      files += distinct_files(write_reaction(reacted, run.outs, run.options));
    }
    placed_by_model += placed;
    return files;
  };
  const BatchTally tally = run_jobs(list, request.jobs, react, request.on_progress);
  BatchReactReport report;
  report.inputs = tally.inputs;
  report.reacted = tally.succeeded;
  report.files_written = tally.files_written;
  report.placed_by_model = placed_by_model;
  report.failures = tally.failures;
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace reactgan::pipeline

#include "pipeline/batch_react.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <mutex>

#include "core/error.h"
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

// One job: the files it wrote, or the reason it failed.
struct JobResult {
  int files = 0;
  bool placed_by_model = false;
  std::string failure;
};

JobResult react_job(const runtime::RuntimeGenerator& model, const InputJob& job,
                    const BatchReactRequest& request) {
  JobResult result;
  try {
    ReactedInput reacted;
    if (job.interaction)
      naming_input(job.input, [&] {
        reacted = react_to_interaction(model, *job.interaction, request.reacting);
      });
    else
      reacted = react_to_file(model, job.input, request.reacting);
    std::filesystem::create_directories(job.output_stem.parent_path());
    // glTF holds both characters in one file (one entry each): count files, not entries.
    std::vector<std::string> paths;
    for (const WrittenCharacter& file :
         write_reaction(reacted, output_paths(job.output_stem, request.formats), request.reacting))
      paths.push_back(file.path);
    std::sort(paths.begin(), paths.end());
    result.files = static_cast<int>(std::unique(paths.begin(), paths.end()) - paths.begin());
    result.placed_by_model = reacted.placed_by_model;
  } catch (const std::exception& error) {
    result.failure = error.what();
  }
  return result;
}

}  // namespace

BatchReactReport react_batch(const runtime::RuntimeGenerator& model,
                             const BatchReactRequest& request) {
  const auto start = std::chrono::steady_clock::now();
  if (request.formats.empty()) throw InputError("--formats: name at least one format");
  if (request.inputs.empty()) throw InputError("--input: name at least one file or folder");
  const InputList list = list_inputs(request.inputs, request.out_dir, request.reacting.fps);
  BatchReactReport report;
  report.inputs = list.inputs;
  report.failures = list.failures;
  std::mutex mutex;  // guards report and progress
  int done = 0;
  for_each_job(list.jobs.size(), request.jobs, [&](size_t i) {
    const JobResult result = react_job(model, list.jobs[i], request);
    std::lock_guard<std::mutex> lock(mutex);
    report.files_written += result.files;
    report.placed_by_model += result.placed_by_model;
    if (result.failure.empty())
      ++report.reacted;
    else
      report.failures.push_back({list.jobs[i].input, result.failure});
    if (request.on_progress) request.on_progress(++done, static_cast<int>(list.jobs.size()));
  });
  std::sort(report.failures.begin(), report.failures.end(),
            [](const InputFailure& x, const InputFailure& y) { return x.input < y.input; });
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace reactgan::pipeline

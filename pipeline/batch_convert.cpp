#include "pipeline/batch_convert.h"

#include <algorithm>
#include <chrono>
#include <mutex>

#include "core/error.h"
#include "pipeline/input_list.h"

namespace reactgan::pipeline {

ConvertReport convert_dataset(const ConvertRequest& request) {
  const auto start = std::chrono::steady_clock::now();
  if (request.formats.empty()) throw InputError("--formats: name at least one format");
  const InputList list = list_folder_inputs(request.data_dir, request.out_dir, request.fps);
  ConvertReport report;
  report.inputs = list.inputs;
  report.failures = list.failures;
  std::mutex mutex;  // guards report and progress
  int done = 0;
  for_each_job(list.jobs.size(), request.jobs, [&](size_t i) {
    const InputJob& job = list.jobs[i];
    int written = 0;
    std::string failure;
    try {
      Interaction loaded;
      const Interaction& interaction =
          job.interaction ? *job.interaction : (loaded = read_any_input(job.input, request.fps));
      for (const std::string& format : request.formats) {
        const auto files = write_character_files(
            interaction, job.output_stem.string() + "." + format, request.exporting);
        // glTF holds both characters in one file; BVH and EXR write one per character.
        written += format == "glb" || format == "gltf" ? 1 : static_cast<int>(files.size());
      }
    } catch (const std::exception& error) {
      failure = error.what();
    }
    std::lock_guard<std::mutex> lock(mutex);
    report.files_written += written;
    if (failure.empty())
      ++report.converted;
    else
      report.failures.push_back({job.input, failure});
    ++done;
    if (request.on_progress) request.on_progress(done, static_cast<int>(list.jobs.size()));
  });
  std::sort(report.failures.begin(), report.failures.end(),
            [](const ConvertFailure& x, const ConvertFailure& y) { return x.input < y.input; });
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace reactgan::pipeline

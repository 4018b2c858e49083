#include "pipeline/batch_convert.h"

#include <chrono>

#include "core/error.h"
#include "pipeline/input_list.h"
#include "pipeline/read_input.h"

namespace reactgan::pipeline {

ConvertReport convert_dataset(const ConvertRequest& request) {
  const auto start = std::chrono::steady_clock::now();
  if (request.formats.empty()) throw InputError("--formats: name at least one format");
  const InputList list = list_folder_inputs(request.data_dir, request.out_dir, request.fps);
  auto convert = [&](const InputJob& job) {
    Interaction loaded;
    const Interaction& interaction =
        job.interaction ? *job.interaction : (loaded = read_any_input(job.input, request.fps));
    std::vector<WrittenCharacter> written;
    for (const std::string& format : request.formats)
      for (WrittenCharacter& file : write_character_files(
               interaction, job.output_stem.string() + "." + format, request.exporting))
        written.push_back(std::move(file));
    return distinct_files(written);
  };
  const BatchTally tally = run_jobs(list, request.jobs, convert, request.on_progress);
  ConvertReport report;
  report.inputs = tally.inputs;
  report.converted = tally.succeeded;
  report.files_written = tally.files_written;
  report.failures = tally.failures;
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace reactgan::pipeline

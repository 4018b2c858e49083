#include "cli/batch_convert.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <thread>

#include "core/error.h"
#include "datasets/sbu_format.h"
#include "datasets/sbu_reader.h"

namespace reactgan::cli {

namespace {
namespace fs = std::filesystem;

// A sequence to convert: either already read (SBU scan) or a file still to read.
struct Job {
  std::string input;     // for messages
  fs::path output_stem;  // OUT/... without extension
  const Interaction* interaction = nullptr;
};

bool is_sbu_layout(const fs::path& root) {
  int subject_a, subject_b;
  for (const auto& entry : fs::directory_iterator(root))
    if (entry.is_directory() &&
        sbu_format::parse_set_name(entry.path().filename().string(), subject_a, subject_b))
      return true;
  return false;
}

bool is_motion_file(const fs::path& path) {
  const std::string ext = path.extension().string();
  return ext == ".bvh" || ext == ".json" || ext == ".csv";
}

}  // namespace

std::vector<std::string> parse_formats(const std::string& list) {
  std::vector<std::string> formats;
  size_t begin = 0;
  while (begin <= list.size()) {
    const size_t end = std::min(list.find(',', begin), list.size());
    std::string format = list.substr(begin, end - begin);
    if (!format.empty() && format[0] == '.') format.erase(0, 1);
    if (format != "glb" && format != "gltf" && format != "bvh" && format != "exr")
      throw InputError("--formats: unknown format '" + format + "'; use glb, gltf, bvh, exr");
    if (std::find(formats.begin(), formats.end(), format) == formats.end())
      formats.push_back(format);
    begin = end + 1;
  }
  return formats;
}

ConvertReport convert_dataset(const ConvertRequest& request) {
  const auto start = std::chrono::steady_clock::now();
  const fs::path root(request.data_dir);
  if (!fs::is_directory(root)) throw InputError(request.data_dir + ": no such folder");
  if (request.formats.empty()) throw InputError("--formats: name at least one format");
  ConvertReport report;

  std::vector<Job> jobs;
  std::vector<Interaction> read_ahead;  // the SBU scan's interactions (jobs point into it)
  if (is_sbu_layout(root)) {
    DatasetScan scan = scan_sbu_dataset(request.data_dir, request.fps);
    for (const BadFile& bad : scan.bad_files) report.failures.push_back({bad.path, bad.reason});
    read_ahead = std::move(scan.interactions);
    for (const Interaction& interaction : read_ahead) {
      const fs::path folder = fs::path(interaction.source_path).parent_path();
      jobs.push_back({interaction.source_path,
                      fs::path(request.out_dir) / fs::relative(folder, root), &interaction});
    }
    report.inputs = static_cast<int>(read_ahead.size() + scan.bad_files.size());
  } else {
    for (const auto& entry : fs::recursive_directory_iterator(root))
      if (entry.is_regular_file() && is_motion_file(entry.path())) {
        const fs::path relative = fs::relative(entry.path(), root);
        jobs.push_back({entry.path().string(),
                        fs::path(request.out_dir) / relative.parent_path() / relative.stem(),
                        nullptr});
      }
    std::sort(jobs.begin(), jobs.end(),
              [](const Job& x, const Job& y) { return x.input < y.input; });
    report.inputs = static_cast<int>(jobs.size());
  }
  if (report.inputs == 0)
    throw InputError(request.data_dir +
                     ": no sequences found (expected the SBU layout sAAsBB/CC/NNN/ or .bvh, "
                     ".json, .csv files)");

  std::mutex mutex;  // guards report and progress
  std::atomic<size_t> next{0};
  int done = 0;
  auto work = [&] {
    for (size_t i = next++; i < jobs.size(); i = next++) {
      const Job& job = jobs[i];
      int written = 0;
      std::string failure;
      try {
        Interaction loaded;
        const Interaction* interaction = job.interaction;
        if (!interaction) {
          loaded = read_any_input(job.input, request.fps);
          interaction = &loaded;
        }
        for (const std::string& format : request.formats) {
          const auto files = write_character_files(
              *interaction, job.output_stem.string() + "." + format, request.exporting);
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
      if (request.on_progress) request.on_progress(done, static_cast<int>(jobs.size()));
    }
  };
  const int workers = std::max(
      1, request.jobs > 0 ? request.jobs : static_cast<int>(std::thread::hardware_concurrency()));
  std::vector<std::thread> threads;
  for (int w = 1; w < std::min<int>(workers, static_cast<int>(jobs.size())); ++w)
    threads.emplace_back(work);
  work();
  for (std::thread& thread : threads) thread.join();

  std::sort(report.failures.begin(), report.failures.end(),
            [](const ConvertFailure& x, const ConvertFailure& y) { return x.input < y.input; });
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace reactgan::cli

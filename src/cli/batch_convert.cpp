#include "cli/batch_convert.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <filesystem>
#include <map>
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

std::string lowercase(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

bool is_motion_file(const fs::path& path) {
  const std::string ext = lowercase_extension(path.string());
  return ext == ".bvh" || ext == ".json" || ext == ".csv";
}

// Whether any folder or file from below root down to path is a symbolic link: convert
// never follows one (it could lead out of --data).
bool through_symlink(const fs::path& root, const fs::path& path) {
  fs::path walked = root;
  std::error_code error;
  for (const fs::path& part : path.lexically_relative(root)) {
    walked /= part;
    if (fs::is_symlink(walked, error)) return true;
  }
  return false;
}

// Whether path lies inside folder, by their absolute, normalised spelling.
bool is_inside(const fs::path& path, const fs::path& folder) {
  const fs::path relative = fs::absolute(path).lexically_normal().lexically_relative(
      fs::absolute(folder).lexically_normal());
  return !relative.empty() && *relative.begin() != "..";
}

// Two inputs with one output stem (walk.bvh, walk.json) would overwrite each other: both
// become failures that name the other.
void drop_colliding_stems(std::vector<Job>& jobs, ConvertReport& report) {
  std::map<std::string, std::vector<size_t>> by_stem;
  for (size_t i = 0; i < jobs.size(); ++i)
    by_stem[lowercase(jobs[i].output_stem.string())].push_back(i);
  std::vector<char> drop(jobs.size(), 0);
  for (const auto& [stem, indices] : by_stem) {
    if (indices.size() < 2) continue;
    std::string names;
    for (size_t i : indices) names += (names.empty() ? "" : ", ") + jobs[i].input;
    for (size_t i : indices) {
      drop[i] = 1;
      report.failures.push_back({jobs[i].input, "would write the same files as another input (" +
                                                    names + "): rename one of them"});
    }
  }
  std::vector<Job> kept;
  for (size_t i = 0; i < jobs.size(); ++i)
    if (!drop[i]) kept.push_back(jobs[i]);
  jobs = std::move(kept);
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
  const fs::path out(request.out_dir);

  std::vector<Job> jobs;
  std::vector<Interaction> read_ahead;  // the SBU scan's interactions (jobs point into it)
  if (is_sbu_layout(root)) {
    DatasetScan scan = scan_sbu_dataset(request.data_dir, request.fps);
    for (const BadFile& bad : scan.bad_files) report.failures.push_back({bad.path, bad.reason});
    read_ahead = std::move(scan.interactions);
    for (const Interaction& interaction : read_ahead) {
      const fs::path source(interaction.source_path);
      if (is_inside(source, out)) continue;  // our own earlier outputs
      if (through_symlink(root, source)) {
        report.failures.push_back({interaction.source_path, "a symbolic link: not followed"});
        continue;
      }
      // Lexically: fs::relative would resolve symlinks and could point outside --out.
      jobs.push_back({interaction.source_path, out / source.parent_path().lexically_relative(root),
                      &interaction});
    }
    report.inputs = static_cast<int>(jobs.size() + scan.bad_files.size());
  } else {
    // Directory links are not followed by the iterator; file links are refused below.
    for (auto entry = fs::recursive_directory_iterator(root);
         entry != fs::recursive_directory_iterator(); ++entry) {
      if (entry->is_directory() && is_inside(entry->path(), out)) {
        entry.disable_recursion_pending();  // our own output folder inside --data
        continue;
      }
      if (!is_motion_file(entry->path())) continue;
      if (entry->is_symlink()) {
        report.failures.push_back({entry->path().string(), "a symbolic link: not followed"});
        continue;
      }
      if (!entry->is_regular_file()) continue;  // FIFOs, devices: never opened
      const fs::path relative = entry->path().lexically_relative(root);
      jobs.push_back(
          {entry->path().string(), out / relative.parent_path() / relative.stem(), nullptr});
    }
    std::sort(jobs.begin(), jobs.end(),
              [](const Job& x, const Job& y) { return x.input < y.input; });
    report.inputs = static_cast<int>(jobs.size() + report.failures.size());
  }
  drop_colliding_stems(jobs, report);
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

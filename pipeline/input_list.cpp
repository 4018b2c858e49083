#include "pipeline/input_list.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <map>
#include <mutex>
#include <thread>

#include "core/error.h"
#include "core/file_names.h"
#include "datasets/sbu_format.h"
#include "datasets/sbu_reader.h"

namespace reactgan::pipeline {

namespace {
namespace fs = std::filesystem;

constexpr const char* kSbuFileName = "skeleton_pos.txt";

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

bool is_sbu_file(const fs::path& path) {
  return lowercase(path.filename().string()) == kSbuFileName;
}

bool is_motion_file(const fs::path& path) {
  const std::string ext = lowercase_extension(path.string());
  return ext == ".bvh" || ext == ".json" || ext == ".csv" || is_sbu_file(path);
}

// OUT/relative/stem for a loose file; OUT/relative for SBU's folder/skeleton_pos.txt (the
// sequence is its folder, as in the SBU layout: OUT/s01s02/05/001).
fs::path output_stem(const fs::path& out, const fs::path& relative) {
  if (is_sbu_file(relative) && !relative.parent_path().empty()) return out / relative.parent_path();
  return out / relative.parent_path() / relative.stem();
}

// Whether any folder or file from below root down to path is a symbolic link: batch
// commands never follow one (it could lead out of the folder named).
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

void list_sbu_layout(const fs::path& root, const fs::path& out, float fps, InputList& list) {
  DatasetScan scan = scan_sbu_dataset(root.string(), fps);
  for (const BadFile& bad : scan.bad_files) list.failures.push_back({bad.path, bad.reason});
  int found = static_cast<int>(scan.bad_files.size());
  for (Interaction& interaction : scan.interactions) {
    const fs::path source(interaction.source_path);
    if (is_inside(source, out)) continue;  // our own earlier outputs
    ++found;
    if (through_symlink(root, source)) {
      list.failures.push_back({interaction.source_path, "a symbolic link: not followed"});
      continue;
    }
    // Lexically: fs::relative would resolve symlinks and could point outside OUT.
    const fs::path stem = out / source.parent_path().lexically_relative(root);
    list.jobs.push_back({interaction.source_path, stem,
                         std::make_shared<const Interaction>(std::move(interaction))});
  }
  list.inputs += found;
}

void list_loose_files(const fs::path& root, const fs::path& out, InputList& list) {
  std::vector<InputJob> found;
  // Directory links are not followed by the iterator; file links are refused below.
  for (auto entry = fs::recursive_directory_iterator(root);
       entry != fs::recursive_directory_iterator(); ++entry) {
    if (entry->is_directory() && is_inside(entry->path(), out)) {
      entry.disable_recursion_pending();  // our own output folder inside the input
      continue;
    }
    if (!is_motion_file(entry->path())) continue;
    ++list.inputs;
    if (entry->is_symlink()) {
      list.failures.push_back({entry->path().string(), "a symbolic link: not followed"});
      continue;
    }
    if (!entry->is_regular_file()) {  // FIFOs, devices: never opened
      --list.inputs;
      continue;
    }
    found.push_back({entry->path().string(),
                     output_stem(out, entry->path().lexically_relative(root)), nullptr});
  }
  std::sort(found.begin(), found.end(),
            [](const InputJob& x, const InputJob& y) { return x.input < y.input; });
  list.jobs.insert(list.jobs.end(), found.begin(), found.end());
}

void add_folder(const fs::path& root, const fs::path& out, float fps, InputList& list) {
  if (!fs::is_directory(root)) throw InputError(root.string() + ": no such folder");
  const int before = list.inputs;
  if (is_sbu_layout(root))
    list_sbu_layout(root, out, fps, list);
  else
    list_loose_files(root, out, list);
  if (list.inputs == before)
    throw InputError(root.string() +
                     ": no sequences found (expected the SBU layout sAAsBB/CC/NNN/ or .bvh, "
                     ".json, .csv, skeleton_pos.txt files)");
}

void add_file(const fs::path& file, const fs::path& out, InputList& list) {
  ++list.inputs;
  std::error_code error;
  if (fs::is_symlink(file, error)) {
    list.failures.push_back({file.string(), "a symbolic link: not followed"});
    return;
  }
  if (!fs::is_regular_file(file, error)) {
    list.failures.push_back({file.string(), "no such file"});
    return;
  }
  // A lone skeleton_pos.txt is named after its sequence folder (001.txt).
  const fs::path name = is_sbu_file(file) && file.has_parent_path()
                            ? file.parent_path().filename() / file.filename()
                            : file.filename();
  list.jobs.push_back({file.string(), output_stem(out, name), nullptr});
}

// Two inputs with one output stem (walk.bvh, walk.json) would overwrite each other: both
// become failures that name the other.
void drop_colliding_stems(InputList& list) {
  std::map<std::string, std::vector<size_t>> by_stem;
  for (size_t i = 0; i < list.jobs.size(); ++i)
    by_stem[lowercase(list.jobs[i].output_stem.lexically_normal().string())].push_back(i);
  std::vector<char> drop(list.jobs.size(), 0);
  for (const auto& [stem, indices] : by_stem) {
    if (indices.size() < 2) continue;
    std::string names;
    for (size_t i : indices) names += (names.empty() ? "" : ", ") + list.jobs[i].input;
    for (size_t i : indices) {
      drop[i] = 1;
      list.failures.push_back({list.jobs[i].input, "would write the same files as another input (" +
                                                       names + "): rename one of them"});
    }
  }
  std::vector<InputJob> kept;
  for (size_t i = 0; i < list.jobs.size(); ++i)
    if (!drop[i]) kept.push_back(std::move(list.jobs[i]));
  list.jobs = std::move(kept);
}

void sort_failures(std::vector<InputFailure>& failures) {
  std::sort(failures.begin(), failures.end(),
            [](const InputFailure& x, const InputFailure& y) { return x.input < y.input; });
}

void finish(InputList& list) {
  drop_colliding_stems(list);
  sort_failures(list.failures);
}

}  // namespace

InputList list_folder_inputs(const std::string& folder, const std::string& out_dir, float fps) {
  InputList list;
  add_folder(folder, out_dir, fps, list);
  finish(list);
  return list;
}

InputList list_inputs(const std::vector<std::string>& paths, const std::string& out_dir,
                      float fps) {
  InputList list;
  for (const std::string& path : paths) {
    std::error_code error;
    if (fs::is_directory(path, error))
      add_folder(path, out_dir, fps, list);
    else
      add_file(path, out_dir, list);
  }
  finish(list);
  return list;
}

void for_each_job(size_t count, int jobs, const std::function<void(size_t)>& work) {
  std::atomic<size_t> next{0};
  auto worker = [&] {
    for (size_t i = next++; i < count; i = next++) work(i);
  };
  const int workers =
      std::max(1, jobs > 0 ? jobs : static_cast<int>(std::thread::hardware_concurrency()));
  std::vector<std::thread> threads;
  for (int w = 1; w < std::min<int>(workers, static_cast<int>(count)); ++w)
    threads.emplace_back(worker);
  worker();
  for (std::thread& thread : threads) thread.join();
}

BatchTally run_jobs(const InputList& list, int jobs,
                    const std::function<int(const InputJob&)>& work,
                    const std::function<void(int done, int total)>& on_progress) {
  BatchTally tally;
  tally.inputs = list.inputs;
  tally.failures = list.failures;
  std::mutex mutex;  // guards tally and progress
  int done = 0;
  for_each_job(list.jobs.size(), jobs, [&](size_t i) {
    int files = 0;
    std::string failure;
    try {
      files = work(list.jobs[i]);
    } catch (const std::exception& error) {
      failure = error.what();
    }
    std::lock_guard<std::mutex> lock(mutex);
    tally.files_written += files;
    if (failure.empty())
      ++tally.succeeded;
    else
      tally.failures.push_back({list.jobs[i].input, failure});
    if (on_progress) on_progress(++done, static_cast<int>(list.jobs.size()));
  });
  sort_failures(tally.failures);
  return tally;
}

}  // namespace reactgan::pipeline

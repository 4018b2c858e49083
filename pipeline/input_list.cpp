#include "pipeline/input_list.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <map>
#include <mutex>
#include <system_error>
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
  std::error_code error;
  for (fs::directory_iterator entry(root, error); !error && entry != fs::directory_iterator();
       entry.increment(error)) {
    std::error_code status;
    if (entry->is_directory(status) &&
        sbu_format::parse_set_name(entry->path().filename().string(), subject_a, subject_b))
      return true;
  }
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

// The motion files under folder, depth first. A folder that cannot be opened (no
// permission, a link loop) is a failure naming it, and the walk goes on; links are never
// followed (a file link is listed as a failure). skip_sets: leave folder's sNNsNN set
// folders out (an SBU layout's sets, read by list_sbu_layout).
void walk_motion_files(const fs::path& folder, const fs::path& out, std::vector<fs::path>& files,
                       InputList& list, bool skip_sets = false) {
  int subject_a, subject_b;
  std::error_code error;
  fs::directory_iterator entry(folder, error);
  for (; !error && entry != fs::directory_iterator(); entry.increment(error)) {
    std::error_code status;
    const fs::path& path = entry->path();
    if (entry->is_symlink(status)) {
      if (is_motion_file(path)) {
        ++list.inputs;
        list.failures.push_back({path.string(), "a symbolic link: not followed"});
      }
    } else if (entry->is_directory(status)) {
      const bool set =
          skip_sets && sbu_format::parse_set_name(path.filename().string(), subject_a, subject_b);
      if (!set && !is_inside(path, out)) walk_motion_files(path, out, files, list);
    } else if (is_motion_file(path) && entry->is_regular_file(status)) {  // no FIFOs, devices
      ++list.inputs;
      files.push_back(path);
    }
  }
  if (error)
    list.failures.push_back({folder.string(), "cannot list this folder (" + error.message() +
                                                  "): its motions were skipped"});
}

// Every motion under root (beside_sets: only those outside its SBU sets, which are inputs
// too, not ignored without a word).
void list_loose_files(const fs::path& root, const fs::path& out, InputList& list,
                      bool beside_sets = false) {
  std::vector<fs::path> files;
  walk_motion_files(root, out, files, list, beside_sets);
  std::sort(files.begin(), files.end());
  for (const fs::path& file : files)
    list.jobs.push_back({file.string(), output_stem(out, file.lexically_relative(root)), nullptr});
}

void add_folder(const fs::path& root, const fs::path& out, float fps, InputList& list) {
  if (!fs::is_directory(root)) throw InputError(root.string() + ": no such folder");
  const int before = list.inputs;
  if (is_sbu_layout(root)) {
    list_sbu_layout(root, out, fps, list);
    list_loose_files(root, out, list, true);
  } else {
    list_loose_files(root, out, list);
  }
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

// The same folder, as both resolve (links, "..", a trailing slash).
bool same_folder(const fs::path& a, const fs::path& b) {
  std::error_code error;
  return fs::weakly_canonical(a, error) == fs::weakly_canonical(b, error);
}

// --out must not be an input folder, or the folder of an input file: the outputs would land
// among the inputs (a convert of clip.bvh replaces the clip_A.bvh beside it, a .txt its own
// input) and the next run would read them as inputs. (--out inside an input folder is
// fine: listing skips it.)
void require_out_apart(const std::vector<std::string>& inputs, const std::string& out_dir) {
  for (const std::string& input : inputs) {
    std::error_code error;
    const bool folder = fs::is_directory(input, error);
    const fs::path input_folder = folder ? fs::path(input) : fs::path(input).parent_path();
    if (same_folder(input_folder.empty() ? fs::path(".") : input_folder, out_dir))
      throw InputError("--out " + out_dir + ": is " +
                       (folder ? "the input folder " : "the folder of the input ") + input +
                       "; the outputs would replace or mix with the inputs, so write them to "
                       "a folder of their own (a subfolder is fine)");
  }
}

// The output folder of stem, from out_dir down, holds no symbolic link.
void require_no_links(const fs::path& out_dir, const fs::path& stem) {
  fs::path folder = out_dir;
  const fs::path relative = stem.parent_path().lexically_relative(out_dir);
  for (const fs::path& part : relative) {
    if (part == "." || part.empty()) continue;
    folder /= part;
    std::error_code error;
    if (fs::is_symlink(folder, error))
      throw InputError(folder.string() +
                       ": is a symbolic link inside --out; reactgan writes "
                       "only into real folders there (remove the link or choose another --out)");
  }
}

}  // namespace

InputList list_folder_inputs(const std::string& folder, const std::string& out_dir, float fps) {
  require_out_apart({folder}, out_dir);
  InputList list;
  list.out_dir = out_dir;
  add_folder(folder, out_dir, fps, list);
  finish(list);
  return list;
}

InputList list_inputs(const std::vector<std::string>& paths, const std::string& out_dir,
                      float fps) {
  require_out_apart(paths, out_dir);
  InputList list;
  list.out_dir = out_dir;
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
  for (int w = 1; w < std::min<int>(workers, static_cast<int>(count)); ++w) {
    // Under an address-space or thread limit (--jobs 600 in 4 GB) creation fails: the
    // workers started so far (at least this thread) do all the work instead.
    try {
      threads.emplace_back(worker);
    } catch (const std::system_error&) {
      break;
    }
  }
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
      require_no_links(list.out_dir, list.jobs[i].output_stem);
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

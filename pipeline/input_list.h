#pragma once
// What a batch command (convert, batch react) works through: every motion under the
// folders and files the user named, each with the output stem its files are written to,
// mirroring the input's folders (OUT/s01s02/05/001). Never follows a symbolic link, never
// lists an output outside OUT, and refuses two inputs that would write the same files.
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/interaction.h"

namespace reactgan::pipeline {

struct InputFailure {
  std::string input, reason;
};

struct InputJob {
  std::string input;                               // the file, for messages
  std::filesystem::path output_stem;               // OUT/... without extension
  std::shared_ptr<const Interaction> interaction;  // already read (SBU scans), or null
};

struct InputList {
  std::vector<InputJob> jobs;
  std::vector<InputFailure> failures;  // found but unusable: bad files, links, collisions
  int inputs = 0;                      // sequences found, good and bad
  std::filesystem::path out_dir;       // where the jobs write (run_jobs checks each path)
};

// Both throw InputError, before anything is read or written, when --out is an input folder
// or the folder of an input file: the outputs would replace the inputs or mix with them.

// One folder: an SBU-layout dataset (sAAsBB/CC/NNN/skeleton_pos.txt, read and checked
// ahead), or any folder of .bvh / .json / .csv motions and skeleton_pos.txt files.
// Throws InputError for a missing folder or one with no sequences.
InputList list_folder_inputs(const std::string& folder, const std::string& out_dir, float fps);

// Several files and folders: folders as list_folder_inputs, files as OUT/STEM.
InputList list_inputs(const std::vector<std::string>& paths, const std::string& out_dir, float fps);

// Runs work(job index) for every job on `jobs` threads (0: one per core); work must be
// safe to call from several threads at once.
void for_each_job(size_t count, int jobs, const std::function<void(size_t)>& work);

// What a batch command did with its list: the list's inputs and failures, plus one per job
// that threw (its message), and the files the others wrote.
struct BatchTally {
  int inputs = 0;     // sequences found, good and bad
  int succeeded = 0;  // jobs that did their whole work
  int files_written = 0;
  std::vector<InputFailure> failures;  // sorted by input path
};
// Runs work on every job of list on `jobs` threads; work returns the files it wrote and
// throws for an input it cannot do. A job whose output folder under list.out_dir is (or
// passes through) a symbolic link fails without running: nothing is written through a link
// inside --out. on_progress(done, total) is called serialised.
BatchTally run_jobs(const InputList& list, int jobs,
                    const std::function<int(const InputJob&)>& work,
                    const std::function<void(int done, int total)>& on_progress);

}  // namespace reactgan::pipeline

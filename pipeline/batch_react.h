#pragma once
// Batch react: B's reaction to every motion under the folders and files named, on all
// cores, written under OUT mirroring the inputs' folders as convert does
// (OUT/s01s02/05/001.txt, OUT/walks/walk.glb). One model load and one process for a whole
// dataset. A bad input is recorded and skipped; the rest are still reacted to.
#include <functional>
#include <string>
#include <vector>

#include "pipeline/input_list.h"
#include "pipeline/reaction_files.h"

namespace reactgan::pipeline {

struct BatchReactRequest {
  std::vector<std::string> inputs;  // files and folders
  std::string out_dir;
  std::vector<std::string> formats = {"txt"};  // of kReactionFormats
  int jobs = 0;                                // worker threads; 0: one per core
  ReactOptions reacting;
  std::function<void(int done, int total)> on_progress;  // called from the workers, serialised
};

struct BatchReactReport {
  int inputs = 0;   // sequences found, good and bad
  int reacted = 0;  // sequences with every requested file written
  int files_written = 0;
  int placed_by_model = 0;  // reacted with no start state for B (see ReactedInput)
  double seconds = 0;
  std::vector<InputFailure> failures;  // sorted by input path
};

// Throws InputError when nothing can be listed (a missing folder, one with no motions) or a
// format is unknown; errors in single inputs are failures in the report.
BatchReactReport react_batch(const runtime::RuntimeGenerator& model,
                             const BatchReactRequest& request);

}  // namespace reactgan::pipeline

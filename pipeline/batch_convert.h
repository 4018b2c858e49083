#pragma once
// Converts a whole dataset to animators' files on all cores: an SBU-layout folder, or any
// folder of .bvh / .json / .csv motions (pipeline/input_list.h). Output mirrors the input's
// folders: OUT/s01s02/01/001.glb, OUT/s01s02/01/001_A.bvh, ... A bad input or a failed write is
// recorded and skipped; the rest are still converted.
#include <functional>
#include <string>
#include <vector>

#include "pipeline/character_files.h"
#include "pipeline/input_list.h"

namespace reactgan::pipeline {

struct ConvertRequest {
  std::string data_dir, out_dir;
  std::vector<std::string> formats = {"glb", "bvh"};  // of glb, gltf, bvh, exr
  int jobs = 0;                                       // worker threads; 0: one per core
  float fps = 15.0f;                                  // for inputs that do not state one
  ExportOptions exporting;
  std::function<void(int done, int total)> on_progress;  // called from the workers, serialised
};

using ConvertFailure = InputFailure;

struct ConvertReport {
  int inputs = 0;     // sequences found, good and bad
  int converted = 0;  // sequences with every requested file written
  int files_written = 0;
  double seconds = 0;
  std::vector<ConvertFailure> failures;  // sorted by input path
};

// Throws InputError for a missing or empty data folder or an unknown format.
ConvertReport convert_dataset(const ConvertRequest& request);

}  // namespace reactgan::pipeline

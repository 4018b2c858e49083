#pragma once
// Reads SBU skeleton_pos.txt files and whole SBU-layout datasets.
#include <string>
#include <vector>

#include "core/interaction.h"

namespace reactgan {

// One skeleton_pos.txt. Set, class and sequence come from the path when it follows the
// SBU layout (.../sAAsBB/CC/NNN/skeleton_pos.txt) and stay empty/0 otherwise.
// Throws InputError naming the file and line for any malformed content.
Interaction read_sbu_file(const std::string& path, float fps);

struct BadFile {
  std::string path;
  std::string reason;  // already names the line where there is one
};

struct DatasetScan {
  std::string root;
  std::vector<Interaction> interactions;  // sorted by set, class, sequence
  std::vector<BadFile> bad_files;
};

// Every sequence under root. A bad file is reported and skipped; a missing root, or one
// without any set folder, throws InputError.
DatasetScan scan_sbu_dataset(const std::string& root, float fps);

}  // namespace reactgan

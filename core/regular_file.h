#pragma once
// Readers open only regular files: a FIFO given as an input (or as --start, the weights or a
// map) blocks the read forever, and a device or folder gives nonsense or an obscure error.
#include <filesystem>
#include <string>

#include "core/error.h"

namespace reactgan {

// Throws InputError naming path when it exists and is not a regular file (a missing file is
// left to the reader, whose error says what it wanted).
inline void require_regular_file(const std::string& path) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (error || !std::filesystem::exists(status) || std::filesystem::is_regular_file(status)) return;
  throw InputError(at_place(path, 0,
                            "not a regular file (a FIFO, device or folder cannot be read as "
                            "motion, weights or a map)"));
}

}  // namespace reactgan

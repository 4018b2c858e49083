#pragma once
// What every fuzz target shares: the readers take paths, so each input goes to a file of
// this process's own (in $TMPDIR), and only InputError, the documented answer to a bad
// file, is an acceptable outcome; any other exception or a sanitizer report is a bug.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/error.h"

namespace reactgan::fuzz {

inline std::string input_file(const uint8_t* data, size_t size, const char* extension) {
  const char* tmp = std::getenv("TMPDIR");
  const std::string path = std::string(tmp && *tmp ? tmp : "/tmp") + "/reactgan-fuzz-" +
                           std::to_string(::getpid()) + extension;
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) std::abort();
  std::fwrite(data, 1, size, file);
  std::fclose(file);
  return path;
}

template <typename Parse>
void expect_clean(Parse parse) {
  try {
    parse();
  } catch (const InputError&) {
    // a clear error naming the file: what a bad input must give
  }
}

}  // namespace reactgan::fuzz

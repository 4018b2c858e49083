#include "core/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>

#include <unistd.h>

#include "core/error.h"

namespace fs = std::filesystem;

namespace reactgan {

void write_file_atomically(const std::string& path, std::string_view bytes) {
  const fs::path target(path);
  std::error_code error;
  if (target.has_parent_path()) {
    fs::create_directories(target.parent_path(), error);
    if (error) throw InputError(at_place(path, 0, "cannot create folder: " + error.message()));
  }
  // A unique temporary name, so that parallel writers of different targets never collide.
  std::random_device entropy;
  const fs::path temporary = target.string() + ".tmp" + std::to_string(entropy() % 1000000000u);
  std::FILE* file = std::fopen(temporary.c_str(), "wb");
  if (!file)
    throw InputError(at_place(path, 0, std::string("cannot write: ") + std::strerror(errno)));
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size();
  // On disk before the rename: a crash must leave the old file or the new one, never an
  // empty one.
  const bool synced = std::fflush(file) == 0 && ::fsync(::fileno(file)) == 0;
  const bool closed = std::fclose(file) == 0;
  if (!written || !synced || !closed) {
    fs::remove(temporary, error);
    throw InputError(at_place(path, 0, "write failed (disk full?)"));
  }
  fs::rename(temporary, target, error);
  if (error) {
    fs::remove(temporary, error);
    throw InputError(at_place(path, 0, "cannot replace the file: " + error.message()));
  }
}

}  // namespace reactgan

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

namespace {
// A write killed with SIGKILL leaves its temporary (FILE.tmpNNN) behind; the next write of
// the same file clears them.
void remove_stale_temporaries(const fs::path& target) {
  const std::string prefix = target.filename().string() + ".tmp";
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code error;
  for (fs::directory_iterator entry(folder, error), end; !error && entry != end;
       entry.increment(error)) {
    const std::string name = entry->path().filename().string();
    if (name.size() > prefix.size() && name.compare(0, prefix.size(), prefix) == 0 &&
        name.find_first_not_of("0123456789", prefix.size()) == std::string::npos)
      fs::remove(entry->path(), error);
  }
}
}  // namespace

void write_file_atomically(const std::string& path, std::string_view bytes) {
  const fs::path target(path);
  std::error_code error;
  if (target.has_parent_path()) {
    fs::create_directories(target.parent_path(), error);
    if (error) throw InputError(at_place(path, 0, "cannot create folder: " + error.message()));
  }
  remove_stale_temporaries(target);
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

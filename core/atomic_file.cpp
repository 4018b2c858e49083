#include "core/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>

#include <sys/stat.h>
#include <unistd.h>

#include "core/error.h"

namespace fs = std::filesystem;

namespace reactgan {

namespace {

// Temporaries are named FILE.reactgan-tmpNNN: a name no user file has by chance (a user's
// walk.txt.tmp42 is theirs, and stays).
constexpr const char* kTemporaryMark = ".reactgan-tmp";

// A write killed with SIGKILL leaves its temporary behind; the next write of the same file
// clears them.
void remove_stale_temporaries(const fs::path& target) {
  const std::string prefix = target.filename().string() + kTemporaryMark;
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code error;
  for (fs::directory_iterator entry(folder, error), end; !error && entry != end;
       entry.increment(error)) {
    const std::string name = entry->path().filename().string();
    if (name.size() > prefix.size() && name.compare(0, prefix.size(), prefix) == 0 &&
        name.find_first_not_of("0123456789", prefix.size()) == std::string::npos &&
        entry->is_regular_file(error))
      fs::remove(entry->path(), error);
  }
}

// Only a regular file (or nothing) may be replaced: renaming over a device node, a FIFO or a
// socket would destroy it (as root, --report /dev/null would replace /dev/null). Returns the
// existing file's permission bits, or -1 when there is none.
int replaceable_mode(const fs::path& target, const std::string& path) {
  struct stat info {};
  if (::lstat(target.c_str(), &info) != 0) return -1;
  if (S_ISLNK(info.st_mode)) {  // the link is replaced, not what it points to
    struct stat pointed {};
    if (::stat(target.c_str(), &pointed) == 0 && !S_ISREG(pointed.st_mode))
      throw InputError(at_place(path, 0,
                                "is a link to something that is not a regular file; "
                                "choose another output name"));
    return -1;
  }
  if (!S_ISREG(info.st_mode))
    throw InputError(at_place(path, 0,
                              S_ISDIR(info.st_mode)
                                  ? "is a folder; name a file to write"
                                  : "is not a regular file (a device, FIFO or socket); reactgan "
                                    "replaces only files, so choose another output name"));
  return static_cast<int>(info.st_mode & 07777);
}

}  // namespace

void write_file_atomically(const std::string& path, std::string_view bytes) {
  const fs::path target(path);
  std::error_code error;
  if (target.has_parent_path()) {
    fs::create_directories(target.parent_path(), error);
    if (error) throw InputError(at_place(path, 0, "cannot create folder: " + error.message()));
  }
  const int mode = replaceable_mode(target, path);
  remove_stale_temporaries(target);
  // A unique temporary name, so that parallel writers of different targets never collide.
  std::random_device entropy;
  const fs::path temporary =
      target.string() + kTemporaryMark + std::to_string(entropy() % 1000000000u);
  std::FILE* file = std::fopen(temporary.c_str(), "wbx");
  if (!file)
    throw InputError(at_place(path, 0, std::string("cannot write: ") + std::strerror(errno)));
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size();
  // A file replaced keeps its permissions (a 0600 file stays private).
  const bool kept_mode = mode < 0 || ::fchmod(::fileno(file), static_cast<mode_t>(mode)) == 0;
  // On disk before the rename: a crash must leave the old file or the new one, never an
  // empty one.
  const bool synced = std::fflush(file) == 0 && ::fsync(::fileno(file)) == 0;
  const bool closed = std::fclose(file) == 0;
  if (!written || !kept_mode || !synced || !closed) {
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

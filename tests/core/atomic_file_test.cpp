#include "core/atomic_file.h"

#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "tests/temp_dir.h"

using namespace reactgan;

namespace {
std::string read_all(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

TEST_CASE("atomic writes create folders, replace content and leave no temporary", "[core][io]") {
  TempDir dir;
  const std::string path = dir.file("a/b/out.txt");
  write_file_atomically(path, "first");
  CHECK(read_all(path) == "first");
  write_file_atomically(path, "second");
  CHECK(read_all(path) == "second");
  int entries = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path() / "a" / "b")) {
    (void)entry;
    ++entries;
  }
  CHECK(entries == 1);
}

TEST_CASE("a failed atomic write names the path and keeps the old file", "[core][io]") {
  TempDir dir;
  const std::string blocker = dir.file("file");
  write_file_atomically(blocker, "keep me");
  try {
    write_file_atomically(blocker + "/inside.txt", "x");  // parent is a file
    FAIL("expected an error");
  } catch (const InputError& error) {
    CHECK_THAT(error.what(), Catch::Contains("inside.txt"));
  }
  CHECK(read_all(blocker) == "keep me");
}

TEST_CASE("a write clears the temporaries that killed writes of the same file left behind",
          "[core][hostile]") {
  TempDir dir;
  const std::string target = dir.file("model.json");
  std::ofstream(target + ".tmp123456") << "half written";
  std::ofstream(dir.file("other.json.tmp99")) << "another file's";
  std::ofstream(target + ".tmpnotmine") << "not a temporary of ours";
  write_file_atomically(target, "{}");
  CHECK(!std::filesystem::exists(target + ".tmp123456"));
  CHECK(std::filesystem::exists(dir.file("other.json.tmp99")));
  CHECK(std::filesystem::exists(target + ".tmpnotmine"));
}

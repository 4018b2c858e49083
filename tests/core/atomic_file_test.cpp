#include "core/atomic_file.h"

#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include <sys/stat.h>

#include "core/error.h"
#include "core/json_depth.h"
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
  std::ofstream(target + ".reactgan-tmp123456") << "half written";
  std::ofstream(dir.file("other.json.reactgan-tmp99")) << "another file's";
  std::ofstream(target + ".reactgan-tmpnotmine") << "not a temporary of ours";
  std::ofstream(target + ".tmp42") << "the user's own file";  // not our naming: kept
  write_file_atomically(target, "{}");
  CHECK(!std::filesystem::exists(target + ".reactgan-tmp123456"));
  CHECK(std::filesystem::exists(dir.file("other.json.reactgan-tmp99")));
  CHECK(std::filesystem::exists(target + ".reactgan-tmpnotmine"));
  CHECK(std::filesystem::exists(target + ".tmp42"));
}

TEST_CASE("only regular files are replaced, and they keep their permissions", "[core][hostile]") {
  TempDir dir;
  // A FIFO (as a device node would be): refused with its name, left as it is.
  const std::string fifo = dir.file("report.json");
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  CHECK_THROWS_WITH(write_file_atomically(fifo, "{}"),
                    Catch::Contains("report.json") && Catch::Contains("not a regular file"));
  CHECK(std::filesystem::is_fifo(fifo));
  const std::string folder = dir.file("folder.json");
  std::filesystem::create_directory(folder);
  CHECK_THROWS_WITH(write_file_atomically(folder, "{}"), Catch::Contains("is a folder"));
  // A private file stays private when replaced; a new one gets the usual mode.
  const std::string secret = dir.file("secret.json");
  std::ofstream(secret) << "old";
  std::filesystem::permissions(
      secret, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
  write_file_atomically(secret, "new");
  CHECK(read_all(secret) == "new");
  CHECK((std::filesystem::status(secret).permissions() & std::filesystem::perms::all) ==
        (std::filesystem::perms::owner_read | std::filesystem::perms::owner_write));
}

TEST_CASE("JSON nesting is bounded before parsing, brackets in strings aside", "[core][hostile]") {
  CHECK_NOTHROW(require_json_depth(R"({"a": [[1, 2], {"b": "[[[[[[[[[["}]})", "x.json", 3));
  CHECK_THROWS_WITH(require_json_depth("{\n \"a\":\n [[[[1]]]]}", "x.json", 3),
                    Catch::Contains("x.json:3") && Catch::Contains("deeper than 3"));
  CHECK_NOTHROW(require_json_depth(R"("\"[[[[[")", "x.json", 1));  // an escaped quote
  CHECK_THROWS(require_json_depth(std::string(100000, '['), "deep.json"));
}

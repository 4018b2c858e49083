// Drives the reactgan binary as a user would.
#include <sys/wait.h>
#include <catch2/catch.hpp>
#include <cstdio>
#include <string>

#include "temp_dir.h"

namespace {
struct Result {
  int status;
  std::string output;  // stdout and stderr
};

Result run(const std::string& arguments) {
  const std::string command = std::string(REACTGAN_BINARY) + " " + arguments + " 2>&1";
  Result result{-1, ""};
  std::FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe);
  char buffer[4096];
  size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) result.output.append(buffer, n);
  const int status = pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}
}  // namespace

TEST_CASE("every subcommand has --help", "[cli]") {
  const Result top = run("--help");
  CHECK(top.status == 0);
  for (const char* command : {"info", "synth", "demo"}) {
    CHECK_THAT(top.output, Catch::Contains(command));
    const Result help = run(std::string(command) + " --help");
    INFO(help.output);
    CHECK(help.status == 0);
    CHECK_THAT(help.output, Catch::Contains("Usage") || Catch::Contains("usage"));
  }
  CHECK(run("").status != 0);  // a subcommand is required
}

TEST_CASE("synth writes a dataset that info reads back", "[cli]") {
  TempDir dir;
  const std::string out = dir.file("synthetic");
  Result synth = run("synth --out " + out + " --per-class 1 --classes kick,hug --seed 3");
  INFO(synth.output);
  REQUIRE(synth.status == 0);
  CHECK_THAT(synth.output, Catch::Contains("wrote 42 sequences"));
  const Result info = run("info --data " + out);
  INFO(info.output);
  CHECK(info.status == 0);
  CHECK_THAT(info.output, Catch::Contains("03 kicking") && Catch::Contains("06 hugging"));
  CHECK_THAT(info.output, Catch::Contains("bad files: none"));
  // Refuses to write into a folder that is not empty, and leaves it alone.
  synth = run("synth --out " + out + " --per-class 1");
  CHECK(synth.status != 0);
  CHECK_THAT(synth.output, Catch::Contains("not empty"));
  CHECK(run("info --data " + out).output == info.output);
}

TEST_CASE("info names a missing folder and reports bad files", "[cli]") {
  TempDir dir;
  const Result missing = run("info --data " + dir.file("nowhere"));
  CHECK(missing.status == 1);
  CHECK_THAT(missing.output, Catch::Contains("nowhere") && Catch::Contains("no such folder"));
  REQUIRE(run("synth --out " + dir.file("d") + " --per-class 1 --classes punch").status == 0);
  {
    std::FILE* f = std::fopen(dir.file("d/s01s02/08/001/skeleton_pos.txt").c_str(), "w");
    std::fputs("1,x\n", f);
    std::fclose(f);
  }
  const Result info = run("info --data " + dir.file("d"));
  CHECK(info.status == 0);
  CHECK_THAT(info.output,
             Catch::Contains("bad files: 1") && Catch::Contains("skeleton_pos.txt:1:"));
}

TEST_CASE("demo synthesises, loads back and normalises", "[cli]") {
  TempDir dir;
  const Result demo = run("demo --out " + dir.file("demo"));
  INFO(demo.output);
  REQUIRE(demo.status == 0);
  CHECK_THAT(demo.output, Catch::Contains("126 sequences read, 0 bad files"));
  CHECK_THAT(demo.output, Catch::Contains("B in front of A at frame 0: 126 of 126"));
}

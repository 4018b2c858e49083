// The real-data tests need the SBU copy (REACTGAN_SBU_DIR, default ../shared/data/sbu next
// to the repository). Without it they say so and exit 77, which ctest reports as skipped.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>

#include "tests/sbu_location.h"

int main(int argc, char** argv) {
  const std::string dir = sbu_test_dir();
  if (!std::filesystem::is_directory(dir)) {
    std::printf("SKIPPED: no SBU data at %s (set REACTGAN_SBU_DIR to its folder)\n", dir.c_str());
    return 77;
  }
  std::printf("SBU data: %s\n", dir.c_str());
  return Catch::Session().run(argc, argv);
}

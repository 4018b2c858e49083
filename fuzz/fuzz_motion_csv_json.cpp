// The 15-joint CSV and JSON motions (and interactions) react and export read.
#include "datasets/motion_io.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string csv = reactgan::fuzz::input_file(data, size, ".csv");
  reactgan::fuzz::expect_clean([&] { reactgan::read_motion_csv(csv, 15.0f); });
  const std::string json = reactgan::fuzz::input_file(data, size, ".json");
  reactgan::fuzz::expect_clean([&] { reactgan::read_interaction_input(json, 15.0f); });
  return 0;
}

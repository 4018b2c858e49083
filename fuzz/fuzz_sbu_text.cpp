// SBU skeleton_pos.txt: comma-separated frames of 91 numbers.
#include "datasets/sbu_reader.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = reactgan::fuzz::input_file(data, size, "_skeleton_pos.txt");
  reactgan::fuzz::expect_clean([&] { reactgan::read_sbu_file(path, 15.0f); });
  return 0;
}

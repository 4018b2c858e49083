// A model's generator.safetensors: the byte ranges, the tensors and the config in its
// metadata, as the Eigen runtime loads them.
#include "fuzz/fuzz_input.h"
#include "model/runtime/runtime_generator.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = reactgan::fuzz::input_file(data, size, ".safetensors");
  reactgan::fuzz::expect_clean([&] { reactgan::runtime::RuntimeGenerator::load(path); });
  return 0;
}

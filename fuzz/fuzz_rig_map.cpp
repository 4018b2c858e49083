// A --map joint map: {"left_shoulder": "upperarm_L", ...}.
#include "fuzz/fuzz_input.h"
#include "retarget/joint_mapping.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = reactgan::fuzz::input_file(data, size, "_map.json");
  reactgan::fuzz::expect_clean([&] { reactgan::read_joint_map(path); });
  return 0;
}

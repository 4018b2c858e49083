// Named-joint JSON of any skeleton ({"fps", "joint_names", "frames"}): what Blender sends.
#include "fuzz/fuzz_input.h"
#include "pipeline/internal/named_motion.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = reactgan::fuzz::input_file(data, size, "_named.json");
  reactgan::fuzz::expect_clean([&] { reactgan::pipeline::read_named_motion(path, 15.0f); });
  return 0;
}

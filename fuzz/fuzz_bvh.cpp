// BVH: the hierarchy, then the motion.
#include "exporters/bvh.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  reactgan::fuzz::expect_clean([&] { reactgan::parse_bvh(text, "fuzz.bvh"); });
  return 0;
}

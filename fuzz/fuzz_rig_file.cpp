// Users' rigs through the whole loading path: the project's structural checks, then Assimp,
// then the humanoid mapping. The first byte picks the format, the rest is the file.
#include "fuzz/fuzz_input.h"
#include "retarget/rig_import.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  static const char* const kExtensions[] = {".dae", ".fbx", ".gltf", ".glb", ".bvh", ".vrm"};
  const char* extension = kExtensions[data[0] % 6];
  const std::string path = reactgan::fuzz::input_file(data + 1, size - 1, extension);
  reactgan::fuzz::expect_clean([&] { reactgan::load_user_rig(path); });
  return 0;
}

// A glTF's humanoid declaration (VRM 1.0, VRM 0.x, node extras), then the mapping it
// declares on a skeleton of 24 nodes named as the declarations may name them (node0 ...),
// in a fixed shape: any declaration, however wrong, is a mapping or an error.
#include "fuzz/fuzz_input.h"
#include "retarget/declared_humanoid.h"
#include "retarget/skeleton_structure.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace reactgan;
  static const SkeletonGraph skeleton = [] {
    SkeletonGraph graph;
    // A chain up the middle with two branches from every fourth node.
    for (int i = 0; i < 24; ++i) {
      graph.names.push_back("node" + std::to_string(i));
      graph.parents.push_back(i == 0 ? -1 : (i % 4 == 0 ? i - 4 : i - 1));
      graph.positions.emplace_back(0.1f * (i % 3) - 0.1f, 0.07f * i, 0.01f * (i % 2));
    }
    return graph;
  }();
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::expect_clean([&] {
    const DeclaredJoints declared = declared_joints(declared_humanoid_in_gltf(text));
    map_humanoid(skeleton, "avatar.vrm", {}, declared);
  });
  return 0;
}

// B starts as it stands: the generated first frame's offset from the start pose fades out.
#include "core/body_size.h"

#include <catch2/catch.hpp>

#include "core/skeleton.h"
#include "datasets/synthetic.h"

using namespace reactgan;

TEST_CASE("from_start begins exactly at the start pose and fades the offset out",
          "[core][condition]") {
  SynthOptions options;
  const Interaction shake = synthesise_interaction(options, "s01s02", 5, 0);
  const Motion start = shake.b.slice(0, 1);
  // A generated B whose first step landed 6 cm to the side of where B stood.
  Motion generated = shake.b;
  for (int f = 0; f < generated.frames; ++f)
    for (int j = 0; j < generated.joints; ++j) generated.at(f, j).x() += 0.06f;
  const Motion eased = from_start(generated, start);
  for (int j = 0; j < eased.joints; ++j) CHECK((eased.at(0, j) - start.at(0, j)).norm() < 1e-4f);
  // Halfway through the ease half the offset is left; after it, the model's motion as is.
  CHECK((eased.at(2, sbu::kTorso) - shake.b.at(2, sbu::kTorso)).x() == Approx(0.03f).margin(2e-3));
  for (int f = kStartEaseFrames; f < eased.frames; ++f)
    CHECK((eased.at(f, sbu::kTorso) - generated.at(f, sbu::kTorso)).norm() < 1e-4f);
  // And the start's bones throughout.
  const std::vector<float> bones = bone_lengths_at(start, 0);
  for (int f = 0; f < eased.frames; ++f) {
    const std::vector<float> now = bone_lengths_at(eased, f);
    for (size_t k = 0; k < bones.size(); ++k) CHECK(now[k] == Approx(bones[k]).margin(1e-4));
  }
}

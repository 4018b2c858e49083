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
  REQUIRE(start_ease_frames(generated.fps) == 4);  // 267 ms at 15 fps
  for (int f = 4; f < eased.frames; ++f)
    CHECK((eased.at(f, sbu::kTorso) - generated.at(f, sbu::kTorso)).norm() < 1e-4f);
  // And the start's bones throughout.
  const std::vector<float> bones = bone_lengths_at(start, 0);
  for (int f = 0; f < eased.frames; ++f) {
    const std::vector<float> now = bone_lengths_at(eased, f);
    for (size_t k = 0; k < bones.size(); ++k) CHECK(now[k] == Approx(bones[k]).margin(1e-4));
  }
}

TEST_CASE("from_start fades the offset out over the same time at any frame rate",
          "[core][condition]") {
  SynthOptions options;
  const Interaction shake = synthesise_interaction(options, "s01s02", 5, 0);
  const Motion start = shake.b.slice(0, 1);
  // The 15 fps test's B at 60 fps: 16 frames of ease, half the offset left at frame 8.
  Motion generated = resample_motion(shake.b, 60.0f);
  const Motion recorded = generated;
  for (int f = 0; f < generated.frames; ++f)
    for (int j = 0; j < generated.joints; ++j) generated.at(f, j).x() += 0.06f;
  REQUIRE(start_ease_frames(60.0f) == 16);
  const Motion eased = from_start(generated, start);
  CHECK((eased.at(0, sbu::kTorso) - start.at(0, sbu::kTorso)).norm() < 1e-4f);
  CHECK((eased.at(8, sbu::kTorso) - recorded.at(8, sbu::kTorso)).x() == Approx(0.03f).margin(2e-3));
  CHECK((eased.at(16, sbu::kTorso) - generated.at(16, sbu::kTorso)).norm() < 1e-4f);
  // Streamed, frame by frame, the same.
  StartKeeper keeper(pose_motion(start.positions.data(), start.joints, 60.0f));
  float worst = 0;
  for (int f = 0; f < generated.frames; ++f) {
    Motion frame = generated.slice(f, 1);
    keeper.keep(frame.positions.data());
    for (int j = 0; j < frame.joints; ++j)
      worst = std::max(worst, (frame.at(0, j) - eased.at(f, j)).norm());
  }
  CHECK(worst < 1e-6f);
}

TEST_CASE("without a start B keeps the body of its own first frame, whole or streamed",
          "[core][condition]") {
  SynthOptions options;
  const Interaction shake = synthesise_interaction(options, "s01s02", 5, 0);
  // A generated B whose right forearm stretches by up to 6 cm over the clip, as a model's
  // arm does reaching for A's hand.
  Motion generated = shake.b;
  for (int f = 0; f < generated.frames; ++f) {
    const Eigen::Vector3f forearm =
        generated.at(f, sbu::kRightHand) - generated.at(f, sbu::kRightElbow);
    generated.at(f, sbu::kRightHand) += forearm.normalized() * (0.06f * f / generated.frames);
  }
  const Motion kept = on_own_first_body(generated);
  const std::vector<float> first = bone_lengths_at(generated, 0);
  for (int j = 0; j < kept.joints; ++j)
    CHECK((kept.at(0, j) - generated.at(0, j)).norm() < 1e-6f);  // no offset to ease out
  for (int f = 0; f < kept.frames; ++f) {
    const std::vector<float> now = bone_lengths_at(kept, f);
    for (size_t k = 0; k < first.size(); ++k) CHECK(now[k] == Approx(first[k]).margin(1e-4));
  }
  // Streamed, frame by frame, the same; after a reset the next clip's first frame is B's.
  StartKeeper keeper(generated.joints, generated.fps);
  for (int pass = 0; pass < 2; ++pass) {
    const Motion clip = pass == 0 ? generated : generated.slice(5, generated.frames - 5);
    const Motion whole = on_own_first_body(clip);
    float worst = 0;
    for (int f = 0; f < clip.frames; ++f) {
      Motion frame = clip.slice(f, 1);
      keeper.keep(frame.positions.data());
      for (int j = 0; j < clip.joints; ++j)
        worst = std::max(worst, (frame.at(0, j) - whole.at(f, j)).norm());
    }
    CHECK(worst < 1e-6f);
    keeper.reset();
  }
}

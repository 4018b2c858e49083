// What an animator sees: bone lengths kept, feet on the floor, bodies apart, hands meeting.
#include "core/contact_metrics.h"

#include <catch2/catch.hpp>

#include "core/body_size.h"
#include "core/skeleton.h"
#include "datasets/synthetic.h"

using namespace reactgan;

namespace {
Motion standing_b(int frames) {
  SynthOptions options;
  return synthesise_interaction(options, "s01s02", 5, 0).b.slice(0, frames);
}
}  // namespace

TEST_CASE("segment distance: crossing, parallel, and point-to-segment cases", "[core][contacts]") {
  using V = Eigen::Vector3f;
  CHECK(segment_distance(V(-1, 0, 0), V(1, 0, 0), V(0, -1, 1), V(0, 1, 1)) == Approx(1.0f));
  CHECK(segment_distance(V(0, 0, 0), V(1, 0, 0), V(0, 2, 0), V(1, 2, 0)) == Approx(2.0f));
  CHECK(segment_distance(V(0, 0, 0), V(1, 0, 0), V(3, 0, 0), V(4, 0, 0)) == Approx(2.0f));
  CHECK(segment_distance(V(0.5f, 3, 0), V(0.5f, 3, 0), V(0, 0, 0), V(1, 0, 0)) == Approx(3.0f));
}

TEST_CASE("with_bone_lengths puts every frame onto the given skeleton", "[core][contacts]") {
  Motion b = standing_b(12);
  const std::vector<float> own = bone_lengths_at(b, 0);
  std::vector<float> bigger = own;
  for (float& length : bigger) length *= 1.2f;
  const Motion scaled = with_bone_lengths(b, bigger);
  for (int f = 0; f < scaled.frames; ++f) {
    const std::vector<float> lengths = bone_lengths_at(scaled, f);
    for (size_t i = 0; i < lengths.size(); ++i) CHECK(lengths[i] == Approx(bigger[i]).margin(1e-5));
    CHECK((scaled.at(f, sbu::kTorso) - b.at(f, sbu::kTorso)).norm() < 1e-6f);  // root stays
  }
  // Scaling back restores the motion's own directions and lengths.
  const Motion back = with_bone_lengths(scaled, bone_lengths_at(b, 0));
  CHECK((back.at(0, sbu::kLeftHand) - b.at(0, sbu::kLeftHand)).norm() < 1e-4f);
}

TEST_CASE("contact measures: sinking, floating, skating, overlap and the closest hands",
          "[core][contacts]") {
  const Motion b = standing_b(10);
  const std::vector<float> own = bone_lengths_at(b, 0);
  float floor = 1e9f;  // the lowest foot of the clip: B never sinks below it
  for (int f = 0; f < b.frames; ++f)
    floor = std::min({floor, b.at(f, sbu::kLeftFoot).y(), b.at(f, sbu::kRightFoot).y()});

  // Far away A: no overlap. B on its own body: no bone error.
  Motion a = b;
  for (int f = 0; f < a.frames; ++f)
    for (int j = 0; j < a.joints; ++j) a.at(f, j).z() += 3.0f;
  ContactMeasures still = measure_contacts(a, b, floor, own, Approach::HandToHand);
  CHECK(still.interpenetration == 0.0);
  CHECK(still.foot_sink == 0.0);
  CHECK(still.closest_approach_cm > 200.0);

  // B sunk 10 cm in half of its frames, and sliding 1 m/s along the floor.
  Motion sunk = b;
  for (int f = 0; f < 5; ++f)
    for (int j = 0; j < sunk.joints; ++j) sunk.at(f, j).y() -= 0.10f;
  const ContactMeasures sinking = measure_contacts(a, sunk, floor, own, Approach::None);
  CHECK(sinking.foot_sink == Approx(0.5));
  CHECK(sinking.closest_approach_cm == -1);
  CHECK(sinking.foot_height_cm == Approx(still.foot_height_cm - 5.0).margin(0.01));
  Motion sliding = b;
  for (int f = 0; f < sliding.frames; ++f)
    for (int j = 0; j < sliding.joints; ++j) sliding.at(f, j).x() += f * 1.0f / sliding.fps;
  CHECK(measure_contacts(a, sliding, floor, own, Approach::None).foot_skating > 0.8);

  // A standing inside B overlaps in every frame; a shrunken B has bone error.
  CHECK(measure_contacts(b, b, floor, own, Approach::HandToHand).interpenetration == 1.0);
  CHECK(measure_contacts(b, b, floor, own, Approach::HandToHand).closest_approach_cm < 1e-3);
  std::vector<float> smaller = own;
  for (float& length : smaller) length *= 0.9f;
  const ContactMeasures shrunk =
      measure_contacts(a, with_bone_lengths(b, smaller), floor, own, Approach::None);
  double mean_bone = 0;
  for (float length : own) mean_bone += length / own.size();
  CHECK(shrunk.bone_error_cm == Approx(10.0 * mean_bone).epsilon(0.01));
}

TEST_CASE("the floor is the lowest foot of A and B over the clip", "[core][contacts]") {
  Motion a = standing_b(5), b = standing_b(1);
  a.at(3, sbu::kLeftFoot).y() = -2.0f;
  CHECK(floor_height(a, b) == -2.0f);
  b.at(0, sbu::kRightFoot).y() = -3.0f;
  CHECK(floor_height(a, b) == -3.0f);
}

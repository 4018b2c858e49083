#include "core/normalisation.h"

#include <catch2/catch.hpp>

#include "core/error.h"
#include "tests/test_motion.h"

using namespace reactgan;

namespace {
// A at base_a facing heading; B one metre in front of A, facing A.
Interaction facing_pair(const Eigen::Vector3f& base_a, float heading, int frames = 3) {
  Interaction interaction;
  interaction.a = Motion(frames, 15, 15.0f);
  interaction.b = Motion(frames, 15, 15.0f);
  const Eigen::Vector3f forward(std::sin(heading), 0.0f, std::cos(heading));
  for (int f = 0; f < frames; ++f) {
    place_test_figure(interaction.a, f, base_a + 0.05f * f * forward, heading);
    place_test_figure(interaction.b, f, base_a + 1.0f * forward, heading + 3.14159265f);
  }
  return interaction;
}
}  // namespace

TEST_CASE("facing direction of a figure turned about +Y", "[core][normalisation]") {
  Motion m(1, 15, 15.0f);
  for (float heading : {0.0f, 0.7f, -2.0f, 3.0f}) {
    place_test_figure(m, 0, {1.0f, -0.8f, 2.5f}, heading);
    const Eigen::Vector3f facing = facing_direction(m, 0);
    CHECK(facing.x() == Approx(std::sin(heading)).margin(1e-5));
    CHECK(facing.z() == Approx(std::cos(heading)).margin(1e-5));
    CHECK(facing.y() == 0.0f);
  }
}

TEST_CASE("normalisation puts A's pelvis at the origin facing +Z and B in front",
          "[core][normalisation]") {
  for (float heading : {0.0f, 1.2f, -2.5f, 3.1f}) {
    Interaction interaction = facing_pair({0.7f, -0.9f, 2.8f}, heading);
    const Interaction world = interaction;
    const NormalisingTransform transform = normalise(interaction);
    CHECK(pelvis(interaction.a, 0).norm() == Approx(0.0).margin(1e-6));
    const Eigen::Vector3f facing = facing_direction(interaction.a, 0);
    CHECK(facing.z() == Approx(1.0).margin(1e-6));
    const Eigen::Vector3f b = pelvis(interaction.b, 0);
    CHECK(b.z() == Approx(1.0).margin(1e-5));
    CHECK(b.x() == Approx(0.0).margin(1e-5));
    // A walks forward along +Z after normalisation.
    CHECK(pelvis(interaction.a, 2).z() == Approx(0.1).margin(1e-5));
    CHECK(transform.rotation.determinant() == Approx(1.0).margin(1e-6));
    // The inverse transform returns to world space.
    const Motion back = invert_transform(transform, interaction.b);
    for (size_t i = 0; i < back.positions.size(); ++i)
      REQUIRE(back.positions[i] == Approx(world.b.positions[i]).margin(1e-5));
  }
}

TEST_CASE("normalising a degenerate body is an error, not a NaN", "[core][normalisation]") {
  Motion m(1, 15, 15.0f);  // all joints at the origin
  CHECK_THROWS_AS(normalising_transform(m), InputError);
  CHECK_THROWS_AS(normalising_transform(Motion()), InputError);
}

// --contacts: B's hand meets A's where they come close; feet never sink.
#include "retarget/contact_solver.h"

#include <catch2/catch.hpp>

#include "core/contact_metrics.h"
#include "core/skeleton.h"
#include "datasets/synthetic.h"

using namespace reactgan;
using namespace reactgan::sbu;

namespace {
float arm_length(const Motion& m, int f, int shoulder, int elbow, int hand) {
  return (m.at(f, elbow) - m.at(f, shoulder)).norm() + (m.at(f, hand) - m.at(f, elbow)).norm();
}
}  // namespace

TEST_CASE("solve_contacts closes a handshake gap and keeps the arm's bones",
          "[retarget][contacts]") {
  SynthOptions options;
  Interaction shake = synthesise_interaction(options, "s01s02", 5, 0);
  Motion& b = shake.b;
  // Put A's right hand 8 cm from B's right hand (within B's reach: towards B's shoulder)
  // in frames 10-14, far away elsewhere.
  for (int f = 0; f < shake.a.frames; ++f) {
    const Eigen::Vector3f inwards = (b.at(f, kRightShoulder) - b.at(f, kRightHand)).normalized();
    const Eigen::Vector3f offset =
        f >= 10 && f < 15 ? Eigen::Vector3f(0.08f * inwards) : Eigen::Vector3f(0.6f, 0, 0);
    shake.a.at(f, kRightHand) = b.at(f, kRightHand) + offset;
    shake.a.at(f, kLeftHand) = b.at(f, kRightHand) + Eigen::Vector3f(0, 1.5f, 0);
  }
  const Motion solved = solve_contacts(shake.a, b);
  for (int f = 10; f < 15; ++f) {
    INFO("frame " << f);
    CHECK((solved.at(f, kRightHand) - shake.a.at(f, kRightHand)).norm() < 0.125f);
    CHECK(arm_length(solved, f, kRightShoulder, kRightElbow, kRightHand) ==
          Approx(arm_length(b, f, kRightShoulder, kRightElbow, kRightHand)).margin(1e-4));
  }
  // Blended over two frames either side, untouched beyond.
  CHECK((solved.at(9, kRightHand) - b.at(9, kRightHand)).norm() > 0.01f);
  CHECK((solved.at(5, kRightHand) - b.at(5, kRightHand)).norm() < 1e-6f);
  CHECK((solved.at(20, kRightHand) - b.at(20, kRightHand)).norm() < 1e-6f);
}

TEST_CASE("solve_contacts lifts a sinking B onto the floor and leaves a standing one",
          "[retarget][contacts]") {
  SynthOptions options;
  const Interaction kick = synthesise_interaction(options, "s01s02", 3, 0);
  Motion sunk = kick.b;
  for (int f = 5; f < sunk.frames; ++f)
    for (int j = 0; j < sunk.joints; ++j) sunk.at(f, j).y() -= 0.2f;
  const float floor = floor_height(kick.a, kick.b.slice(0, 1));
  const Motion solved = solve_contacts(kick.a, sunk);
  for (int f = 0; f < solved.frames; ++f)
    CHECK(std::min(solved.at(f, kLeftFoot).y(), solved.at(f, kRightFoot).y()) >= floor - 1e-5f);
  // A B that stands on the floor moves by no more than its capture jitter (1 cm).
  ContactOptions feet_only;
  feet_only.hands = false;
  const Motion standing = solve_contacts(kick.a, kick.b, feet_only);
  for (size_t i = 0; i < standing.positions.size(); ++i)
    CHECK(std::abs(standing.positions[i] - kick.b.positions[i]) < 0.03f);
}

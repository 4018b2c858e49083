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
        f >= 10 && f < 15 ? Eigen::Vector3f(0.08f * inwards) : Eigen::Vector3f(0.7f, 0, 0);
    shake.a.at(f, kRightHand) = b.at(f, kRightHand) + offset;
    shake.a.at(f, kLeftHand) = b.at(f, kRightHand) + Eigen::Vector3f(0, 1.5f, 0);
  }
  const Motion solved = solve_contacts(shake.a, b);
  for (int f = 10; f < 15; ++f) {
    INFO("frame " << f);
    CHECK((solved.at(f, kRightHand) - shake.a.at(f, kRightHand)).norm() < 0.14f);
    CHECK(arm_length(solved, f, kRightShoulder, kRightElbow, kRightHand) ==
          Approx(arm_length(b, f, kRightShoulder, kRightElbow, kRightHand)).margin(1e-4));
  }
  // 70 cm away (beyond the 60 cm approach) the arm is untouched.
  CHECK((solved.at(5, kRightHand) - b.at(5, kRightHand)).norm() < 1e-6f);
  CHECK((solved.at(20, kRightHand) - b.at(20, kRightHand)).norm() < 1e-6f);
}

TEST_CASE("a hand that approaches but stops short meets A's at the closest frame, blended in",
          "[retarget][contacts]") {
  SynthOptions options;
  Interaction shake = synthesise_interaction(options, "s01s02", 5, 0);
  Motion& b = shake.b;
  // A's right hand comes from 95 cm to 35 cm of B's (frame 12) and goes away again: a
  // generated B whose hand arrives short, as the model's do.
  auto gap_at = [](int f) { return 0.35f + 0.05f * std::abs(f - 12); };
  for (int f = 0; f < shake.a.frames; ++f) {
    const Eigen::Vector3f inwards = (b.at(f, kRightShoulder) - b.at(f, kRightHand)).normalized();
    shake.a.at(f, kRightHand) = b.at(f, kRightHand) + gap_at(f) * inwards;
    shake.a.at(f, kLeftHand) = b.at(f, kRightHand) + Eigen::Vector3f(0, 1.5f, 0);
  }
  const Motion solved = solve_contacts(shake.a, b);
  auto gap = [&](int f) { return (solved.at(f, kRightHand) - shake.a.at(f, kRightHand)).norm(); };
  CHECK(gap(12) < 0.14f);  // met: 13.5 cm short of A's wrist
  // Closer the nearer the frame is to the closest, untouched from 60 cm on.
  for (int f = 8; f < 12; ++f) CHECK(gap(f) < gap(f - 1) + 1e-5f);
  for (int f = 13; f < 17; ++f) CHECK(gap(f) > gap(f - 1) - 1e-5f);
  CHECK((solved.at(6, kRightHand) - b.at(6, kRightHand)).norm() < 1e-6f);    // 65 cm
  CHECK((solved.at(18, kRightHand) - b.at(18, kRightHand)).norm() < 1e-6f);  // 65 cm
  for (int f = 0; f < solved.frames; ++f)
    CHECK(arm_length(solved, f, kRightShoulder, kRightElbow, kRightHand) ==
          Approx(arm_length(b, f, kRightShoulder, kRightElbow, kRightHand)).margin(1e-4));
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

TEST_CASE("beyond the arm's reach B bows towards A's hand, hips, legs and bones kept",
          "[retarget][contacts]") {
  SynthOptions options;
  Interaction shake = synthesise_interaction(options, "s01s02", 5, 0);
  Motion& b = shake.b;
  const int f = 12;
  // B's right arm stretched out level towards A, A's right hand 30 cm beyond it: 15 cm
  // short of where the hands would meet.
  Eigen::Vector3f towards = shake.a.at(f, kTorso) - b.at(f, kTorso);
  towards.y() = 0;
  towards.normalize();
  const float upper = (b.at(f, kRightElbow) - b.at(f, kRightShoulder)).norm();
  const float lower = (b.at(f, kRightHand) - b.at(f, kRightElbow)).norm();
  for (int g = 0; g < shake.a.frames; ++g) {
    b.at(g, kRightElbow) = b.at(g, kRightShoulder) + upper * towards;
    b.at(g, kRightHand) = b.at(g, kRightElbow) + lower * towards;
    shake.a.at(g, kRightHand) = b.at(g, kRightHand) + 0.3f * towards;
    shake.a.at(g, kLeftHand) = b.at(g, kRightShoulder) + Eigen::Vector3f(0, 2.0f, 0);
  }
  const Motion solved = solve_contacts(shake.a, b);
  CHECK((solved.at(f, kRightHand) - shake.a.at(f, kRightHand)).norm() < 0.16f);
  for (int j : {kLeftHip, kRightHip, kLeftKnee, kRightKnee, kLeftFoot, kRightFoot})
    CHECK((solved.at(f, j) - b.at(f, j)).norm() < 0.03f);  // at most the floor's lift
  const Skeleton& skeleton = sbu_skeleton();
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    const int parent = skeleton.parents[j];
    if (parent < 0) continue;
    CHECK((solved.at(f, j) - solved.at(f, parent)).norm() ==
          Approx((b.at(f, j) - b.at(f, parent)).norm()).margin(1e-3));
  }
  // The torso turned forwards about the hips, by no more than 30 degrees.
  const Eigen::Vector3f hips = 0.5f * (b.at(f, kLeftHip) + b.at(f, kRightHip));
  const float bow = std::acos(
      (b.at(f, kNeck) - hips).normalized().dot((solved.at(f, kNeck) - hips).normalized()));
  CHECK(bow > 0.05f);
  CHECK(bow < 0.53f);
  CHECK((solved.at(f, kNeck) - hips).dot(towards) > (b.at(f, kNeck) - hips).dot(towards));
}

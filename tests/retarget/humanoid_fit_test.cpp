#include "retarget/humanoid_fit.h"

#include <catch2/catch.hpp>

#include "core/skeleton.h"
#include "datasets/synthetic.h"

using namespace reactgan;

namespace {
using Vec = Eigen::Vector3f;
using Quat = Eigen::Quaternionf;
Quat about(const Vec& axis, float degrees) {
  return Quat(Eigen::AngleAxisf(degrees / 57.2957795f, axis.normalized()));
}

// A rig in the fit's own T-pose with known bone lengths.
Rig known_rig() {
  Rig rig;
  rig.joint_names = humanoid_joint_names();
  rig.parents = {-1, 0, 1, 2, 1, 4, 5, 1, 7, 8, 0, 10, 11, 0, 13, 14};
  const Vec up = Vec::UnitY(), left = Vec::UnitX();
  rig.offsets = {Vec::Zero(),
                 0.22f * up,
                 0.3f * up,
                 0.2f * up,
                 0.18f * left + 0.26f * up,
                 0.28f * left,
                 0.26f * left,
                 -0.18f * left + 0.26f * up,
                 -0.28f * left,
                 -0.26f * left,
                 0.1f * left,
                 -0.44f * up,
                 -0.45f * up,
                 -0.1f * left,
                 -0.44f * up,
                 -0.45f * up};
  rig.end_sites.assign(16, Vec::Zero());
  return rig;
}

// Rotations the 15 positions determine: any pelvis and shoulder/hip rotation, a spine that
// swings without twisting, elbows and knees that bend about their hinge, leaves at rest.
RigAnimation known_animation(int frames) {
  RigAnimation animation;
  animation.fps = 15;
  animation.frames = frames;
  for (int f = 0; f < frames; ++f) {
    const float s = static_cast<float>(f) / frames;
    std::vector<Quat> q(16, Quat::Identity());
    q[0] = about(Vec(0.2f, 1.0f, 0.1f), 40 + 60 * s);
    q[1] = about(Vec(1, 0, 0.3f), 10 + 15 * s);
    q[4] = about(Vec(0.3f, 0.5f, 1.0f), -50 + 30 * s);
    q[5] = about(-Vec::UnitY(), 40 + 40 * s);  // left elbow hinge
    q[7] = about(Vec(-0.2f, 1.0f, 0.4f), 35 - 20 * s);
    q[8] = about(Vec::UnitY(), 60 - 20 * s);  // right elbow hinge
    q[10] = about(Vec(1, 0.2f, 0.1f), -30 + 20 * s);
    q[11] = about(Vec::UnitX(), 35 + 30 * s);  // knees
    q[13] = about(Vec(1, -0.3f, 0), 20 * s);
    q[14] = about(Vec::UnitX(), 50 - 20 * s);
    animation.rotations.push_back(q);
    animation.root_translation.push_back(Vec(0.5f * s, 0.95f, 2.0f - s));
  }
  return animation;
}
}  // namespace

TEST_CASE("IK recovers a known rig's positions to 1 mm and rotations to 0.5 degrees",
          "[retarget]") {
  const Rig rig = known_rig();
  const RigAnimation truth = known_animation(12);
  Motion motion(truth.frames, 15, 15.0f);
  for (int f = 0; f < truth.frames; ++f) {
    const auto positions = forward_kinematics(rig, truth, f);
    for (int j = 1; j < 16; ++j)
      motion.at(f, sbu_skeleton().find(rig.joint_names[j])) = positions[j];
  }
  const IkResult fit = fit_humanoid(motion);
  CHECK(fit.max_error_m < 1e-3);
  CHECK(fit.mean_error_m < 2e-4);
  for (int j = 1; j < 16; ++j) CHECK((fit.rig.offsets[j] - rig.offsets[j]).norm() < 1e-3f);
  double worst = 0;
  for (int f = 0; f < truth.frames; ++f)
    for (int j = 0; j < 16; ++j)
      worst = std::max<double>(
          worst, fit.animation.rotations[f][j].angularDistance(truth.rotations[f][j]) * 57.2957795);
  CHECK(worst < 0.5);
  // Ceres refinement keeps an exact fit within 3 mm: its smoothness term trades a little
  // exactness (these joints turn 5 degrees a frame) for steadier motion.
  IkOptions refine;
  refine.refine = true;
  CHECK(fit_humanoid(motion, refine).max_error_m < 3e-3);
}

TEST_CASE("IK on synthetic Kinect-like motion: small error, unit and continuous quaternions",
          "[retarget]") {
  SynthOptions options;
  const Interaction interaction = synthesise_interaction(options, "s01s02", 3, 0);
  const IkResult fit = fit_humanoid(interaction.b);
  INFO("mean " << fit.mean_error_m << " max " << fit.max_error_m);
  CHECK(fit.mean_error_m < 0.03);
  for (int f = 0; f < fit.animation.frames; ++f)
    for (int j = 0; j < 16; ++j) {
      REQUIRE(std::abs(fit.animation.rotations[f][j].norm() - 1.0f) < 1e-5f);
      if (f > 0)
        CHECK(fit.animation.rotations[f][j].dot(fit.animation.rotations[f - 1][j]) >= 0.0f);
    }
  const Motion back = motion_from_rig(fit);
  CHECK(back.frames == interaction.b.frames);
  CHECK((back.at(0, sbu::kHead) - interaction.b.at(0, sbu::kHead)).norm() < 0.1f);
}

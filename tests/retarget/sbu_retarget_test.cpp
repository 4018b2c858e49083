// Retargeting real SBU skeletons (see sbu_main.cpp for where the data is looked for).
#include <catch2/catch.hpp>

#include "datasets/sbu_reader.h"
#include "exporters/bvh.h"
#include "retarget/humanoid_fit.h"
#include "tests/sbu_location.h"

using namespace reactgan;

// Kinect glitches (a joint that jumps half a metre for a frame, a bend plane that flips)
// would turn some joints by more than 90 degrees in a frame (46 of 188,000 joint-frames
// without IkOptions::max_turn_degrees); the turn limit caps them.
TEST_CASE(
    "on real SBU, retargeting errs at most 3 cm on average and no joint turns over 90 degrees "
    "a frame",
    "[sbu][retarget]") {
  const DatasetScan scan = scan_sbu_dataset(sbu_test_dir(), 15.0f);
  double error_sum = 0, worst_turn = 0;
  int characters = 0, turns = 0, large_turns = 0, limited = 0;
  for (const Interaction& interaction : scan.interactions)
    for (const Motion* motion : {&interaction.a, &interaction.b}) {
      const IkResult fit = fit_humanoid(*motion);
      error_sum += fit.mean_error_m;
      limited += fit.limited_turns;
      ++characters;
      for (int f = 1; f < fit.animation.frames; ++f)
        for (int j = 0; j < fit.rig.joint_count(); ++j) {
          const double turn =
              fit.animation.rotations[f][j].angularDistance(fit.animation.rotations[f - 1][j]) *
              57.2957795;
          worst_turn = std::max(worst_turn, turn);
          ++turns;
          large_turns += turn > 90.0;
        }
    }
  INFO("mean joint error " << error_sum / characters << " m over " << characters
                           << " characters; largest turn " << worst_turn << " degrees");
  CHECK(error_sum / characters <= 0.03);
  INFO(large_turns << " of " << turns << " joint-frames turn more than 90 degrees; the limit "
                   << "capped " << limited);
  CHECK(large_turns == 0);
  CHECK(worst_turn <= 90.0);
  CHECK(limited <= turns / 1000);  // the cap acts on glitches only, not on the motion
}

namespace {
// Elbows and knees bent the wrong way (the bend's sine against the hinge under -0.1).
int backward_hinges(const IkResult& fit) {
  int backward = 0;
  for (int f = 0; f < fit.animation.frames; ++f)
    for (const auto& [joint, child, direction] :
         {std::tuple{5, 6, 1.0f}, {8, 9, 1.0f}, {11, 12, -1.0f}, {14, 15, -1.0f}}) {
      const Eigen::Vector3f bone = fit.animation.rotations[f][joint] * fit.rig.offsets[child];
      backward += direction * bone.z() / bone.norm() < -0.1f;
    }
  return backward;
}
}  // namespace

TEST_CASE("on real SBU, Ceres refinement keeps elbows and knees from bending backwards",
          "[sbu][retarget][refine]") {
  const DatasetScan scan = scan_sbu_dataset(sbu_test_dir(), 15.0f);
  IkOptions refine;
  refine.refine = true;
  double plain_error = 0, refined_error = 0;
  int plain_backward = 0, refined_backward = 0, hinge_frames = 0;
  for (size_t i = 0; i < scan.interactions.size(); i += 13)  // 21 sequences, all classes
    for (const Motion* motion : {&scan.interactions[i].a, &scan.interactions[i].b}) {
      const IkResult plain = fit_humanoid(*motion), refined = fit_humanoid(*motion, refine);
      plain_error += plain.mean_error_m;
      refined_error += refined.mean_error_m;
      plain_backward += backward_hinges(plain);
      refined_backward += backward_hinges(refined);
      hinge_frames += 4 * motion->frames;
    }
  INFO("backward hinges: " << plain_backward << " plain, " << refined_backward << " refined, of "
                           << hinge_frames << "; error " << plain_error << " vs " << refined_error
                           << " (sums of per-character means)");
  CHECK(plain_backward > hinge_frames / 50);  // Kinect knees and elbows do hyperextend
  CHECK(refined_backward <= hinge_frames / 1000);
  CHECK(refined_error <= plain_error * 1.1);  // and the fit stays as close
}

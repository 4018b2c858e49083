#include "core/skeleton.h"

#include <catch2/catch.hpp>

#include "core/error.h"

using namespace reactgan;

TEST_CASE("SBU skeleton has 15 joints split into the paper's five parts", "[core][skeleton]") {
  const Skeleton& s = sbu_skeleton();
  REQUIRE(s.joint_count() == 15);
  CHECK(s.joint_names[sbu::kHead] == "head");
  CHECK(s.joint_names[sbu::kRightFoot] == "right_foot");
  CHECK(s.root() == sbu::kTorso);
  for (int p = 0; p < kBodyPartCount; ++p)
    CHECK(s.part_joints(static_cast<BodyPart>(p)).size() == 3);
  CHECK(s.part_joints(BodyPart::LeftArm) ==
        std::vector<int>{sbu::kLeftShoulder, sbu::kLeftElbow, sbu::kLeftHand});
  CHECK(s.part_joints(BodyPart::RightLeg) ==
        std::vector<int>{sbu::kRightHip, sbu::kRightKnee, sbu::kRightFoot});
  CHECK(s.parents[sbu::kLeftHand] == sbu::kLeftElbow);
  CHECK(s.find("neck") == sbu::kNeck);
  CHECK(s.find("tail") == -1);
}

TEST_CASE("skeleton validation rejects cycles and several roots", "[core][skeleton]") {
  // A cycle that leaves the one root in place (elbow <-> hand), so that the cycle check,
  // not the root count, must catch it.
  Skeleton s = sbu_skeleton();
  s.parents[sbu::kLeftElbow] = sbu::kLeftHand;
  CHECK_THROWS_WITH(s.validate(), Catch::Contains("cycle") && Catch::Contains("left_elbow"));
  Skeleton two_roots = sbu_skeleton();
  two_roots.parents[sbu::kHead] = -1;
  CHECK_THROWS_WITH(two_roots.validate(), Catch::Contains("exactly one root"));
}

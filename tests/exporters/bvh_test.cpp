#include "exporters/bvh.h"
#include "pipeline/internal/bvh_motion.h"

#include <catch2/catch.hpp>
#include <cctype>

#include "core/error.h"
#include "datasets/synthetic.h"
#include "retarget/humanoid_fit.h"
#include "tests/temp_dir.h"

using namespace reactgan;

namespace {
IkResult fitted() {
  SynthOptions options;
  return fit_humanoid(synthesise_interaction(options, "s02s03", 8, 0).a);
}
}  // namespace

TEST_CASE("BVH is written the way Blender and three.js read it", "[exporters][bvh]") {
  const IkResult fit = fitted();
  const std::string text = format_bvh(fit.rig, fit.animation);
  CHECK(text.rfind("HIERARCHY\nROOT pelvis\n{\n  OFFSET 0.000000 0.000000 0.000000\n", 0) == 0);
  CHECK_THAT(text, Catch::Contains(
                       "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation"));
  CHECK_THAT(text, Catch::Contains("Frame Time: 0.06666667\n"));
  CHECK_THAT(text, Catch::Contains("End Site"));
  CHECK(text.find("OFFSET 0.000000 0.000000 0.000000", 60) ==
        std::string::npos);  // only the root's is zero
  // Each MOTION line: 6 root channels + 3 per other joint, depth-first.
  const size_t motion = text.find("Frame Time:");
  const std::string first_frame =
      text.substr(text.find('\n', motion) + 1,
                  text.find('\n', text.find('\n', motion) + 1) - text.find('\n', motion) - 1);
  std::istringstream values(first_frame);
  int count = 0;
  for (std::string v; values >> v;) ++count;
  CHECK(count == 6 + 3 * 15);
}

TEST_CASE("BVH write then read round-trips positions to 1e-5 m", "[exporters][bvh]") {
  TempDir dir;
  const IkResult fit = fitted();
  write_bvh(dir.file("a.bvh"), fit.rig, fit.animation);
  const BvhFile read = read_bvh(dir.file("a.bvh"));
  REQUIRE(read.rig.joint_names == fit.rig.joint_names);
  REQUIRE(read.animation.frames == fit.animation.frames);
  CHECK(read.animation.fps == Approx(15.0f));
  double worst = 0;
  for (int f = 0; f < fit.animation.frames; ++f) {
    std::vector<Eigen::Vector3f> ends_written, ends_read;
    const auto written = forward_kinematics(fit.rig, fit.animation, f, &ends_written);
    const auto back = forward_kinematics(read.rig, read.animation, f, &ends_read);
    for (size_t j = 0; j < written.size(); ++j)
      worst = std::max<double>(worst, (written[j] - back[j]).norm());
    // End sites too (the head's top, the hands' and feet's tips): leaf joints carry them.
    REQUIRE(ends_read.size() == ends_written.size());
    for (size_t j = 0; j < ends_written.size(); ++j)
      if (!fit.rig.end_sites[j].isZero())
        worst = std::max<double>(worst, (ends_written[j] - ends_read[j]).norm());
  }
  CHECK(worst < 1e-5);
  int leaves = 0;
  for (const Eigen::Vector3f& end : fit.rig.end_sites) leaves += !end.isZero();
  CHECK(leaves == 5);  // head, both hands, both feet
}

TEST_CASE("bad BVH names the file and line", "[exporters][bvh]") {
  CHECK_THROWS_WITH(parse_bvh("HIERARCHY\nROOT hips\n{\n  OFFSET 0 0 x\n", "m.bvh"),
                    Catch::Contains("m.bvh:4:") && Catch::Contains("'x'"));
  CHECK_THROWS_WITH(
      parse_bvh(
          "HIERARCHY\nROOT hips\n{\n OFFSET 0 0 0\n CHANNELS 3 Xposition Yposition Wrotation\n}\n",
          "m.bvh"),
      Catch::Contains("m.bvh:5:") && Catch::Contains("Wrotation"));
  CHECK_THROWS_WITH(parse_bvh("HIERARCHY\nROOT hips\n{\n OFFSET 0 0 0\n CHANNELS 1 "
                              "Xrotation\n}\nMOTION\nFrames: 2\nFrame Time: 0.1\n5\n",
                              "m.bvh"),
                    Catch::Contains("m.bvh:8") && Catch::Contains("has 1 values"));
  CHECK_THROWS_AS(read_bvh("/nonexistent/x.bvh"), InputError);
}

TEST_CASE("Z-X-Y Euler angles stay continuous across the 180-degree wrap", "[exporters][bvh]") {
  const Eigen::Vector3f a =
      zxy_degrees(Eigen::Quaternionf(Eigen::AngleAxisf(3.1f, Eigen::Vector3f::UnitY())), {0, 0, 0});
  const Eigen::Vector3f b =
      zxy_degrees(Eigen::Quaternionf(Eigen::AngleAxisf(-3.1f, Eigen::Vector3f::UnitY())), a);
  CHECK(std::abs(b.z() - a.z()) < 10.0f);  // 177.6 then 182.4, not -177.6
}

TEST_CASE("a BVH is an input A: ours, or Mixamo-named in centimetres", "[exporters][bvh]") {
  SynthOptions options;
  const Motion original = synthesise_interaction(options, "s02s03", 8, 0).a;
  const IkResult fit = fit_humanoid(original);
  const Motion expected = motion_from_rig(fit);
  BvhFile ours = parse_bvh(format_bvh(fit.rig, fit.animation), "ours.bvh");
  Motion read = sbu_motion_from_bvh(ours, "ours.bvh");
  double worst = 0;
  for (size_t i = 0; i < read.positions.size(); ++i)
    worst = std::max<double>(worst, std::abs(read.positions[i] - expected.positions[i]));
  CHECK(worst < 1e-4);

  // The same figure with Mixamo's names, in centimetres.
  const std::vector<std::string> mixamo = {"Hips",         "Spine1",      "Neck",      "Head",
                                           "LeftArm",      "LeftForeArm", "LeftHand",  "RightArm",
                                           "RightForeArm", "RightHand",   "LeftUpLeg", "LeftLeg",
                                           "LeftFoot",     "RightUpLeg",  "RightLeg",  "RightFoot"};
  Rig renamed = fit.rig;
  RigAnimation centimetres = fit.animation;
  for (int j = 0; j < renamed.joint_count(); ++j) {
    renamed.joint_names[j] = "mixamorig:" + mixamo[j];
    renamed.offsets[j] *= 100.0f;
    renamed.end_sites[j] *= 100.0f;
  }
  for (auto& t : centimetres.root_translation) t *= 100.0f;
  read =
      sbu_motion_from_bvh(parse_bvh(format_bvh(renamed, centimetres), "mixamo.bvh"), "mixamo.bvh");
  worst = 0;
  for (size_t i = 0; i < read.positions.size(); ++i)
    worst = std::max<double>(worst, std::abs(read.positions[i] - expected.positions[i]));
  CHECK(worst < 1e-4);

  Rig unknown = fit.rig;
  unknown.joint_names[5] = "gizmo";  // left_elbow
  CHECK_THROWS_WITH(
      sbu_motion_from_bvh(parse_bvh(format_bvh(unknown, fit.animation), "odd.bvh"), "odd.bvh"),
      Catch::Contains("odd.bvh") && Catch::Contains("left_elbow") && Catch::Contains("gizmo"));
}

TEST_CASE("hostile BVH files: huge counts, deep hierarchies, overflowing numbers give errors",
          "[bvh][hostile]") {
  auto bvh = [](const std::string& channels, const std::string& frames, const std::string& time,
                const std::string& values, const std::string& offset = "0 0 0") {
    return "HIERARCHY\nROOT hips\n{\n OFFSET " + offset + "\n CHANNELS " + channels +
           "\n}\nMOTION\nFrames: " + frames + "\nFrame Time: " + time + "\n" + values + "\n";
  };
  // Each of these once crashed or allocated gigabytes; now: file, line and what is wrong.
  CHECK_THROWS_WITH(parse_bvh(bvh("1 Xrotation", "1e12", "0.1", "5"), "a.bvh"),
                    Catch::Contains("a.bvh:8") && Catch::Contains("Frames must be a whole number"));
  CHECK_THROWS_WITH(parse_bvh(bvh("1 Xrotation", "3000000000", "0.1", "5"), "a.bvh"),
                    Catch::Contains("Frames must be a whole number"));
  CHECK_THROWS_WITH(parse_bvh(bvh("0", "2000000000", "0.1", ""), "a.bvh"),
                    Catch::Contains("Frames must be a whole number"));
  CHECK_THROWS_WITH(parse_bvh(bvh("2.9 Xrotation Yrotation", "1", "0.1", "1 2"), "a.bvh"),
                    Catch::Contains("a.bvh:5") && Catch::Contains("CHANNELS count"));
  CHECK_THROWS_WITH(parse_bvh(bvh("1 Xrotation", "1", "1e-45", "5"), "a.bvh"),
                    Catch::Contains("a.bvh:9") && Catch::Contains("Frame Time"));
  CHECK_THROWS_WITH(parse_bvh(bvh("1 Xrotation", "1", "0.1", "5", "3e38 0 0"), "a.bvh"),
                    Catch::Contains("a.bvh:4") && Catch::Contains("-1e6 to 1e6"));
  CHECK_THROWS_WITH(parse_bvh(bvh("1 Xrotation", "1", "0.1", "5\n6"), "a.bvh"),
                    Catch::Contains("1 frames of 1 values") && Catch::Contains("has 2 values"));
  // 100,000 nested joints: an error, not a stack overflow.
  std::string deep = "HIERARCHY\nROOT j\n{\n OFFSET 0 0 0\n";
  for (int i = 0; i < 100000; ++i) deep += "JOINT j\n{\n OFFSET 0 1 0\n";
  CHECK_THROWS_WITH(parse_bvh(deep, "deep.bvh"),
                    Catch::Contains("deep.bvh") && Catch::Contains("deeper than 256"));
}

TEST_CASE("binary bytes in a BVH come back in the error as '?', never raw", "[bvh][hostile]") {
  const std::string junk = "\x01\x02\xff\xfe";
  for (const std::string& text :
       {"HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 1 " + junk + "Xrot\n}\n",
        "HIERARCHY\nROOT a\n{\nOFFSET 0 " + junk + " 0\n", "HIERARCHY\n" + junk + "\n"}) {
    try {
      parse_bvh(text, "junk.bvh");
      FAIL("parsed");
    } catch (const InputError& error) {
      const std::string message = error.what();
      INFO(message);
      CHECK_THAT(message, Catch::Contains("junk.bvh"));
      for (char c : message) CHECK(std::isprint(static_cast<unsigned char>(c)));
    }
  }
}

// three.js's BVHLoader (npm three, installed by scripts/setup.sh) reads our BVH files and,
// after its own forward kinematics, puts every joint where ours does, to 1e-4 m.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "datasets/sbu_reader.h"
#include "datasets/synthetic.h"
#include "exporters/bvh.h"
#include "retarget/humanoid_fit.h"
#include "tests/temp_dir.h"

using namespace reactgan;

namespace {

nlohmann::json three_js_positions(const std::string& bvh_path) {
  const std::string script = std::string(REACTGAN_SOURCE_DIR) + "/tools/bvh_positions.mjs";
  REQUIRE(std::filesystem::exists(std::string(REACTGAN_SOURCE_DIR) + "/tools/node_modules/three"));
  std::FILE* pipe = popen(("node " + script + " " + bvh_path + " 2>&1").c_str(), "r");
  REQUIRE(pipe);
  std::string output;
  char buffer[65536];
  size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) output.append(buffer, n);
  const int status = pclose(pipe);
  INFO(output.substr(0, 2000));
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 0);
  return nlohmann::json::parse(output);
}

// Largest distance between three.js's joint positions and ours, over all joints and frames.
double largest_difference(const Motion& motion, const std::string& bvh_path) {
  const IkResult fit = fit_humanoid(motion);
  write_bvh(bvh_path, fit.rig, fit.animation);
  const nlohmann::json three = three_js_positions(bvh_path);
  REQUIRE(three["joints"].get<std::vector<std::string>>() == fit.rig.joint_names);
  REQUIRE(three["positions"].size() == static_cast<size_t>(fit.animation.frames));
  CHECK(three["frame_time"].get<double>() == Approx(1.0 / motion.fps).epsilon(1e-6));
  double worst = 0;
  for (int f = 0; f < fit.animation.frames; ++f) {
    const std::vector<Eigen::Vector3f> ours = forward_kinematics(fit.rig, fit.animation, f);
    for (int j = 0; j < fit.rig.joint_count(); ++j) {
      const auto& p = three["positions"][f][j];
      const Eigen::Vector3d theirs(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
      worst = std::max(worst, (theirs - ours[j].cast<double>()).norm());
    }
  }
  return worst;
}

}  // namespace

TEST_CASE("three.js's BVHLoader puts every joint where our FK does, to 1e-4 m",
          "[exporters][bvh][threejs]") {
  TempDir dir;
  SynthOptions options;
  options.classes = {3, 8};  // kicks and punches: fast limbs, large angles
  for (const char* set : {"s01s02", "s03s04"})
    for (const Interaction& interaction :
         {synthesise_interaction(options, set, 3, 1), synthesise_interaction(options, set, 8, 2)})
      for (const Motion* motion : {&interaction.a, &interaction.b}) {
        const double worst = largest_difference(*motion, dir.file("clip.bvh"));
        INFO(set << " class " << interaction.label << ": largest difference " << worst << " m");
        CHECK(worst < 1e-4);
      }
  // And on a real SBU kick, when the data is here.
  const std::string sbu = std::string(REACTGAN_SOURCE_DIR) + "/../shared/data/sbu";
  if (std::filesystem::exists(sbu + "/s01s02/03/001/skeleton_pos.txt")) {
    const Interaction kick = read_sbu_file(sbu + "/s01s02/03/001/skeleton_pos.txt", 15.0f);
    CHECK(largest_difference(kick.a, dir.file("a.bvh")) < 1e-4);
    CHECK(largest_difference(kick.b, dir.file("b.bvh")) < 1e-4);
  }
}

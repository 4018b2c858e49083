// A user's rig: read through Assimp (glTF, and FBX/Collada converted by the assimp tool),
// mapped by name or a JSON override, and animated so that its joints follow the motion.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <fstream>

#include "core/error.h"
#include "core/skeleton.h"
#include "exporters/gltf_writer.h"
#include "retarget/rig_import.h"
#include "retarget/rig_retarget.h"
#include "tests/temp_dir.h"

using namespace reactgan;

namespace {
using Vec = Eigen::Vector3f;
using Quat = Eigen::Quaternionf;

// A Mixamo-style character in an A-pose: extra spine joints, clavicles, finger and toe
// joints the mapping does not use, and bind-pose rotations with each bone along its
// joint's local +Y and a twist of its own (as exported rigs have).
Rig mixamo_rig() {
  struct Joint {
    const char* name;
    int parent;
    Vec position;  // world, rest
  };
  const float c = std::cos(0.785f), s = std::sin(0.785f);
  std::vector<Joint> joints = {
      {"mixamorig:Hips", -1, {0, 1.0f, 0}},
      {"mixamorig:Spine", 0, {0, 1.1f, 0}},
      {"mixamorig:Spine1", 1, {0, 1.25f, 0.01f}},
      {"mixamorig:Spine2", 2, {0, 1.4f, 0}},
      {"mixamorig:Neck", 3, {0, 1.55f, 0}},
      {"mixamorig:Head", 4, {0, 1.65f, 0.02f}},
      {"mixamorig:HeadTop_End", 5, {0, 1.85f, 0.02f}},
      {"mixamorig:LeftShoulder", 3, {0.05f, 1.5f, 0}},
      {"mixamorig:LeftArm", 7, {0.18f, 1.48f, 0}},
      {"mixamorig:LeftForeArm", 8, {0.18f + 0.28f * c, 1.48f - 0.28f * s, 0}},
      {"mixamorig:LeftHand", 9, {0.18f + 0.53f * c, 1.48f - 0.53f * s, 0}},
      {"mixamorig:LeftHandIndex1", 10, {0.18f + 0.61f * c, 1.48f - 0.61f * s, 0}},
      {"mixamorig:RightShoulder", 3, {-0.05f, 1.5f, 0}},
      {"mixamorig:RightArm", 12, {-0.18f, 1.48f, 0}},
      {"mixamorig:RightForeArm", 13, {-0.18f - 0.28f * c, 1.48f - 0.28f * s, 0}},
      {"mixamorig:RightHand", 14, {-0.18f - 0.53f * c, 1.48f - 0.53f * s, 0}},
      {"mixamorig:RightHandIndex1", 15, {-0.18f - 0.61f * c, 1.48f - 0.61f * s, 0}},
      {"mixamorig:LeftUpLeg", 0, {0.1f, 0.95f, 0}},
      {"mixamorig:LeftLeg", 17, {0.1f, 0.52f, 0.01f}},
      {"mixamorig:LeftFoot", 18, {0.1f, 0.08f, 0}},
      {"mixamorig:LeftToeBase", 19, {0.1f, 0.02f, 0.12f}},
      {"mixamorig:RightUpLeg", 0, {-0.1f, 0.95f, 0}},
      {"mixamorig:RightLeg", 21, {-0.1f, 0.52f, 0.01f}},
      {"mixamorig:RightFoot", 22, {-0.1f, 0.08f, 0}},
      {"mixamorig:RightToeBase", 23, {-0.1f, 0.02f, 0.12f}},
  };
  const int n = static_cast<int>(joints.size());
  std::vector<Quat> world(n, Quat::Identity());
  for (int j = 0; j < n; ++j) {
    int child = -1;
    for (int k = n - 1; k > j; --k)
      if (joints[k].parent == j) child = k;
    const Vec bone = child < 0 ? Vec::UnitY() : Vec(joints[child].position - joints[j].position);
    world[j] =
        Quat::FromTwoVectors(Vec::UnitY(), bone) * Quat(Eigen::AngleAxisf(0.37f * j, Vec::UnitY()));
  }
  Rig rig;
  for (int j = 0; j < n; ++j) {
    const int p = joints[j].parent;
    rig.joint_names.push_back(joints[j].name);
    rig.parents.push_back(p);
    rig.offsets.push_back(
        p < 0 ? Vec::Zero()
              : Vec(world[p].conjugate() * (joints[j].position - joints[p].position)));
    rig.rest_rotations.push_back(p < 0 ? world[j] : world[p].conjugate() * world[j]);
    rig.end_sites.push_back(Vec::Zero());
  }
  return rig;
}

// Motion made by FK of the rig itself: the joints the mapping uses turn (swinging limbs,
// bending elbows and knees, a turning pelvis), the others stay in their rest pose.
RigAnimation known_motion(const Rig& rig, int frames) {
  RigAnimation animation;
  animation.fps = 15;
  animation.frames = frames;
  const std::vector<std::string> moving = {"Hips",        "Spine1",     "Neck",         "LeftArm",
                                           "LeftForeArm", "RightArm",   "RightForeArm", "LeftUpLeg",
                                           "LeftLeg",     "RightUpLeg", "RightLeg"};
  for (int f = 0; f < frames; ++f) {
    std::vector<Quat> local(rig.joint_count());
    for (int j = 0; j < rig.joint_count(); ++j) {
      local[j] = rig.rest_rotation(j);
      for (size_t m = 0; m < moving.size(); ++m)
        if (rig.joint_names[j] == "mixamorig:" + moving[m]) {
          const Vec axis = Vec(std::sin(1.7f * m), 0.6f, std::cos(2.3f * m)).normalized();
          local[j] = local[j] * Quat(Eigen::AngleAxisf(0.5f * std::sin(0.15f * f + m), axis));
        }
    }
    animation.rotations.push_back(local);
    animation.root_translation.push_back(Vec(0.3f * std::sin(0.1f * f), 1.0f, 2.0f + 0.02f * f));
  }
  return animation;
}

Motion sbu_positions(const UserRig& user, const RigAnimation& animation) {
  Motion motion(animation.frames, sbu::kJointCount, animation.fps);
  for (int f = 0; f < animation.frames; ++f) {
    const std::vector<Vec> positions = forward_kinematics(user.rig, animation, f);
    for (int s = 0; s < sbu::kJointCount; ++s) motion.at(f, s) = positions[user.sbu_to_rig[s]];
  }
  return motion;
}

std::string write_rig_glb(const TempDir& dir, const Rig& rig) {
  const std::string path = dir.file("character.glb");
  RigAnimation rest;
  write_gltf(path, {{"character", rig, rest, kColorB}}, true);
  return path;
}
}  // namespace

TEST_CASE("a Mixamo rig read from glTF is mapped by name and keeps its bind pose",
          "[retarget][rig]") {
  TempDir dir;
  const Rig source = mixamo_rig();
  const UserRig user = load_user_rig(write_rig_glb(dir, source));
  // The skeleton from the pelvis (Hips) down; mesh nodes are not joints.
  REQUIRE(user.rig.joint_count() == source.joint_count());
  CHECK(user.rig.joint_names[0] == "character_mixamorig:Hips");
  CHECK(user.unit_scale == 1.0f);
  CHECK(user.rig.joint_names[user.sbu_to_rig[sbu::kLeftShoulder]] == "character_mixamorig:LeftArm");
  CHECK(user.rig.joint_names[user.sbu_to_rig[sbu::kTorso]] == "character_mixamorig:Spine1");
  CHECK(user.rig.joint_names[user.sbu_to_rig[sbu::kRightKnee]] == "character_mixamorig:RightLeg");
  // Same rest pose: joint positions agree to 0.5 mm (float matrices through Assimp).
  const RestPose ours = rest_pose(source), theirs = rest_pose(user.rig);
  for (int j = 0; j < source.joint_count(); ++j)
    CHECK((ours.positions[j] - theirs.positions[j]).norm() < 5e-4f);
}

TEST_CASE("retargeting onto the user's rig puts its joints on the motion's, to 1 mm",
          "[retarget][rig]") {
  TempDir dir;
  const UserRig user = load_user_rig(write_rig_glb(dir, mixamo_rig()));
  const RigAnimation truth = known_motion(user.rig, 40);
  const Motion motion = sbu_positions(user, truth);
  const IkResult fit = retarget_to_rig(motion, user);
  INFO("mean error " << fit.mean_error_m << " m, max " << fit.max_error_m << " m");
  CHECK(fit.max_error_m < 0.001);
  CHECK(fit.rig.joint_count() == user.rig.joint_count());
  // Joints the mapping does not use keep their rest pose relative to their parent.
  const int toe = fit.rig.find("character_mixamorig:LeftToeBase");
  REQUIRE(toe >= 0);
  for (int f = 0; f < fit.animation.frames; ++f)
    CHECK(fit.animation.rotations[f][toe].angularDistance(user.rig.rest_rotation(toe)) < 1e-3f);
}

TEST_CASE("FBX and Collada rigs load too (converted by the assimp tool)", "[retarget][rig]") {
  TempDir dir;
  const std::string glb = write_rig_glb(dir, mixamo_rig());
  // Assimp 5.2 cannot read back its own binary FBX ("block offset is out of range"), so
  // the FBX is ASCII (-ffbxa); Blender, Maya and Unity write binary, which it reads.
  for (const auto& [extension, exporter] : {std::pair{"fbx", "fbxa"}, {"dae", "collada"}}) {
    const std::string converted = dir.file(std::string("character.") + extension);
    const std::string command = "assimp export " + glb + " " + converted + " -f" + exporter +
                                " > " + dir.file("assimp.log") + " 2>&1";
    REQUIRE(std::system(command.c_str()) == 0);
    const UserRig user = load_user_rig(converted);
    INFO(extension);
    CHECK(user.rig.joint_count() >= 25);
    const RigAnimation truth = known_motion(user.rig, 20);
    CHECK(retarget_to_rig(sbu_positions(user, truth), user).max_error_m < 0.001);
  }
}

TEST_CASE("a JSON joint map overrides the mapping - bad maps and rigs name the problem",
          "[retarget][rig]") {
  TempDir dir;
  Rig rig = mixamo_rig();
  for (std::string& name : rig.joint_names)
    if (name == "mixamorig:LeftForeArm") name = "elbow_bone_L";
  const std::string glb = write_rig_glb(dir, rig);
  // A joint no name table knows is found by where it is.
  const UserRig found = load_user_rig(glb);
  CHECK(found.rig.joint_names[found.sbu_to_rig[sbu::kLeftElbow]] == "character_elbow_bone_L");
  CHECK(found.mapped_by == "hierarchy and rest pose");
  // The map wins over what the hierarchy says.
  std::ofstream(dir.file("map.json")) << R"({"torso": "character_mixamorig:Spine2"})";
  const UserRig user = load_user_rig(glb, read_joint_map(dir.file("map.json")));
  CHECK(user.rig.joint_names[user.sbu_to_rig[sbu::kTorso]] == "character_mixamorig:Spine2");
  CHECK(user.mapped_by == "hierarchy and rest pose and your map");
  // A rig that is no humanoid, with names that say nothing: the error names the file, the
  // joints that are missing and the command that writes a map to edit.
  Rig snake;
  for (int j = 0; j < 4; ++j) {
    snake.joint_names.push_back("segment" + std::to_string(j));
    snake.parents.push_back(j - 1);
    snake.offsets.push_back(j ? Vec(0, 0, 0.5f) : Vec::Zero());
    snake.end_sites.push_back(Vec::Zero());
  }
  TempDir snake_dir;
  const std::string snake_glb = write_rig_glb(snake_dir, snake);
  CHECK_THROWS_WITH(load_user_rig(snake_glb),
                    Catch::Contains("character.glb") && Catch::Contains("left_elbow") &&
                        Catch::Contains("reactgan rig " + snake_glb + " --write-map"));
  std::ofstream(dir.file("typo.json")) << R"({"left_elbw": "character_elbow_bone_L"})";
  CHECK_THROWS_WITH(load_user_rig(glb, read_joint_map(dir.file("typo.json"))),
                    Catch::Contains("left_elbw"));
  std::ofstream(dir.file("bad.json")) << R"({"left_elbow": 3})";
  CHECK_THROWS_WITH(read_joint_map(dir.file("bad.json")), Catch::Contains("bad.json"));
  std::ofstream(dir.file("junk.fbx")) << "not a rig";
  CHECK_THROWS_AS(load_user_rig(dir.file("junk.fbx")), InputError);
  CHECK_THROWS_WITH(load_user_rig(dir.file("missing.glb")), Catch::Contains("missing.glb"));
}

TEST_CASE("a joint map whose number overflows is an error naming the file (found by fuzz_rig_map)",
          "[retarget][hostile]") {
  TempDir dir;
  const std::string path = dir.file("map.json");
  std::ofstream(path) << "1114111117e111111";
  CHECK_THROWS_WITH(read_joint_map(path), Catch::Contains("map.json") && Catch::Contains("JSON"));
}

TEST_CASE("a tiny .glb rig claiming gigabytes is refused before Assimp reads it",
          "[retarget][hostile]") {
  TempDir dir;
  const std::string path = dir.file("huge.glb");
  // "glTF", version 2, total length 0xFFFFFFF0, one JSON chunk of 0xFFFFFF00 bytes.
  const unsigned char bytes[22] = {'g',  'l',  'T',  'F',  2,    0,   0,   0,   0xF0, 0xFF, 0xFF,
                                   0xFF, 0x00, 0xFF, 0xFF, 0xFF, 'J', 'S', 'O', 'N',  '{',  '}'};
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes), sizeof bytes);
  CHECK_THROWS_WITH(load_user_rig(path, {}),
                    Catch::Contains("huge.glb") && Catch::Contains("declared length"));
}

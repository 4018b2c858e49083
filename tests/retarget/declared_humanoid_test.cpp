// A file's own humanoid declaration (VRM 1.0, VRM 0.x, glTF extras) decides the mapping:
// declared > structure > names, and `reactgan rig` can say which decided each joint.
#include <catch2/catch.hpp>
#include <cstring>
#include <fstream>
#include <functional>
#include <iterator>
#include <nlohmann/json.hpp>

#include "core/skeleton.h"
#include "exporters/gltf_writer.h"
#include "retarget/declared_humanoid.h"
#include "retarget/rig_import.h"
#include "retarget/skeleton_structure.h"
#include "tests/temp_dir.h"

using namespace reactgan;
using Json = nlohmann::json;

namespace {
using Vec = Eigen::Vector3f;

// A humanoid in a T-pose (+Y up, facing +Z) whose bones say nothing (bone0 ...) and whose
// feet have no toes: neither the structure (left from right) nor the names can map it.
// `vrm` gets each bone's VRM name.
SkeletonGraph anonymous_body(std::map<std::string, std::string>& vrm) {
  SkeletonGraph g;
  auto add = [&](const std::string& vrm_name, int parent, Vec at) {
    g.names.push_back("bone" + std::to_string(g.size()));
    g.parents.push_back(parent);
    g.positions.push_back(at);
    if (!vrm_name.empty()) vrm[vrm_name] = g.names.back();
    return g.size() - 1;
  };
  const int hips = add("hips", -1, {0, 1.0f, 0});
  const int spine = add("spine", hips, {0, 1.15f, 0});
  const int chest = add("chest", spine, {0, 1.35f, 0});
  const int neck = add("neck", chest, {0, 1.5f, 0});
  add("head", neck, {0, 1.6f, 0});
  for (const auto& [side, x] : {std::pair<std::string, float>{"left", 1}, {"right", -1}}) {
    int at = add(side + "Shoulder", chest, {0.05f * x, 1.45f, 0});
    at = add(side + "UpperArm", at, {0.18f * x, 1.45f, 0});
    at = add(side + "LowerArm", at, {0.45f * x, 1.45f, 0});
    at = add(side + "Hand", at, {0.7f * x, 1.45f, 0});
    add("", at, {0.78f * x, 1.45f, 0});
    at = add(side + "UpperLeg", hips, {0.1f * x, 0.95f, 0});
    at = add(side + "LowerLeg", at, {0.1f * x, 0.52f, 0});
    add(side + "Foot", at, {0.1f * x, 0.08f, 0});
  }
  return g;
}

// {"bone": node index} for the VRM names, as a file lists them.
std::map<std::string, int> node_indices(const SkeletonGraph& g,
                                        const std::map<std::string, std::string>& vrm) {
  std::map<std::string, int> out;
  for (const auto& [bone, name] : vrm)
    out[bone] = static_cast<int>(std::find(g.names.begin(), g.names.end(), name) - g.names.begin());
  return out;
}

Json nodes_of(const SkeletonGraph& g) {
  Json nodes = Json::array();
  for (const std::string& name : g.names) nodes.push_back({{"name", name}});
  return nodes;
}

Json vrm1(const SkeletonGraph& g, const std::map<std::string, std::string>& vrm) {
  Json bones = Json::object();
  for (const auto& [bone, node] : node_indices(g, vrm)) bones[bone] = {{"node", node}};
  return {{"nodes", nodes_of(g)},
          {"extensions",
           {{"VRMC_vrm", {{"specVersion", "1.0"}, {"humanoid", {{"humanBones", bones}}}}}}}};
}

// The .glb `path` holds, with `edit` applied to its JSON, written as `out`.
void edit_glb(const std::string& path, const std::string& out,
              const std::function<void(Json&)>& edit) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  uint32_t length = 0;
  std::memcpy(&length, bytes.data() + 12, 4);
  Json gltf = Json::parse(bytes.substr(20, length));
  edit(gltf);
  std::string text = gltf.dump();
  text.append((4 - text.size() % 4) % 4, ' ');
  const std::string rest = bytes.substr(20 + length);
  auto u32 = [](uint32_t value) { return std::string(reinterpret_cast<const char*>(&value), 4); };
  std::ofstream file(out, std::ios::binary);
  file << "glTF" << u32(2) << u32(static_cast<uint32_t>(12 + 8 + text.size() + rest.size()))
       << u32(static_cast<uint32_t>(text.size())) << "JSON" << text << rest;
}

}  // namespace

TEST_CASE("VRM 1.0, VRM 0.x and glTF extras declare the humanoid - bad entries are left out",
          "[retarget][declared]") {
  std::map<std::string, std::string> vrm;
  const SkeletonGraph g = anonymous_body(vrm);
  Json file = vrm1(g, vrm);
  // Entries that point nowhere: a node past the end, not a number, a name two nodes share.
  file["extensions"]["VRMC_vrm"]["humanoid"]["humanBones"]["jaw"] = {{"node", 999}};
  file["extensions"]["VRMC_vrm"]["humanoid"]["humanBones"]["leftEye"] = {{"node", "x"}};
  file["nodes"].push_back({{"name", "twin"}});
  file["nodes"].push_back({{"name", "twin"}});
  file["extensions"]["VRMC_vrm"]["humanoid"]["humanBones"]["rightEye"] = {
      {"node", file["nodes"].size() - 1}};
  const DeclaredHumanoid one = declared_humanoid_in_gltf(file.dump());
  CHECK(one.format == "VRM 1.0");
  CHECK(one.bones.size() == vrm.size());
  CHECK(one.bones.at("leftUpperArm") == vrm.at("leftUpperArm"));
  CHECK(one.bones.count("jaw") == 0);
  CHECK(one.bones.count("rightEye") == 0);

  Json old = {{"nodes", nodes_of(g)}};
  for (const auto& [bone, node] : node_indices(g, vrm))
    old["extensions"]["VRM"]["humanoid"]["humanBones"].push_back({{"bone", bone}, {"node", node}});
  const DeclaredHumanoid zero = declared_humanoid_in_gltf(old.dump());
  CHECK(zero.format == "VRM 0.x");
  CHECK(zero.bones == one.bones);

  Json extras = {{"nodes", nodes_of(g)}};
  for (const auto& [bone, node] : node_indices(g, vrm))
    extras["nodes"][node]["extras"]["humanBone"] = bone;
  CHECK(declared_humanoid_in_gltf(extras.dump()).bones == one.bones);
  CHECK(declared_humanoid_in_gltf(extras.dump()).format == "glTF extras");

  CHECK(declared_humanoid_in_gltf("[1, 2]").empty());
  CHECK(declared_humanoid_in_gltf("{\"nodes\": 5}").empty());
  CHECK(declared_humanoid_in_gltf("not json").empty());
}

TEST_CASE("declared > structure > names, and each joint says which decided it",
          "[retarget][declared]") {
  std::map<std::string, std::string> vrm;
  const SkeletonGraph g = anonymous_body(vrm);
  // Undeclared, this body cannot be mapped: no toes, no names.
  CHECK_THROWS_WITH(map_humanoid(g, "avatar.glb"), Catch::Contains("left or right"));

  const DeclaredJoints declared = declared_joints(declared_humanoid_in_gltf(vrm1(g, vrm).dump()));
  const HumanoidLayout layout = map_humanoid(g, "avatar.vrm", {}, declared);
  CHECK(layout.mapped_by == "declared by the file (VRM 1.0)");
  auto name_of = [&](int joint) { return g.names[layout.sbu_joints[joint]]; };
  CHECK(name_of(sbu::kLeftShoulder) == vrm.at("leftUpperArm"));
  CHECK(name_of(sbu::kLeftElbow) == vrm.at("leftLowerArm"));
  CHECK(name_of(sbu::kRightHand) == vrm.at("rightHand"));
  CHECK(name_of(sbu::kLeftKnee) == vrm.at("leftLowerLeg"));
  CHECK(name_of(sbu::kRightFoot) == vrm.at("rightFoot"));
  CHECK(name_of(sbu::kNeck) == vrm.at("neck"));
  CHECK(name_of(sbu::kTorso) == vrm.at("spine"));  // nearest halfway from hips to neck
  CHECK(g.names[layout.pelvis] == vrm.at("hips"));
  CHECK(layout.spine.size() == 3);  // hips, spine, chest
  for (int j = 0; j < sbu::kJointCount; ++j) CHECK(layout.joint_sources[j] == "declared");

  // Without a neck (optional in VRM), the head's parent is the neck, found from the structure.
  std::map<std::string, std::string> no_neck = vrm;
  no_neck.erase("neck");
  const HumanoidLayout headed = map_humanoid(
      g, "avatar.vrm", {}, declared_joints(declared_humanoid_in_gltf(vrm1(g, no_neck).dump())));
  CHECK(g.names[headed.sbu_joints[sbu::kNeck]] == vrm.at("neck"));
  CHECK(headed.joint_sources[sbu::kNeck] == "structure");

  // Your map overrides the declaration joint by joint.
  const HumanoidLayout yours =
      map_humanoid(g, "avatar.vrm", {{"left_hand", vrm.at("leftLowerArm")}}, declared);
  CHECK(yours.joint_sources[sbu::kLeftHand] == "your map");
  CHECK(yours.joint_sources[sbu::kLeftElbow] == "declared");
  CHECK(yours.mapped_by == "declared by the file (VRM 1.0) and your map");

  // A partial declaration (only the left hand) on a body the structure can map: that joint
  // from the file, the rest from the structure.
  SkeletonGraph toes = g;
  for (const char* foot : {"leftFoot", "rightFoot"}) {
    const int at = static_cast<int>(std::find(toes.names.begin(), toes.names.end(), vrm.at(foot)) -
                                    toes.names.begin());
    toes.names.push_back("toe" + std::to_string(at));
    toes.parents.push_back(at);
    toes.positions.push_back(toes.positions[at] + Vec(0, -0.06f, 0.14f));
  }
  DeclaredJoints partial;
  partial.format = "glTF extras";
  partial.sbu_joints.assign(sbu::kJointCount, "");
  // The hand's child (the fingertip's joint), which the structure would not take as the wrist.
  const int hand = static_cast<int>(std::find(g.names.begin(), g.names.end(), vrm.at("leftHand")) -
                                    g.names.begin());
  partial.sbu_joints[sbu::kLeftHand] = g.names[hand + 1];
  const HumanoidLayout mixed = map_humanoid(toes, "avatar.glb", {}, partial);
  CHECK(toes.names[mixed.sbu_joints[sbu::kLeftHand]] == g.names[hand + 1]);
  CHECK(mixed.joint_sources[sbu::kLeftHand] == "declared");
  CHECK(mixed.joint_sources[sbu::kRightHand] == "structure");
  CHECK(toes.names[mixed.sbu_joints[sbu::kRightHand]] == vrm.at("rightHand"));
  CHECK(mixed.mapped_by ==
        "hierarchy and rest pose, with joints declared by the file (glTF extras)");
}

TEST_CASE("a .vrm file loads as the binary glTF it is, mapped as it declares",
          "[retarget][declared]") {
  std::map<std::string, std::string> vrm;
  const SkeletonGraph g = anonymous_body(vrm);
  Rig rig;
  for (int i = 0; i < g.size(); ++i) {
    const int p = g.parents[i];
    rig.joint_names.push_back(g.names[i]);
    rig.parents.push_back(p);
    rig.offsets.push_back(p < 0 ? Vec::Zero() : Vec(g.positions[i] - g.positions[p]));
    rig.end_sites.push_back(Vec::Zero());
  }
  TempDir dir;
  write_gltf(dir.file("avatar.glb"), {{"c", rig, RigAnimation{}, kColorB}}, true);
  CHECK_THROWS_WITH(load_user_rig(dir.file("avatar.glb")), Catch::Contains("left or right"));
  edit_glb(dir.file("avatar.glb"), dir.file("avatar.vrm"), [&](Json& gltf) {
    Json bones = Json::object();
    for (size_t i = 0; i < gltf["nodes"].size(); ++i) {
      const std::string name = gltf["nodes"][i].value("name", "");
      for (const auto& [bone, node] : vrm)
        if (name == "c_" + node) bones[bone] = {{"node", i}};
    }
    gltf["extensionsUsed"].push_back("VRMC_vrm");
    gltf["extensions"]["VRMC_vrm"] = {{"specVersion", "1.0"},
                                      {"humanoid", {{"humanBones", bones}}}};
  });
  const UserRig user = load_user_rig(dir.file("avatar.vrm"));
  CHECK(user.mapped_by == "declared by the file (VRM 1.0)");
  CHECK(user.rig.joint_names[user.sbu_to_rig[sbu::kLeftElbow]] == "c_" + vrm.at("leftLowerArm"));
  CHECK(user.rig.joint_names[user.sbu_to_rig[sbu::kRightKnee]] == "c_" + vrm.at("rightLowerLeg"));
  REQUIRE(user.joint_sources.size() == sbu::kJointCount);
  CHECK(user.joint_sources[sbu::kHead] == "declared");
}

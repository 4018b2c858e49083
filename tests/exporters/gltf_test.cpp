#include <tiny_gltf.h>

#include <catch2/catch.hpp>

#include "datasets/synthetic.h"
#include "exporters/gltf_writer.h"
#include "exporters/stickman.h"
#include "retarget/humanoid_fit.h"
#include "tests/temp_dir.h"

using namespace reactgan;

TEST_CASE("glTF holds both characters with named skins, bind matrices and one animation",
          "[exporters][gltf]") {
  TempDir dir;
  SynthOptions options;
  const Interaction interaction = synthesise_interaction(options, "s01s02", 6, 0);
  const IkResult a = fit_humanoid(interaction.a), b = fit_humanoid(interaction.b);
  for (bool binary : {true, false}) {
    const std::string path = dir.file(binary ? "hug.glb" : "hug.gltf");
    write_gltf(path, {{"A", a.rig, a.animation, kColorA}, {"B", b.rig, b.animation, kColorB}},
               binary);
    tinygltf::Model model;
    tinygltf::TinyGLTF loader;
    std::string error, warning;
    const bool loaded = binary ? loader.LoadBinaryFromFile(&model, &error, &warning, path)
                               : loader.LoadASCIIFromFile(&model, &error, &warning, path);
    INFO(error);
    REQUIRE(loaded);
    REQUIRE(model.skins.size() == 2);
    CHECK(model.skins[0].name == "A");
    CHECK(model.skins[1].name == "B");
    for (const auto& skin : model.skins) {
      CHECK(skin.joints.size() == 16);
      CHECK(skin.inverseBindMatrices >= 0);
      CHECK(model.accessors[skin.inverseBindMatrices].count == 16);
    }
    CHECK(model.nodes[model.skins[1].joints[3]].name == "B_" + a.rig.joint_names[3]);
    REQUIRE(model.animations.size() == 1);
    CHECK(model.animations[0].channels.size() == 2 * (16 + 1));
    const auto& input = model.accessors[model.animations[0].samplers[0].input];
    REQUIRE(input.minValues.size() == 1);
    CHECK(input.maxValues[0] == Approx((interaction.a.frames - 1) / 15.0));
    // Every skinned node also has a mesh; materials carry the paper's colours.
    for (const auto& node : model.nodes)
      if (node.skin >= 0) CHECK(node.mesh >= 0);
    CHECK(model.materials[0].pbrMetallicRoughness.baseColorFactor[0] > 0.5);  // A red
    CHECK(model.materials[1].pbrMetallicRoughness.baseColorFactor[2] > 0.5);  // B blue
  }
}

TEST_CASE("every stickman triangle faces outwards (counter-clockwise, as its normals say)",
          "[exporters][gltf]") {
  const SkinnedMesh mesh =
      make_stickman(fit_humanoid(synthesise_interaction(SynthOptions{}, "s01s02", 3, 0).a).rig);
  int inward = 0;
  for (size_t i = 0; i < mesh.indices.size(); i += 3) {
    const Eigen::Vector3f &a = mesh.positions[mesh.indices[i]],
                          &b = mesh.positions[mesh.indices[i + 1]],
                          &c = mesh.positions[mesh.indices[i + 2]];
    const Eigen::Vector3f face = (b - a).cross(c - a);
    if (face.norm() < 1e-9f) continue;  // the poles' degenerate triangles
    const Eigen::Vector3f normal = mesh.normals[mesh.indices[i]] +
                                   mesh.normals[mesh.indices[i + 1]] +
                                   mesh.normals[mesh.indices[i + 2]];
    inward += face.dot(normal) <= 0;
  }
  CHECK(inward == 0);
}

// Rig files that would crash Assimp (its importers recurse over the node tree) are refused
// with an error naming the file; deep but bounded ones are read on a large stack.
#include <catch2/catch.hpp>
#include <fstream>
#include <string>

#include "core/error.h"
#include "retarget/rig_file_checks.h"
#include "retarget/rig_import.h"
#include "tests/temp_dir.h"

using namespace reactgan;

namespace {
// A glTF whose nodes form one chain `depth` deep.
std::string chain_gltf(int depth) {
  std::string nodes;
  for (int i = 0; i < depth; ++i)
    nodes += (i ? "," : "") + std::string("{\"name\":\"n") + std::to_string(i) +
             "\",\"translation\":[0,0.01,0]" +
             (i + 1 < depth ? ",\"children\":[" + std::to_string(i + 1) + "]" : "") + "}";
  return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[)" + nodes +
         "]}";
}
}  // namespace

TEST_CASE("rig files nested 100,000 deep are refused before Assimp reads them",
          "[retarget][hostile]") {
  TempDir dir;
  const int depth = 100'000;
  std::ofstream(dir.file("deep.gltf")) << chain_gltf(depth);
  CHECK_THROWS_WITH(load_user_rig(dir.file("deep.gltf")),
                    Catch::Contains("deep.gltf") && Catch::Contains("deeper than 10000"));
  {
    std::ofstream dae(dir.file("deep.dae"));
    dae << R"(<?xml version="1.0"?><COLLADA version="1.4.1"><library_visual_scenes><visual_scene id="s">)";
    for (int i = 0; i < depth; ++i) dae << "<node id=\"n" << i << "\" type=\"JOINT\">";
    for (int i = 0; i < depth; ++i) dae << "</node>";
    dae << "</visual_scene></library_visual_scenes></COLLADA>";
  }
  CHECK_THROWS_WITH(load_user_rig(dir.file("deep.dae")),
                    Catch::Contains("deep.dae") && Catch::Contains("deeper than 10000"));
  {
    std::ofstream bvh(dir.file("deep.bvh"));
    bvh << "HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\n";
    for (int i = 0; i < depth; ++i) bvh << "JOINT j" << i << "\n{\nOFFSET 0 1 0\n";
    bvh << std::string(depth + 1, '}') << "\nMOTION\n";
  }
  CHECK_THROWS_WITH(load_user_rig(dir.file("deep.bvh")),
                    Catch::Contains("deep.bvh") && Catch::Contains("deeper than 10000"));
  {
    std::ofstream fbx(dir.file("many.fbx"));
    fbx << "; FBX 7.4.0 project file\nObjects:  {\n";
    for (long i = 0; i <= kMaxFbxModels; ++i) fbx << "\tModel: " << i << ", \"Model::n\" {\n\t}\n";
    fbx << "}\n";
  }
  CHECK_THROWS_WITH(load_user_rig(dir.file("many.fbx")),
                    Catch::Contains("many.fbx") && Catch::Contains("more than 200000 models"));
}

TEST_CASE("glTF node trees with a cycle or a stray child index are refused; 9,000 deep is read",
          "[retarget][hostile]") {
  TempDir dir;
  std::ofstream(dir.file("cycle.gltf"))
      << R"({"asset":{"version":"2.0"},"nodes":[{"children":[1]},{"children":[2]},{"children":[1]}]})";
  CHECK_THROWS_WITH(check_rig_file(dir.file("cycle.gltf")), Catch::Contains("cycle.gltf"));
  std::ofstream(dir.file("loop.gltf"))
      << R"({"asset":{"version":"2.0"},"nodes":[{"children":[1]},{"children":[0]}]})";
  CHECK_THROWS_WITH(check_rig_file(dir.file("loop.gltf")), Catch::Contains("loop.gltf"));
  std::ofstream(dir.file("stray.gltf"))
      << R"({"asset":{"version":"2.0"},"nodes":[{"children":[7]}]})";
  CHECK_THROWS_WITH(check_rig_file(dir.file("stray.gltf")),
                    Catch::Contains("stray.gltf") && Catch::Contains("not a node"));
  // Deep but within bounds: Assimp reads it (on its large stack) and the mapping says why
  // a chain is no humanoid, instead of the process dying.
  std::ofstream(dir.file("deep.gltf")) << chain_gltf(9'000);
  CHECK_THROWS_WITH(load_user_rig(dir.file("deep.gltf")),
                    Catch::Contains("deep.gltf") && Catch::Contains("cannot map"));
}

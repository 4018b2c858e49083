// Rig files that would crash Assimp (its importers recurse over the node tree) are refused
// with an error naming the file; deep but bounded ones are read on a large stack.
#include <catch2/catch.hpp>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "core/error.h"
#include "datasets/synthetic.h"
#include "exporters/bvh.h"
#include "retarget/humanoid_fit.h"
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

TEST_CASE("glTF node trees with a cycle or a stray child index are refused - 9,000 deep is read",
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

TEST_CASE("a rig whose transforms are huge or broken is refused, never written as NaN",
          "[retarget][hostile]") {
  TempDir dir;
  const Interaction shake = synthesise_interaction(SynthOptions{}, "s01s02", 5, 0);
  const IkResult fit = fit_humanoid(shake.b);
  write_bvh(dir.file("b.bvh"), fit.rig, fit.animation);
  CHECK_NOTHROW(load_user_rig(dir.file("b.bvh")));
  std::ifstream in(dir.file("b.bvh"));
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // The left elbow's offset at 1e30 (a node matrix of 1e38 in a glTF does the same).
  const size_t joint = text.find("left_elbow");
  REQUIRE(joint != std::string::npos);
  const size_t offset = text.find("OFFSET", joint);
  const size_t line_end = text.find('\n', offset);
  for (const char* values : {"OFFSET 1e30 0 0", "OFFSET 0 3e38 3e38"}) {
    INFO(values);
    std::ofstream(dir.file("huge.bvh")) << text.substr(0, offset) + values + text.substr(line_end);
    CHECK_THROWS_WITH(load_user_rig(dir.file("huge.bvh")),
                      Catch::Contains("huge.bvh") &&
                          (Catch::Contains("beyond 10,000 km") || Catch::Contains("broken")));
  }
}

TEST_CASE("the depth and count checks parse the formats' structure, not count text",
          "[retarget][hostile]") {
  TempDir dir;
  const int depth = 100'000;
  // Collada: markup inside a processing instruction, a comment or CDATA closes nothing (it
  // drove the nesting counter negative, and Assimp overflowed its 1 GB stack).
  std::string closes;  // as many closing tags as there are nodes below: the old counter's 0
  for (int i = 0; i < depth; ++i) closes += "</a>";
  for (const std::string& hiding :
       std::vector<std::string>{"<?x " + closes + "?>", "<![CDATA[" + closes + "]]>",
                                "<asset note=\"" + closes + "\" other='>'/>"}) {
    std::ofstream dae(dir.file("hidden.dae"));
    dae << R"(<?xml version="1.0"?><COLLADA version="1.4.1">)" << hiding;
    for (int i = 0; i < depth; ++i) dae << "<node id=\"n" << i << "\">";
    for (int i = 0; i < depth; ++i) dae << "</node>";
    dae << "</COLLADA>";
    dae.close();
    CHECK_THROWS_WITH(load_user_rig(dir.file("hidden.dae")),
                      Catch::Contains("hidden.dae") && Catch::Contains("deeper than 10000"));
  }
  {
    std::ofstream dae(dir.file("closing.dae"));
    dae << "<COLLADA></a></a></a><node><node></node></node></COLLADA>";
  }
  CHECK_THROWS_WITH(load_user_rig(dir.file("closing.dae")), Catch::Contains("malformed XML"));
  // Stray bytes in an index list (fuzz_rig_file: Assimp then allocated 23 GB) are not XML.
  {
    std::ofstream dae(dir.file("bytes.dae"), std::ios::binary);
    dae << "<COLLADA>\n<p>0 1 2 " << std::string(14, '\xa4') << "3 4</p>\n</COLLADA>";
  }
  CHECK_THROWS_WITH(load_user_rig(dir.file("bytes.dae")),
                    Catch::Contains("bytes.dae:2") && Catch::Contains("not XML text"));
  {
    std::ofstream dae(dir.file("utf8.dae"), std::ios::binary);
    dae << "<COLLADA><node name=\"K\xc3\xb6rper\"/></COLLADA>";  // UTF-8 is XML text
  }
  CHECK_THROWS_WITH(load_user_rig(dir.file("utf8.dae")), !Catch::Contains("not XML text"));
  // ASCII FBX with every Model record on one line is counted all the same.
  {
    std::ofstream fbx(dir.file("one-line.fbx"));
    fbx << "; FBX 7.4.0 project file\nObjects:  {";
    for (long i = 0; i <= kMaxFbxModels; ++i) fbx << " Model: " << i << ", \"Model::n\" { }";
    fbx << "}\n";
  }
  CHECK_THROWS_WITH(load_user_rig(dir.file("one-line.fbx")),
                    Catch::Contains("one-line.fbx") && Catch::Contains("more than 200000 models"));
  // Binary FBX records nested 100,000 deep (each the parent of the next).
  std::string binary = std::string("Kaydara FBX Binary  ") + '\0' + "\x1a" + '\0';
  const uint32_t version = 7400;
  binary.append(reinterpret_cast<const char*>(&version), 4);
  // Record i: a 13-byte header and a one-letter name, no properties; its children (record
  // i + 1) and their closing null record (13 bytes) before its end.
  const size_t headers_end = binary.size() + static_cast<size_t>(depth) * 14;
  for (int i = 0; i < depth; ++i) {
    const uint32_t end =
        static_cast<uint32_t>(headers_end + 13 * static_cast<size_t>(depth - 1 - i));
    const uint32_t zero = 0;
    binary.append(reinterpret_cast<const char*>(&end), 4);
    binary.append(reinterpret_cast<const char*>(&zero), 4);
    binary.append(reinterpret_cast<const char*>(&zero), 4);
    binary += '\x01';
    binary += 'N';
  }
  binary += std::string(static_cast<size_t>(depth) * 13, '\0');  // the null records
  std::ofstream(dir.file("nested.fbx"), std::ios::binary) << binary;
  CHECK_THROWS_WITH(load_user_rig(dir.file("nested.fbx")),
                    Catch::Contains("nested.fbx") && Catch::Contains("deeper than 10000"));
}

TEST_CASE("a rig file that crashes Assimp's importer is an error about the file, not a crash",
          "[retarget][hostile]") {
  TempDir dir;
  // fuzz_rig_file's find: one index of an ASCII FBX's skin changed (238 -> 382) and
  // Debian's Assimp aborts in an ai_assert. It now aborts in the child that reads rigs.
  std::ifstream seed(std::string(REACTGAN_SOURCE_DIR) + "/fuzz/corpus/rig_file/three_frames_fbx",
                     std::ios::binary);
  std::string fbx((std::istreambuf_iterator<char>(seed)), std::istreambuf_iterator<char>());
  REQUIRE(fbx.size() > 1000);
  fbx.erase(0, 1);  // the fuzz input's format byte
  const size_t at = fbx.find("237,238,239\n");
  REQUIRE(at != std::string::npos);
  std::ofstream(dir.file("good.fbx"), std::ios::binary) << fbx;
  CHECK_NOTHROW(load_user_rig(dir.file("good.fbx")));
  fbx.replace(at, 11, "237,382,239");
  std::ofstream(dir.file("abort.fbx"), std::ios::binary) << fbx;
  CHECK_THROWS_WITH(load_user_rig(dir.file("abort.fbx")),
                    Catch::Contains("abort.fbx") && Catch::Contains("Assimp's importer"));
  CHECK_NOTHROW(load_user_rig(dir.file("good.fbx")));  // this process is fine
}

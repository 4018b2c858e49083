// EXR joint textures and attention maps: float32, exact, self-describing.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "exporters/exr.h"
#include "tests/temp_dir.h"

using namespace reactgan;

TEST_CASE("a joint texture stores every position exactly, joints across and frames down",
          "[exporters][exr]") {
  Motion motion(7, 3, 30.0f);
  for (size_t i = 0; i < motion.positions.size(); ++i)
    motion.positions[i] = 0.001234567f * static_cast<float>(i * i) - 1.5f;  // not half-exact
  TempDir dir;
  const std::string path = dir.file("character_A.exr");
  write_joint_texture_exr(path, motion, {"pelvis", "torso", "neck"});
  const ExrImage image = read_exr(path);
  CHECK(image.width == 3);
  CHECK(image.height == 7);
  CHECK(image.channels.size() == 3);
  CHECK(image.string_attributes.at("reactgan:joints") == "pelvis,torso,neck");
  CHECK(image.frames_per_second == Approx(30.0));
  // Pixel (x = joint 2, y = frame 5) holds that joint's xyz in R, G, B.
  CHECK(image.channels.at("R")[5 * 3 + 2] == motion.at(5, 2).x());
  CHECK(image.channels.at("G")[5 * 3 + 2] == motion.at(5, 2).y());
  CHECK(image.channels.at("B")[5 * 3 + 2] == motion.at(5, 2).z());
  const Motion back = motion_from_joint_texture(image, path);
  CHECK(back.positions == motion.positions);  // float32: bit-exact, no half rounding
  CHECK(back.fps == 30.0f);
  // Nothing but the file itself is left behind (temp + rename).
  CHECK(std::distance(std::filesystem::directory_iterator(dir.path()),
                      std::filesystem::directory_iterator()) == 1);
}

TEST_CASE("an attention map is a float image, A's frames across and B's down", "[exporters][exr]") {
  const int frames = 4;
  std::vector<float> weights(frames * frames);
  for (int t = 0; t < frames; ++t)
    for (int s = 0; s < frames; ++s) weights[t * frames + s] = 0.1f * t + 0.01f * s + 1e-5f;
  TempDir dir;
  write_attention_exr(dir.file("attention.exr"), weights, frames);
  const ExrImage image = read_exr(dir.file("attention.exr"));
  CHECK(image.width == frames);
  CHECK(image.height == frames);
  CHECK(image.channels.at("Y") == weights);
}

TEST_CASE("a bad EXR names the file", "[exporters][exr]") {
  TempDir dir;
  CHECK_THROWS_WITH(read_exr(dir.file("missing.exr")), Catch::Contains("missing.exr"));
  std::ofstream(dir.file("text.exr")) << "not an image";
  CHECK_THROWS_AS(read_exr(dir.file("text.exr")), InputError);
  CHECK_THROWS_WITH(read_exr(dir.file("text.exr")), Catch::Contains("text.exr"));
  // A motion without frames is refused before anything is written.
  CHECK_THROWS_AS(write_joint_texture_exr(dir.file("empty.exr"), Motion(), {}), InputError);
  CHECK_FALSE(std::filesystem::exists(dir.file("empty.exr")));
}

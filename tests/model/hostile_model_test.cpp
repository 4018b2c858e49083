// Hostile model files: wrapping byte ranges, overflowing shapes, NaN weights, wrong metadata
// types and impossible sizes are errors that name the file, never a crash or a NaN output.
#include <cmath>
#include <fstream>
#include <limits>

#include "core/error.h"
#include "model/runtime/runtime_generator.h"
#include "model/runtime/safetensors.h"
#include "model/train/generator_io.h"
#include "tests/temp_dir.h"

// After the LibTorch headers: c10's logging defines a CHECK macro of its own.
#include <catch2/catch.hpp>

using namespace reactgan;

namespace {
// A file with one header, as given, and 16 bytes of data.
void write_raw(const std::string& path, const std::string& header) {
  std::string bytes(8, '\0');
  const uint64_t length = header.size();
  for (int i = 0; i < 8; ++i) bytes[i] = static_cast<char>((length >> (8 * i)) & 0xff);
  bytes += header + std::string(16, '\0');
  std::ofstream(path, std::ios::binary) << bytes;
}
}  // namespace

TEST_CASE("safetensors: wrapping offsets, overflowing shapes, NaN weights, bad metadata",
          "[model][hostile]") {
  TempDir dir;
  const std::string path = dir.file("bad.safetensors");
  write_raw(path, R"({"w":{"dtype":"F32","shape":[2],"data_offsets":[18446744073709551612,4]}})");
  CHECK_THROWS_WITH(read_safetensors(path), Catch::Contains(path) && Catch::Contains("'w'"));
  write_raw(path, R"({"w":{"dtype":"F32","shape":[4611686018427387904,4],"data_offsets":[0,16]}})");
  CHECK_THROWS_WITH(read_safetensors(path),
                    Catch::Contains(path) && Catch::Contains("more values than the file"));
  write_raw(path, R"({"w":{"dtype":"F32","shape":[-4],"data_offsets":[0,16]}})");
  CHECK_THROWS_AS(read_safetensors(path), InputError);
  write_raw(path, R"({"__metadata__":{"config":5}})");
  CHECK_THROWS_WITH(read_safetensors(path), Catch::Contains("metadata 'config' is not a string"));

  SafetensorsFile file;
  file.tensors["w"] = {{2}, {1.0f, std::numeric_limits<float>::quiet_NaN()}};
  write_safetensors(path, file);
  CHECK_THROWS_WITH(read_safetensors(path), Catch::Contains("NaN, infinite"));
  // Finite but absurd (an output bias of 3e38 made B infinite, and AFD NaN).
  file.tensors["w"] = {{2}, {1.0f, 3e38f}};
  write_safetensors(path, file);
  CHECK_THROWS_WITH(read_safetensors(path), Catch::Contains("beyond 1e6"));
}

TEST_CASE("a model config with a negative look-ahead or huge sizes is refused",
          "[model][hostile]") {
  TempDir dir;
  torch::manual_seed(1);
  ModelConfig config = preset_config("tiny");
  config.class_ids = {3, 8};
  ReactionGenerator generator(config);
  const std::string path = dir.file("g.safetensors");
  save_generator_safetensors(generator, path);
  SafetensorsFile file = read_safetensors(path);
  for (const char* bad : {R"("lookahead": -3)", R"("decoder_units": 1000000000)"}) {
    INFO(bad);
    std::string json = file.metadata["config"];
    const std::string key = std::string(bad).substr(0, std::string(bad).find(':'));
    const size_t at = json.find(key);
    REQUIRE(at != std::string::npos);
    const size_t end = json.find_first_of(",\n}", at);
    SafetensorsFile changed = file;
    changed.metadata["config"] = json.substr(0, at) + bad + json.substr(end);
    write_safetensors(path, changed);
    CHECK_THROWS_WITH(runtime::RuntimeGenerator::load(path), Catch::Contains(path));
  }
}

TEST_CASE("a causal model whose look-ahead is INT_MAX reacts without overflowing",
          "[model][hostile]") {
  TempDir dir;
  torch::manual_seed(2);
  ModelConfig config = preset_config("tiny");
  config.class_ids = {3, 8};
  config.causal = true;
  config.lookahead = std::numeric_limits<int>::max();  // t + lookahead + 1 wrapped in int
  ReactionGenerator generator(config);
  const std::string path = dir.file("g.safetensors");
  save_generator_safetensors(generator, path);
  const runtime::RuntimeGenerator model = runtime::RuntimeGenerator::load(path);
  const int frames = 12;
  std::vector<float> a(static_cast<size_t>(frames) * 45, 0.1f);
  const std::vector<float> b = model.forward(a.data(), frames);
  REQUIRE(b.size() == a.size());
  for (float value : b) CHECK(std::isfinite(value));
}

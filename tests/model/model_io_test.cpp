#include <catch2/catch.hpp>
#include <fstream>

#include "core/error.h"
#include "model/runtime/model_config.h"
#include "model/runtime/safetensors.h"
#include "tests/temp_dir.h"

using namespace reactgan;

TEST_CASE("safetensors round trip with metadata, in the standard layout", "[model][io]") {
  TempDir dir;
  SafetensorsFile file;
  file.tensors["b.weight"] = {{2, 3}, {1, 2, 3, 4, 5, 6}};
  file.tensors["a.bias"] = {{2}, {-1.5f, 0.25f}};
  file.metadata["config"] = "{\"x\": 1}";
  const std::string path = dir.file("g.safetensors");
  write_safetensors(path, file);
  const SafetensorsFile read = read_safetensors(path);
  CHECK(read.tensors.at("b.weight").shape == std::vector<int64_t>{2, 3});
  CHECK(read.tensors.at("b.weight").values == file.tensors.at("b.weight").values);
  CHECK(read.tensors.at("a.bias").values == file.tensors.at("a.bias").values);
  CHECK(read.metadata.at("config") == "{\"x\": 1}");
  // The header: 8-byte little-endian length, then JSON with dtype/shape/data_offsets.
  const std::string bytes = encode_safetensors(file);
  uint64_t length = 0;
  for (int i = 0; i < 8; ++i) length |= uint64_t(static_cast<unsigned char>(bytes[i])) << (8 * i);
  const std::string header = bytes.substr(8, length);
  CHECK_THAT(header,
             Catch::Contains("\"dtype\":\"F32\"") && Catch::Contains("\"data_offsets\":[0,8]"));
  CHECK(bytes.size() == 8 + length + 8 * 4);
}

TEST_CASE("a truncated safetensors file is an error naming it", "[model][io]") {
  TempDir dir;
  SafetensorsFile file;
  file.tensors["w"] = {{4}, {1, 2, 3, 4}};
  std::string bytes = encode_safetensors(file);
  bytes.resize(bytes.size() - 4);
  const std::string path = dir.file("cut.safetensors");
  std::ofstream(path, std::ios::binary) << bytes;
  CHECK_THROWS_WITH(read_safetensors(path),
                    Catch::Contains("cut.safetensors") && Catch::Contains("byte range"));
  CHECK_THROWS_AS(read_safetensors(dir.file("none.safetensors")), InputError);
}

TEST_CASE("model config presets and JSON round trip", "[model][io]") {
  CHECK(preset_config("sbu").part_units == 40);
  CHECK(preset_config("sbu").decoder_units == 200);
  CHECK(preset_config("hhoi").part_units == 60);
  CHECK(preset_config("hhoi").decoder_units == 300);
  CHECK(preset_config("2c").part_units == 200);
  CHECK(preset_config("2c").decoder_units == 1000);
  CHECK_THROWS_AS(preset_config("huge"), InputError);
  ModelConfig config = preset_config("hhoi");
  config.class_ids = {3, 8};
  config.continuity_k = 3;
  config.multiclass = false;
  const ModelConfig back = ModelConfig::from_json(config.to_json(), "test");
  CHECK(back.to_json() == config.to_json());
  CHECK(back.class_index(8) == 1);
  CHECK(back.class_index(5) == -1);
  CHECK(config.alpha == 0.01f);
  CHECK(config.beta == 0.01f);
  CHECK(config.gamma == 1.0f);
  CHECK_THROWS_WITH(
      ModelConfig::from_json(R"({"generator": "part", "part_units": "many"})", "m/config.json"),
      Catch::Contains("m/config.json") && Catch::Contains("part_units"));
  // What is no model's config, and numbers a model cannot be built from, each named.
  std::string far_start = R"({"generator": "part", "default_start": [1e38)";
  for (int i = 1; i < 45; ++i) far_start += ", 0";
  far_start += "]}";
  for (const auto& [text, expected] : std::vector<std::pair<std::string, std::string>>{
           {"[]", "not a reactgan model config"},
           {"42", "not a reactgan model config"},
           {"{}", "not a reactgan model config"},
           {R"({"generator": "part", "decoder_units": 100000})", "over 100 million weights"},
           {R"({"generator": "part", "decoder_units": 200.7})", "expected a whole number"},
           {R"({"generator": "part", "causal": 1})", "expected true or false"},
           {R"({"generator": "part", "decoder_units": 8589934792})", "out of range"},
           {R"({"generator": "part", "class_ids": [3, 1.4e77]})", "expected a whole number"},
           {R"({"generator": "part", "gamma": 1e39})", "expected a finite number"},
           {R"({"generator": "part", "ema_decay": 2})", "ema_decay"},
           {R"({"generator": "part", "dropout": 2})", "dropout"},
           {R"({"generator": "part", "encoder_motion_gain": 0})", "encoder_motion_gain"},
           {R"({"generator": "part", "learning_rate": -0.001})", "learning_rate"},
           {far_start, "beyond 100 m"},
           {R"({"generator": "part", "gamma": 1e30})", "loss weights"}}) {
    INFO(text);
    CHECK_THROWS_WITH(ModelConfig::from_json(text, "m/config.json"),
                      Catch::Contains("m/config.json") && Catch::Contains(expected));
  }
  CHECK_THROWS_WITH(ModelConfig::from_json("{\"generator\": \"gru\"}", "c.json"),
                    Catch::Contains("seq2seq"));
}

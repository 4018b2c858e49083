// The Eigen runtime against LibTorch on the same weights.
#include <filesystem>
#include "core/error.h"

#include "core/normalisation.h"
#include "datasets/sbu_reader.h"
#include "datasets/synthetic.h"
#include "model/runtime/runtime_generator.h"
#include "model/runtime/streaming_reactor.h"
#include "model/train/batch.h"
#include "model/train/generator_io.h"
#include "tests/model/runtime_compare.h"
#include "tests/temp_dir.h"

// After the LibTorch headers: c10's logging defines a CHECK macro of its own.
#include <catch2/catch.hpp>

using namespace reactgan;
using reactgan::testing::max_difference;

namespace {
ModelConfig config_for(const std::string& generator, bool causal = false, float prior = 0,
                       float motion_gain = 1) {
  ModelConfig config = preset_config("sbu");  // real sizes: 40 per part, 200 decoder
  config.generator = generator;
  config.causal = causal;
  config.lookahead = causal ? 2 : 0;
  config.attention_prior = prior;
  config.encoder_motion_gain = motion_gain;
  config.class_ids = {3, 4, 5, 7, 8};
  return config;
}

}  // namespace

TEST_CASE("the Eigen runtime matches LibTorch to 1e-5 m on random and synthetic inputs",
          "[runtime]") {
  TempDir dir;
  SynthOptions options;
  Interaction real = synthesise_interaction(options, "s02s03", 8, 0);
  normalise(real);
  for (const char* variant : {"part_attentive", "part", "seq2seq"}) {
    // Offline, causal, offline with a prior on time, offline with A's motion amplified.
    for (int mode = 0; mode < 4; ++mode) {
      const bool causal = mode == 1;
      const float prior = mode == 2 ? 2.0f : 0.0f, gain = mode == 3 ? 4.0f : 1.0f;
      if ((mode == 1 || mode == 2) && std::string(variant) != "part_attentive") continue;
      INFO(variant << (causal ? " causal" : "") << (prior > 0 ? " with a prior" : "")
                   << (gain != 1 ? " with a motion gain" : ""));
      torch::manual_seed(5);
      ReactionGenerator generator(config_for(variant, causal, prior, gain));
      generator->eval();
      const std::string path =
          dir.file(std::string(variant) + std::to_string(mode) + ".safetensors");
      save_generator_safetensors(generator, path);
      const runtime::RuntimeGenerator runtime = runtime::RuntimeGenerator::load(path);
      torch::NoGradGuard no_grad;

      // Random inputs, batch of three.
      const int frames = 40;
      const torch::Tensor a = torch::randn({3, frames, 45}) * 0.5;
      const GeneratorOutput expected =
          generator->forward(a, torch::ones({3, frames}), torch::full({3}, frames, torch::kLong));
      std::vector<const float*> inputs;
      const torch::Tensor contiguous = a.contiguous();
      for (int k = 0; k < 3; ++k) inputs.push_back(contiguous[k].data_ptr<float>());
      std::vector<float> attention;
      const auto out = runtime.forward(inputs, frames, &attention);
      for (int k = 0; k < 3; ++k) CHECK(max_difference(expected.poses[k], out[k]) <= 1e-5f);
      // Few clips take the split decoder weights, many the fused ones: the same B either way.
      const auto fused = runtime.forward(std::vector<const float*>(8, inputs[0]), frames);
      for (const auto& b : fused) CHECK(max_difference(expected.poses[0], b) <= 1e-5f);
      if (expected.attention.defined())
        CHECK(max_difference(expected.attention[0], attention) <= 1e-6f);

      // A synthetic interaction, and a real SBU one when the data is here.
      std::vector<Interaction> samples = {real};
      const char* env = std::getenv("REACTGAN_SBU_DIR");
      const std::string sbu = std::string(env && *env ? env : REACTGAN_DEFAULT_SBU_DIR) +
                              "/s01s02/08/001/skeleton_pos.txt";
      if (std::filesystem::exists(sbu)) {
        samples.push_back(read_sbu_file(sbu, 15.0f));
        normalise(samples.back());
      }
      for (const Interaction& sample : samples) {
        const Batch batch = make_input_batch(sample.a);
        const torch::Tensor poses = generator->forward(batch.a, batch.mask, batch.lengths).poses;
        CHECK(max_difference(poses[0],
                             runtime.forward(sample.a.positions.data(), sample.a.frames)) <= 1e-5f);
      }
    }
  }
}

TEST_CASE("streaming gives the causal model's offline output frame by frame", "[runtime]") {
  TempDir dir;
  SynthOptions options;
  const Interaction world = synthesise_interaction(options, "s01s02", 5, 0);
  const NormalisingTransform transform = normalising_transform(world.a);
  const Motion a = apply_transform(transform, world.a);
  for (float gain : {1.0f, 4.0f}) {  // A as it is, and A's motion amplified for the encoder
    INFO("motion gain " << gain);
    torch::manual_seed(9);
    // With a prior on time, which the streaming reactor must apply at the step it decodes.
    ReactionGenerator generator(config_for("part_attentive", true, 3.0f, gain));
    const std::string path = dir.file("streaming.safetensors");
    save_generator_safetensors(generator, path);
    const runtime::RuntimeGenerator runtime = runtime::RuntimeGenerator::load(path);
    const std::vector<float> offline = runtime.forward(a.positions.data(), a.frames);

    runtime::StreamingReactor reactor(runtime);
    std::vector<std::vector<float>> streamed;
    for (int f = 0; f < world.a.frames; ++f) {
      auto b = reactor.push(&world.a.positions[static_cast<size_t>(f) * 45]);
      CHECK(b.has_value() == (f >= 2));  // a look-ahead of two frames
      if (b) streamed.push_back(*b);
    }
    for (auto& b : reactor.finish()) streamed.push_back(b);
    REQUIRE(streamed.size() == static_cast<size_t>(world.a.frames));
    const float worst = testing::streamed_vs_offline(streamed, offline, transform);
    CHECK(worst <= 2e-5f);
  }

  torch::manual_seed(9);
  ReactionGenerator offline_only(config_for("part_attentive", false));
  save_generator_safetensors(offline_only, dir.file("offline.safetensors"));
  const runtime::RuntimeGenerator whole =
      runtime::RuntimeGenerator::load(dir.file("offline.safetensors"));
  CHECK_THROWS_WITH(runtime::StreamingReactor(whole), Catch::Contains("sbu_streaming"));
}

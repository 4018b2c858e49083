// B's start state: the decoder starts from B's first pose, optionally decoding each frame
// as a step from the previous one; the Eigen runtime and the streaming reactor agree.
#include <filesystem>

#include "core/body_size.h"
#include "core/normalisation.h"
#include "datasets/synthetic.h"
#include "model/runtime/runtime_generator.h"
#include "model/runtime/streaming_reactor.h"
#include "model/train/batch.h"
#include "model/train/generator_io.h"
#include "model/train/losses.h"
#include "model/train/reaction_model.h"
#include "model/train/trainer.h"
#include "tests/model/runtime_compare.h"
#include "tests/temp_dir.h"

// After the LibTorch headers: c10's logging defines a CHECK macro of its own.
#include <catch2/catch.hpp>

using namespace reactgan;
using reactgan::testing::max_difference;

namespace {
ModelConfig conditioned_config(const std::string& decode, bool causal = false, bool sees_a = true) {
  ModelConfig config = preset_config("sbu");
  config.decoder_sees_a = sees_a;
  config.condition = "start";
  config.decode = decode;
  config.causal = causal;
  config.lookahead = causal ? 2 : 0;
  config.class_ids = {3, 4, 5, 7, 8};
  config.default_start.assign(45, 0.0f);
  for (int i = 0; i < 45; ++i) config.default_start[i] = 0.01f * i;
  return config;
}

Interaction normalised_sample(int label) {
  SynthOptions options;
  Interaction interaction = synthesise_interaction(options, "s02s03", label, 0);
  normalise(interaction);
  return interaction;
}

}  // namespace

TEST_CASE("a start-conditioned generator depends on B's start - the paper's does not",
          "[model][condition]") {
  const Interaction sample = normalised_sample(5);
  Motion moved = sample.b;
  for (int j = 0; j < 15; ++j) moved.at(0, j).x() += 0.5f;
  torch::NoGradGuard no_grad;
  for (const char* condition : {"none", "start"}) {
    INFO(condition);
    torch::manual_seed(3);
    ModelConfig config = conditioned_config("residual");
    config.condition = condition;
    ReactionGenerator generator(config);
    const Batch here = make_input_batch({&sample.a}, {sample.b.positions.data()});
    const Batch there = make_input_batch({&sample.a}, {moved.positions.data()});
    const torch::Tensor a = generator->forward(here.a, here.mask, here.lengths, here.start).poses;
    const torch::Tensor b =
        generator->forward(there.a, there.mask, there.lengths, there.start).poses;
    const float change = (a - b).abs().max().item<float>();
    if (std::string(condition) == "none") {
      CHECK(change == 0.0f);
    } else {
      // Residual decoding carries the start through: B's x moves with the start's.
      CHECK(change > 0.1f);
      const torch::Tensor shift = (b - a).view({-1, 15, 3}).select(2, 0).mean();
      CHECK(shift.item<float>() > 0.2f);
    }
  }
}

TEST_CASE(
    "the Eigen runtime matches LibTorch for start-conditioned models, with and without a "
    "start",
    "[runtime][condition]") {
  TempDir dir;
  const Interaction sample = normalised_sample(7);
  for (const char* decode : {"absolute", "residual", "residual-blind"}) {
    INFO(decode);
    torch::manual_seed(11);
    const bool blind = std::string(decode) == "residual-blind";
    ReactionGenerator generator(
        conditioned_config(blind ? "residual" : decode, false, /*sees_a=*/!blind));
    generator->eval();
    const std::string path = dir.file(std::string(decode) + ".safetensors");
    save_generator_safetensors(generator, path);
    const runtime::RuntimeGenerator runtime = runtime::RuntimeGenerator::load(path);
    REQUIRE(runtime.shape().conditioned);
    CHECK(runtime.shape().residual == (std::string(decode) != "absolute"));
    CHECK(runtime.shape().decoder_sees_a == !blind);
    torch::NoGradGuard no_grad;
    const Batch with_start = make_input_batch({&sample.a}, {sample.b.positions.data()});
    const torch::Tensor expected =
        generator->forward(with_start.a, with_start.mask, with_start.lengths, with_start.start)
            .poses[0];
    CHECK(max_difference(expected, runtime.forward(sample.a.positions.data(), sample.a.frames,
                                                   nullptr, sample.b.positions.data())) <= 1e-5f);
    // No start: both use the model's default start.
    const Batch without = make_input_batch(sample.a);
    const torch::Tensor fallback =
        generator->forward(without.a, without.mask, without.lengths).poses[0];
    CHECK(max_difference(fallback, runtime.forward(sample.a.positions.data(), sample.a.frames)) <=
          1e-5f);
  }
}

TEST_CASE("streaming a start-conditioned model equals its offline output", "[runtime][condition]") {
  TempDir dir;
  torch::manual_seed(13);
  ReactionGenerator generator(conditioned_config("residual", true));
  const std::string path = dir.file("streaming.safetensors");
  save_generator_safetensors(generator, path);
  const runtime::RuntimeGenerator runtime = runtime::RuntimeGenerator::load(path);

  SynthOptions options;
  const Interaction world = synthesise_interaction(options, "s01s02", 5, 1);
  const NormalisingTransform transform = normalising_transform(world.a);
  const Motion a = apply_transform(transform, world.a);
  const Motion start = apply_transform(transform, world.b.slice(0, 1));
  const std::vector<float> offline =
      runtime.forward(a.positions.data(), a.frames, nullptr, start.positions.data());

  runtime::StreamingReactor reactor(runtime);
  reactor.set_start(world.b.positions.data());  // world space: the reactor normalises it
  const auto streamed = testing::streamed_reaction(reactor, world.a);
  REQUIRE(streamed.size() == static_cast<size_t>(world.a.frames));
  const float worst = testing::streamed_vs_offline(streamed, offline, transform);
  CHECK(worst <= 2e-5f);
  CHECK_THROWS(reactor.set_start(world.b.positions.data()));  // too late: A has started
}

TEST_CASE("contact and ground losses: zero on the truth, growing with the error",
          "[model][losses][condition]") {
  const Interaction sample = normalised_sample(5);
  const Batch batch = make_batch({&sample}, conditioned_config("residual"));
  CHECK(interaction_loss(batch.a, batch.b, batch.b, batch.mask, 0.3f).item<float>() == 0.0f);
  // Moving all of B 20 cm away changes only the distances that were small.
  torch::Tensor away = batch.b.clone().view({1, -1, 15, 3});
  away.select(3, 2) += 0.2f;
  away = away.view_as(batch.b);
  const float near = interaction_loss(batch.a, away, batch.b, batch.mask, 0.3f).item<float>();
  CHECK(near > 0.0f);
  CHECK(interaction_loss(batch.a, away, batch.b, batch.mask, 0.0f).item<float>() == 0.0f);

  CHECK(ground_loss(batch.a, batch.b, batch.b, batch.mask).item<float>() < 0.02f);
  torch::Tensor sunk = batch.b.clone().view({1, -1, 15, 3});
  sunk.select(3, 1) -= 0.5f;
  sunk = sunk.view_as(batch.b);
  // Both feet 50 cm lower, against a floor at or below the real feet.
  CHECK(ground_loss(batch.a, sunk, batch.b, batch.mask).item<float>() > 0.9f);
}

TEST_CASE("a start-conditioned tiny model trains, saves its default start, and keeps B's body",
          "[model][training][condition]") {
  TempDir dir;
  SynthOptions options;
  options.sequences_per_class = 1;
  options.classes = {5, 8};
  options.sets = {"s01s02", "s02s03"};
  options.max_frames = 24;
  std::vector<Interaction> data = synthesise_dataset(options);
  for (Interaction& interaction : data) normalise(interaction);
  TrainRequest request;
  request.config = preset_config("tiny");
  request.config.condition = "start";
  request.config.decode = "residual";
  request.config.interaction_loss = request.config.ground_loss = true;
  request.config.batch_size = 4;
  request.model_dir = dir.path().string();
  request.epochs = 3;
  const TrainResult result = train_reaction_gan(request, data, data);
  REQUIRE(result.epochs_done == 3);

  const ReactionModel model = ReactionModel::load(dir.path().string());
  REQUIRE(model.config().conditioned());
  REQUIRE(model.config().default_start.size() == 45);
  CHECK(model.config().default_start == mean_start_pose(data));
  // With a start, the reaction has exactly the start pose's bone lengths.
  const Motion start = data[0].b.slice(0, 1);
  const Reaction reaction = model.react(data[0].a, &start);
  const std::vector<float> own = bone_lengths_at(start, 0);
  for (int f = 0; f < reaction.b.frames; ++f) {
    const std::vector<float> lengths = bone_lengths_at(reaction.b, f);
    for (size_t i = 0; i < own.size(); ++i) CHECK(std::abs(lengths[i] - own[i]) < 1e-4f);
  }
  // Without one, where the model places B, those of B's own first frame.
  const Reaction placed = model.react(data[0].a, nullptr);
  const std::vector<float> first = bone_lengths_at(placed.b, 0);
  for (int f = 1; f < placed.b.frames; ++f) {
    const std::vector<float> lengths = bone_lengths_at(placed.b, f);
    for (size_t i = 0; i < first.size(); ++i) CHECK(std::abs(lengths[i] - first[i]) < 1e-4f);
  }
}

TEST_CASE("config: condition and decode round-trip, bad values name the field",
          "[model][condition]") {
  ModelConfig config = conditioned_config("residual");
  config.interaction_loss = true;
  const ModelConfig back = ModelConfig::from_json(config.to_json(), "config.json");
  CHECK(back.condition == "start");
  CHECK(back.decode == "residual");
  CHECK(back.interaction_loss);
  CHECK(back.default_start == config.default_start);
  // A config from before these fields is the paper's mode.
  const std::string old = R"({"generator": "part_attentive"})";
  CHECK(ModelConfig::from_json(old, "old.json").condition == "none");
  CHECK(ModelConfig::from_json(old, "old.json").decode == "absolute");
  CHECK_THROWS_WITH(
      ModelConfig::from_json(R"({"generator": "part_attentive", "condition": "end"})", "c.json"),
      Catch::Contains("c.json") && Catch::Contains("condition"));
  CHECK_THROWS_WITH(ModelConfig::from_json(R"({"generator": "part", "lookahead": -1})", "c.json"),
                    Catch::Contains("lookahead"));
}

TEST_CASE(
    "sensor noise: A's real frames jitter by the sd asked for, padding, B and its start do not",
    "[model][training]") {
  SynthOptions options;
  options.sequences_per_class = 2;
  options.classes = {8};
  options.sets = {"s01s02"};
  std::vector<Interaction> data = synthesise_dataset(options);
  data[1].a = data[1].a.slice(0, data[1].a.frames - 10);  // a shorter clip: padded frames
  data[1].b = data[1].b.slice(0, data[1].b.frames - 10);
  ModelConfig config = preset_config("tiny");
  config.condition = "start";
  const Batch batch = make_batch({&data[0], &data[1]}, config);
  torch::manual_seed(3);
  const Batch noisy = with_sensor_noise(batch, 0.02f);
  const torch::Tensor change = noisy.a - batch.a;
  const torch::Tensor real = batch.mask.unsqueeze(-1).expand_as(change) > 0;
  const float sd = change.masked_select(real).std().item<float>();
  CHECK(sd == Approx(0.02f).epsilon(0.1));
  CHECK(change.masked_select(~real).abs().max().item<float>() == 0.0f);
  CHECK(torch::equal(noisy.b, batch.b));
  CHECK(torch::equal(noisy.start, batch.start));
  // The option is model config, kept in config.json and range-checked when read.
  config.sensor_noise = 0.02f;
  CHECK(ModelConfig::from_json(config.to_json(), "config.json").sensor_noise == 0.02f);
  config.sensor_noise = 0.7f;
  CHECK_THROWS_WITH(ModelConfig::from_json(config.to_json(), "config.json"),
                    Catch::Contains("sensor_noise"));
}

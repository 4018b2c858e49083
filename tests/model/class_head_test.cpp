// The class head (ModelConfig::class_loss): a linear head, trained beside the generator,
// tells A's class from each frame's encoder state. The loss by hand, and a model trained
// with it: the head learns the classes, and the runtime, which never reads the head, loads
// the model and reacts as LibTorch does.
#include <cmath>

#include "core/error.h"
#include "model/runtime/runtime_generator.h"
#include "model/train/batch.h"
#include "model/train/generator_io.h"
#include "model/train/losses.h"
#include "model/train/trainer.h"
#include "tests/model/runtime_compare.h"
#include "tests/model/synthetic_data.h"
#include "tests/temp_dir.h"

// After the LibTorch headers: c10's logging defines a CHECK macro of its own.
#include <catch2/catch.hpp>

using namespace reactgan;

TEST_CASE("class loss is the cross-entropy over the labelled clips' real frames",
          "[model][losses][class_head]") {
  // Two clips of three frames and two classes; clip 0 is class 1, clip 1 not a model class.
  torch::Tensor logits = torch::zeros({2, 3, 2});
  logits.index_put_({0, torch::indexing::Slice(), 1}, 10.0f);  // sure of class 1: ~0
  const torch::Tensor labels = torch::tensor({1, -1}, torch::kLong);
  const torch::Tensor mask = torch::ones({2, 3});
  CHECK(class_loss(logits, labels, mask).item<float>() == Approx(0.0).margin(1e-4));
  // Sure of the wrong class on frame 2 alone: (0 + 0 + ~10) / 3 frames.
  logits.index_put_({0, 2, 0}, 20.0f);
  CHECK(class_loss(logits, labels, mask).item<float>() == Approx(10.0 / 3).epsilon(1e-3));
  // A padded frame does not count, nor does the unlabelled clip whatever its logits.
  const torch::Tensor short_mask = torch::tensor({{1.0f, 1.0f, 0.0f}, {1.0f, 1.0f, 1.0f}});
  CHECK(class_loss(logits, labels, short_mask).item<float>() == Approx(0.0).margin(1e-4));
  // Even logits: log 2 per frame, and a gradient that is finite.
  torch::Tensor even = torch::zeros({2, 3, 2}, torch::requires_grad());
  const torch::Tensor loss = class_loss(even, torch::tensor({0, 1}, torch::kLong), mask);
  CHECK(loss.item<float>() == Approx(std::log(2.0)).epsilon(1e-5));
  loss.backward();
  CHECK(torch::isfinite(even.grad()).all().item<bool>());
  // No labelled clip: 0, not NaN.
  CHECK(class_loss(logits, torch::tensor({-1, -1}, torch::kLong), mask).item<float>() == 0.0f);
}

TEST_CASE("the class head learns A's class through the encoder", "[model][training][class_head]") {
  const std::vector<Interaction> data = testing::synthetic(2, {3, 5}, {"s01s02", "s02s03"});
  ModelConfig config = testing::tiny_gated_request("").config;
  config.class_loss = true;
  config.class_ids = {3, 5};
  torch::manual_seed(1);
  ReactionGenerator generator(config);
  std::vector<const Interaction*> items;
  for (const Interaction& each : data) items.push_back(&each);
  const Batch batch = make_batch(items, config);
  auto loss_now = [&] {
    const GeneratorOutput out = generator->forward(batch.a, batch.mask, batch.lengths, batch.start);
    return class_loss(generator->class_logits(out.encoded), batch.labels, batch.mask);
  };
  const float before = loss_now().item<float>();
  torch::optim::Adam optimiser(generator->parameters(), torch::optim::AdamOptions(0.01));
  for (int step = 0; step < 60; ++step) {
    optimiser.zero_grad();
    loss_now().backward();
    optimiser.step();
  }
  const float after = loss_now().item<float>();
  INFO("class loss " << before << " -> " << after << " (chance: log 2 = 0.693)");
  CHECK(before > 0.5f);
  CHECK(after < 0.2f);
}

TEST_CASE("training with the class head moves the head, and the runtime loads the model",
          "[model][training][class_head]") {
  const std::vector<Interaction> data = testing::synthetic(1, {3, 5}, {"s01s02", "s02s03"});
  auto trained_head = [&](float weight, const std::string& dir) {
    TrainRequest request = testing::tiny_gated_request(dir);
    request.config.class_loss = true;
    request.config.class_weight = weight;
    request.config.ema_decay = 0.0f;
    REQUIRE(train_reaction_gan(request, data, data).epochs_done == 3);
    return load_generator_safetensors(dir + "/generator.safetensors")->class_head->weight.clone();
  };
  TempDir off, on;
  const torch::Tensor unweighted = trained_head(0.0f, off.path().string());
  const torch::Tensor weighted = trained_head(10.0f, on.path().string());
  // Weight 0 leaves the head where it started (no gradient reaches it); weight 10 trains it.
  CHECK((weighted - unweighted).abs().max().item<float>() > 1e-3f);

  // The runtime ignores the head and reacts as the trained generator does.
  ReactionGenerator generator = load_generator_safetensors(on.file("generator.safetensors"));
  const runtime::RuntimeGenerator runtime =
      runtime::RuntimeGenerator::load(on.file("generator.safetensors"));
  const Interaction& clip = data.front();
  const Batch batch = make_batch({&clip}, generator->config);
  torch::NoGradGuard no_grad;
  const torch::Tensor poses =
      generator->forward(batch.a, batch.mask, batch.lengths, batch.start).poses[0];
  const std::vector<float> reacted =
      runtime.forward(clip.a.positions.data(), clip.a.frames, nullptr, clip.b.positions.data());
  CHECK(testing::max_difference(poses, reacted) < 1e-5f);
}

TEST_CASE("a class head's weight is checked, and its config reads back",
          "[model][class_head][hostile]") {
  ModelConfig config = preset_config("tiny");
  config.class_loss = true;
  config.class_weight = -1.0f;
  CHECK_THROWS_WITH(ModelConfig::from_json(config.to_json(), "m.json"),
                    Catch::Contains("m.json") && Catch::Contains("loss weights"));
  config.class_weight = 0.5f;
  const ModelConfig read = ModelConfig::from_json(config.to_json(), "m.json");
  CHECK(read.class_loss);
  CHECK(read.class_weight == 0.5f);
}

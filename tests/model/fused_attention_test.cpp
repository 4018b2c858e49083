// The fused attention operations equal the LibTorch expressions they replace: values and
// every gradient to 1e-5, alone and through a whole generator training step.
#include "train/internal/fused_attention.h"

#include <catch2/catch.hpp>

#include "train/generator.h"
#include "train/losses.h"

using namespace reactgan;

namespace {

double worst_difference(const torch::Tensor& x, const torch::Tensor& y) {
  return (x - y).abs().max().item<double>();
}

}  // namespace

TEST_CASE("fused attention energy and context equal the reference, gradients too",
          "[model][fused]") {
  torch::manual_seed(7);
  const torch::Tensor keys = torch::randn({3, 5, 8}, torch::requires_grad());
  const torch::Tensor query = torch::randn({3, 8}, torch::requires_grad());
  const torch::Tensor score = torch::randn({1, 8}, torch::requires_grad());
  const torch::Tensor states = torch::randn({3, 5, 6}, torch::requires_grad());
  const torch::Tensor upstream = torch::randn({3, 6});

  auto run = [&](bool fused) {
    for (const torch::Tensor& t : {keys, query, score, states})
      if (t.grad().defined()) t.mutable_grad().zero_();
    const torch::Tensor energy = fused ? fused_attention_energy(keys, query, score)
                                       : reference_attention_energy(keys, query, score);
    const torch::Tensor weights = torch::softmax(energy, 1);
    const torch::Tensor context = fused ? fused_attention_context(weights, states)
                                        : reference_attention_context(weights, states);
    (context * upstream).sum().backward();
    return std::vector<torch::Tensor>{energy.detach().clone(), context.detach().clone(),
                                      keys.grad().clone(),     query.grad().clone(),
                                      score.grad().clone(),    states.grad().clone()};
  };
  const std::vector<torch::Tensor> reference = run(false), fused = run(true);
  const char* names[] = {"energy", "context", "d keys", "d query", "d score", "d states"};
  for (size_t i = 0; i < reference.size(); ++i) {
    INFO(names[i]);
    CHECK(reference[i].sizes() == fused[i].sizes());
    CHECK(worst_difference(reference[i], fused[i]) < 1e-5);
    CHECK(reference[i].abs().max().item<double>() > 1e-3);  // not trivially zero
  }
}

TEST_CASE("a generator training step with fused attention equals the reference one",
          "[model][fused]") {
  ModelConfig config = preset_config("tiny");
  config.class_ids = {3, 4};
  torch::manual_seed(3);
  const torch::Tensor a = torch::randn({4, 7, 45}), b = torch::randn({4, 7, 45});
  torch::Tensor mask = torch::ones({4, 7});
  mask[2].slice(0, 5, 7).zero_();
  const torch::Tensor lengths = torch::tensor({7, 7, 5, 7}, torch::kLong);
  auto step = [&](bool fused) {
    torch::manual_seed(1);
    ReactionGenerator generator(config);
    generator->attention->fused = fused;
    const torch::Tensor loss = l1_loss(generator->forward(a, mask, lengths).poses, b, mask);
    loss.backward();
    std::vector<torch::Tensor> out = {loss.detach().clone()};
    for (const torch::Tensor& p : generator->parameters()) out.push_back(p.grad().clone());
    return out;
  };
  const std::vector<torch::Tensor> reference = step(false), fused = step(true);
  REQUIRE(reference.size() == fused.size());
  double worst = 0;
  for (size_t i = 0; i < reference.size(); ++i)
    worst = std::max(worst, worst_difference(reference[i], fused[i]));
  CHECK(worst < 1e-5);
}

// The fused attention operations and the fused decoder loop equal the LibTorch expressions
// they replace: values and every gradient to 1e-5, alone and through a whole generator
// training step in each decoder variant.
#include "model/train/internal/fused_attention.h"

#include <catch2/catch.hpp>

#include "model/train/discriminator.h"
#include "model/train/generator.h"
#include "model/train/losses.h"

using namespace reactgan;

namespace {

double worst_difference(const torch::Tensor& x, const torch::Tensor& y) {
  return (x - y).abs().max().item<double>();
}

// A second loss on the poses alone (squared, on real frames), so that the gradient flowing
// back into the decoder is not only L1's signs.
torch::Tensor squared_poses(const torch::Tensor& poses, const torch::Tensor& mask) {
  return (poses.pow(2).sum(2) * mask).sum() * 0.01;
}

// The fused run's values equal the reference's to 1e-5; from nonzero_from on, none is all
// zero (every parameter learns something through the fused operations too).
void check_same_values(const std::vector<torch::Tensor>& reference,
                       const std::vector<torch::Tensor>& fused, const char* legend,
                       size_t nonzero_from) {
  REQUIRE(reference.size() == fused.size());
  for (size_t i = 0; i < reference.size(); ++i) {
    INFO("value " << i << " (" << legend << ")");
    REQUIRE(reference[i].sizes() == fused[i].sizes());
    CHECK(worst_difference(reference[i], fused[i]) < 1e-5);
    if (i >= nonzero_from) CHECK(fused[i].abs().max().item<double>() > 0);
  }
}

// LibTorch's thread count for one scope (the fused loops split the batch among threads).
struct ThreadCount {
  explicit ThreadCount(int threads) : before(torch::get_num_threads()) {
    torch::set_num_threads(threads);
  }
  ~ThreadCount() { torch::set_num_threads(before); }
  int before;
};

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

TEST_CASE("a generator training step with the fused decoder equals the reference one",
          "[model][fused]") {
  struct Variant {
    const char* name;
    void (*adjust)(ModelConfig&);
  };
  const Variant variants[] = {
      {"the paper's mode", [](ModelConfig&) {}},
      {"start and residual", [](ModelConfig& c) { c.condition = "start", c.decode = "residual"; }},
      {"decoder sees A, with z",
       [](ModelConfig& c) { c.decoder_sees_a = true, c.noise_dims = 3, c.decode = "residual"; }},
      {"B's frame, with z",
       [](ModelConfig& c) {
         c.condition = "start", c.decode = "residual", c.noise_dims = 3, c.decoder_frame = "b";
       }},
      {"B's pose in B's frame, B's path in A's",
       [](ModelConfig& c) {
         c.condition = "start", c.decode = "residual", c.decoder_frame = "b-pose";
       }},
      {"B moved in both frames, with z",
       [](ModelConfig& c) {
         c.condition = "start", c.decode = "residual", c.noise_dims = 3, c.decoder_frame = "a+b";
       }},
      {"causal, look-ahead 2", [](ModelConfig& c) { c.causal = true, c.lookahead = 2; }},
      {"a prior on time, residual",
       [](ModelConfig& c) { c.attention_prior = 1.5f, c.decode = "residual"; }},
  };
  torch::manual_seed(3);
  const torch::Tensor a = torch::randn({5, 7, 45}), b = torch::randn({5, 7, 45});
  const torch::Tensor start = torch::randn({5, 45}) * 0.3, noise = torch::randn({5, 3});
  torch::Tensor mask = torch::ones({5, 7});
  mask[2].slice(0, 5, 7).zero_();  // a shorter sequence: padding must not count
  const torch::Tensor lengths = torch::tensor({7, 7, 5, 7, 7}, torch::kLong);
  // The fused loops run each thread's share of the batch on its own: 5 rows on 2 and 3
  // threads are uneven shards (3 + 2, 2 + 2 + 1).
  for (const int threads : {1, 2, 3})
    for (const Variant& variant : variants) {
      INFO(variant.name << ", " << threads << " threads");
      const ThreadCount thread_count(threads);
      ModelConfig config = preset_config("tiny");
      config.class_ids = {3, 4};
      variant.adjust(config);
      auto step = [&](bool fused) {
        torch::manual_seed(1);
        ReactionGenerator generator(config);
        generator->fused = generator->attention->fused = fused;
        const GeneratorOutput out = generator->forward(
            a, mask, lengths, start, config.noise_dims > 0 ? noise : torch::Tensor());
        const torch::Tensor loss = l1_loss(out.poses, b, mask) + squared_poses(out.poses, mask);
        loss.backward();
        std::vector<torch::Tensor> values = {loss.detach().clone(), out.poses.detach().clone(),
                                             out.attention.detach().clone()};
        for (const torch::Tensor& p : generator->parameters()) values.push_back(p.grad().clone());
        return values;
      };
      check_same_values(step(false), step(true),
                        "0 loss, 1 poses, 2 attention, then each parameter's gradient", 3);
    }
}

TEST_CASE("two fused forward passes alive at once keep their own saved activations",
          "[model][fused]") {
  // The fused decoder reuses its largest buffer between steps; a second graph built before
  // the first one's backward must not overwrite what the first saved.
  ModelConfig config = preset_config("tiny");
  config.class_ids = {3, 4};
  torch::manual_seed(4);
  const torch::Tensor a1 = torch::randn({3, 6, 45}), a2 = torch::randn({3, 6, 45});
  const torch::Tensor b = torch::randn({3, 6, 45}), mask = torch::ones({3, 6});
  const torch::Tensor lengths = torch::full({3}, 6, torch::kLong);
  auto gradients = [&](bool fused) {
    torch::manual_seed(1);
    ReactionGenerator generator(config);
    generator->fused = generator->attention->fused = fused;
    const torch::Tensor first = l1_loss(generator->forward(a1, mask, lengths).poses, b, mask);
    const torch::Tensor second = l1_loss(generator->forward(a2, mask, lengths).poses, b, mask);
    (first + second).backward();
    std::vector<torch::Tensor> out;
    for (const torch::Tensor& p : generator->parameters()) out.push_back(p.grad().clone());
    return out;
  };
  const std::vector<torch::Tensor> reference = gradients(false), fused = gradients(true);
  double worst = 0;
  for (size_t i = 0; i < reference.size(); ++i)
    worst = std::max(worst, worst_difference(reference[i], fused[i]));
  CHECK(worst < 1e-5);
}

TEST_CASE("the discriminator's fused LSTMs equal torch::nn::LSTM, with B's gradient too",
          "[model][fused]") {
  ModelConfig config = preset_config("tiny");
  config.class_ids = {3, 4};
  torch::manual_seed(5);
  const torch::Tensor b = torch::randn({5, 7, 45}), upstream = torch::randn({5, 3});
  torch::Tensor mask = torch::ones({5, 7});
  mask[1].slice(0, 4, 7).zero_();  // a shorter sequence, reversed within its own length
  const torch::Tensor lengths = torch::tensor({7, 4, 7, 7, 7}, torch::kLong);
  for (const int threads : {1, 2}) {
    INFO(threads << " threads");
    const ThreadCount thread_count(threads);
    auto run = [&](bool fused) {
      torch::manual_seed(1);
      DualDiscriminator discriminator(config);
      discriminator->fused = fused;
      const torch::Tensor input = b.clone().requires_grad_(true);
      const DiscriminatorOutput out = discriminator->forward(input, mask, lengths);
      (out.real_logit.sum() + (out.class_logits * upstream).sum()).backward();
      std::vector<torch::Tensor> values = {out.real_logit.detach().clone(),
                                           out.class_logits.detach().clone(), input.grad().clone()};
      for (const torch::Tensor& p : discriminator->parameters()) values.push_back(p.grad().clone());
      return values;
    };
    check_same_values(run(false), run(true), "0 D_b, 1 D_m, 2 d B, then each parameter's gradient",
                      0);
  }
}

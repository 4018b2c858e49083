#include "model/train/generator.h"

#include <catch2/catch.hpp>

#include "model/train/batch.h"
#include "model/train/discriminator.h"

using namespace reactgan;

namespace {
ModelConfig tiny(const std::string& generator = "part_attentive") {
  ModelConfig config = preset_config("tiny");
  config.generator = generator;
  config.class_ids = {3, 4};
  return config;
}
// Batch of two: lengths 6 and 4 (two frames of padding), random poses.
std::tuple<torch::Tensor, torch::Tensor, torch::Tensor> two_sequences() {
  torch::manual_seed(3);
  torch::Tensor a = torch::randn({2, 6, 45});
  torch::Tensor mask = torch::ones({2, 6});
  mask[1].slice(0, 4, 6).zero_();
  return {a, mask, torch::tensor({6, 4}, torch::kLong)};
}
}  // namespace

TEST_CASE("generator output has the input's length and B's pose size", "[model]") {
  for (const char* variant : {"seq2seq", "part", "part_attentive"}) {
    torch::manual_seed(1);
    ReactionGenerator generator(tiny(variant));
    auto [a, mask, lengths] = two_sequences();
    const GeneratorOutput out = generator->forward(a, mask, lengths);
    CHECK(out.poses.sizes() == torch::IntArrayRef({2, 6, 45}));
    CHECK(out.attention.defined() == (std::string(variant) == "part_attentive"));
  }
}

TEST_CASE("attention weights are a distribution over real frames only", "[model]") {
  torch::manual_seed(1);
  ReactionGenerator generator(tiny());
  auto [a, mask, lengths] = two_sequences();
  const torch::Tensor weights = generator->forward(a, mask, lengths).attention;  // [2, 6, 6]
  CHECK(weights.sizes() == torch::IntArrayRef({2, 6, 6}));
  CHECK(torch::allclose(weights.sum(2), torch::ones({2, 6}), 1e-5, 1e-6));
  CHECK(weights[1].slice(1, 4, 6).abs().max().item<float>() == 0.0f);  // padding gets no weight
}

TEST_CASE("padding never changes the real frames' output", "[model]") {
  for (const char* variant : {"seq2seq", "part", "part_attentive"}) {
    torch::manual_seed(1);
    ReactionGenerator generator(tiny(variant));
    auto [a, mask, lengths] = two_sequences();
    const torch::Tensor before = generator->forward(a, mask, lengths).poses[1].slice(0, 0, 4);
    torch::Tensor changed = a.clone();
    changed[1].slice(0, 4, 6).fill_(100.0f);
    const torch::Tensor after = generator->forward(changed, mask, lengths).poses[1].slice(0, 0, 4);
    INFO(variant);
    CHECK(torch::allclose(before, after, 1e-6, 1e-6));
    // The same sequence alone, unpadded, gives the same result.
    const torch::Tensor alone = generator
                                    ->forward(a[1].slice(0, 0, 4).unsqueeze(0), torch::ones({1, 4}),
                                              torch::tensor({4}, torch::kLong))
                                    .poses[0];
    CHECK(torch::allclose(before, alone, 1e-5, 1e-5));
  }
}

TEST_CASE("the discriminator sees B only, with N+1 class outputs, and ignores padding", "[model]") {
  torch::manual_seed(1);
  DualDiscriminator discriminator(tiny());
  auto [b, mask, lengths] = two_sequences();
  const DiscriminatorOutput out = discriminator->forward(b, mask, lengths);
  CHECK(out.real_logit.sizes() == torch::IntArrayRef({2}));
  CHECK(out.class_logits.sizes() == torch::IntArrayRef({2, 3}));  // two classes + synthetic
  torch::Tensor changed = b.clone();
  changed[1].slice(0, 4, 6).fill_(-50.0f);
  const DiscriminatorOutput again = discriminator->forward(changed, mask, lengths);
  CHECK(torch::allclose(out.class_logits, again.class_logits, 1e-5, 1e-6));
}

TEST_CASE("sequences are reversed within their own length", "[model]") {
  const torch::Tensor x = torch::arange(6, torch::kFloat).view({1, 6, 1}).repeat({2, 1, 1});
  const torch::Tensor reversed =
      reverse_within_length(x, torch::tensor({6, 4}, torch::kLong)).squeeze(2);
  CHECK(torch::equal(reversed[0], torch::tensor({5.f, 4.f, 3.f, 2.f, 1.f, 0.f})));
  CHECK(torch::equal(reversed[1], torch::tensor({3.f, 2.f, 1.f, 0.f, 4.f, 5.f})));
}

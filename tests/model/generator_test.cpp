#include "model/train/generator.h"

#include <catch2/catch.hpp>

#include "model/train/batch.h"
#include "model/train/discriminator.h"
#include "model/train/losses.h"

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

TEST_CASE("the encoder hears A's motion times the gain and A's first pose as it is", "[model]") {
  ModelConfig config = tiny();
  const torch::Tensor a = torch::rand({2, 5, 45});
  CHECK(ReactionGenerator(config)->encoder_view(a).equal(a));  // gain 1: A itself
  config.encoder_motion_gain = 4.0f;
  const torch::Tensor heard = ReactionGenerator(config)->encoder_view(a);
  const torch::Tensor first = a.narrow(1, 0, 1);
  CHECK(torch::allclose(heard.narrow(1, 0, 1), first));
  CHECK(torch::allclose(heard - first, 4.0f * (a - first), 1e-5, 1e-6));
  // A standing still is heard as it is, whatever the gain.
  const torch::Tensor still = first.expand({2, 5, 45});
  CHECK(torch::allclose(ReactionGenerator(config)->encoder_view(still), still));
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

namespace {
// Clips of 12 frames in which A strikes (its right hand out 0.5 m) from a random frame and B
// flinches (its right hand back 0.3 m): on time, from the frame A strikes, or at a time of
// its own drawn the same way. B alone, and A alone, are alike either way; only B beside A
// tells the flinch that follows A from the one that ignores it.
std::pair<torch::Tensor, torch::Tensor> strikes(int clips, bool on_time) {
  const int frames = 12;
  torch::Tensor a = torch::zeros({clips, frames, 45}), b = torch::zeros({clips, frames, 45});
  const torch::Tensor strike = torch::randint(1, 9, {clips}, torch::kLong);
  const torch::Tensor own_time = torch::randint(1, 9, {clips}, torch::kLong);
  for (int i = 0; i < clips; ++i) {
    const int64_t at = strike[i].item<int64_t>();
    const int64_t flinch = on_time ? at : own_time[i].item<int64_t>();
    a[i].slice(0, at, frames).select(1, 3 * 8 + 2).fill_(0.5f);  // joint 8: the right hand
    b[i].slice(0, flinch, frames).select(1, 3 * 8 + 2).fill_(-0.3f);
  }
  return {a, b};
}

// The share of clips the binary head calls rightly: real on time, fake at B's own time.
double accuracy_on_time_against_own_time(bool sees_a) {
  torch::manual_seed(5);
  ModelConfig config = tiny();
  config.discriminator_sees_a = sees_a;
  DualDiscriminator discriminator(config);
  torch::optim::Adam optimizer(discriminator->parameters(), torch::optim::AdamOptions(0.01));
  const torch::Tensor mask = torch::ones({64, 12});
  const torch::Tensor lengths = torch::full({64}, 12, torch::kLong);
  auto verdicts = [&](const std::pair<torch::Tensor, torch::Tensor>& clips) {
    return discriminator->forward(judged_input(config, clips.second, clips.first), mask, lengths);
  };
  for (int step = 0; step < 200; ++step) {
    optimizer.zero_grad();
    discriminator_unsupervised_loss(verdicts(strikes(64, true)), verdicts(strikes(64, false)), 1.0f)
        .backward();
    optimizer.step();
  }
  torch::NoGradGuard no_grad;
  const torch::Tensor right = torch::cat(
      {verdicts(strikes(64, true)).real_logit > 0, verdicts(strikes(64, false)).real_logit <= 0});
  return right.to(torch::kFloat).mean().item<double>();
}
}  // namespace

TEST_CASE("a discriminator that sees A tells a B reacting when A strikes from one at its own time",
          "[model]") {
  // A B at its own time coincides with A's strike one time in eight: at best 15/16 right.
  // B alone is the same either way: chance. Beside A, the flinch's time after A's strike is
  // there to see, which makes a reaction that ignores A's timing fake to the critic.
  const double b_alone = accuracy_on_time_against_own_time(false);
  const double beside_a = accuracy_on_time_against_own_time(true);
  INFO("accuracy, B alone " << b_alone << ", beside A " << beside_a);
  CHECK(b_alone < 0.65);
  CHECK(beside_a > 0.85);
  ModelConfig config = tiny();
  const torch::Tensor a = torch::ones({2, 6, 45}), b = torch::zeros({2, 6, 45});
  CHECK(judged_input(config, b, a).equal(b));  // the paper: B only
  config.discriminator_sees_a = true;
  CHECK(judged_input(config, b, a).sizes() == torch::IntArrayRef({2, 6, 90}));
}

// A decoder that works in B's frame (ModelConfig::decoder_frame "b"): the frame itself, and
// the same B from LibTorch, the Eigen runtime and the streaming reactor.
#include "model/runtime/decoder_frame.h"

#include <cmath>

#include "core/error.h"
#include "core/normalisation.h"
#include "core/skeleton.h"
#include "datasets/synthetic.h"
#include "model/runtime/runtime_generator.h"
#include "model/runtime/streaming_reactor.h"
#include "model/train/generator_io.h"
#include "tests/model/runtime_compare.h"
#include "tests/temp_dir.h"

// After the LibTorch headers: c10's logging defines a CHECK macro of its own.
#include <catch2/catch.hpp>

using namespace reactgan;
using reactgan::testing::max_difference;

namespace {

// A synthetic B, turned to face -Z and moved to stand 1 m to A's right (-X), 2 m ahead.
Motion b_facing_a() {
  SynthOptions options;
  Interaction pair = synthesise_interaction(options, "s01s02", 5, 0);
  NormalisingTransform turn;
  turn.rotation = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitY()).toRotationMatrix() *
                  normalising_transform(pair.b).rotation;
  turn.origin = pelvis(pair.b, 0).cast<double>();
  Motion b = apply_transform(turn, pair.b);
  for (int f = 0; f < b.frames; ++f)
    for (int j = 0; j < b.joints; ++j) b.at(f, j) += Eigen::Vector3f(-1.0f, 0.0f, 2.0f);
  return b;
}

ModelConfig b_frame_config(bool causal, const char* frame = "b") {
  ModelConfig config = preset_config("sbu");
  config.class_ids = {3, 4, 5, 7, 8};
  config.condition = "start", config.decode = "residual", config.decoder_frame = frame;
  config.attention_prior = 2.0f;
  config.causal = causal, config.lookahead = causal ? 2 : 0;
  return config;
}

}  // namespace

TEST_CASE("B's frame puts B's first pelvis at the origin facing +Z, and A where B sees it",
          "[model][decoder_frame]") {
  const Motion b = b_facing_a();
  const runtime::DecoderFrame frame = runtime::DecoderFrame::of_start(b.positions.data(), 15);
  CHECK(frame.sin_yaw == Approx(0.0f).margin(1e-5));
  CHECK(frame.cos_yaw == Approx(-1.0f).margin(1e-5));
  CHECK(frame.x == Approx(-1.0f).margin(1e-5));
  CHECK(frame.z == Approx(2.0f).margin(1e-5));

  Motion first(1, 15, b.fps);
  std::copy_n(b.positions.begin(), 45, first.positions.begin());
  frame.to_frame(first.positions.data(), 15);
  CHECK(pelvis(first, 0).x() == Approx(0.0f).margin(1e-5));
  CHECK(pelvis(first, 0).z() == Approx(0.0f).margin(1e-5));
  CHECK(pelvis(first, 0).y() == Approx(pelvis(b, 0).y()));  // heights are kept
  CHECK(facing_direction(first, 0).z() == Approx(1.0f).margin(1e-5));
  frame.from_frame(first.positions.data(), 15);
  for (int i = 0; i < 45; ++i) CHECK(first.positions[i] == Approx(b.positions[i]).margin(1e-5));

  // A stands 2 m ahead of B and 1 m to B's left, and faces B.
  const auto placement = frame.placement();
  CHECK(placement[0] == Approx(-1.0f).margin(1e-5));
  CHECK(placement[1] == Approx(2.0f).margin(1e-5));
  CHECK(placement[2] == Approx(0.0f).margin(1e-5));
  CHECK(placement[3] == Approx(-1.0f).margin(1e-5));

  // The paper's zero start has no heading: the frame is A's own.
  const std::vector<float> zeros(45, 0.0f);
  const runtime::DecoderFrame none = runtime::DecoderFrame::of_start(zeros.data(), 15);
  CHECK(none.cos_yaw == 1.0f);
  CHECK(none.sin_yaw == 0.0f);
  CHECK(none.x == 0.0f);
}

TEST_CASE("b-pose turns B's pose about its torso with B, and keeps B's path in A's axes",
          "[model][decoder_frame]") {
  const Motion b = b_facing_a();  // faces -Z: B's own forward is A's -Z
  for (const bool path_in_a : {false, true}) {
    INFO((path_in_a ? "b-pose" : "b"));
    const auto frame = runtime::DecoderFrame::of_start(b.positions.data(), 15, path_in_a);
    std::vector<float> pose(b.positions.begin(), b.positions.begin() + 45);
    frame.to_frame(pose.data(), 15);
    std::vector<float> back = pose;  // the start itself comes back unchanged either way
    frame.from_frame(back.data(), 15);
    for (int i = 0; i < 45; ++i) CHECK(back[i] == Approx(b.positions[i]).margin(1e-5));

    // B steps 0.3 m forward in its own frame and raises its right hand 0.2 m forward.
    for (int j = 0; j < 15; ++j) pose[3 * j + 2] += 0.3f;
    pose[3 * sbu::kRightHand + 2] += 0.2f;
    frame.from_frame(pose.data(), 15);
    const float step = pose[3 * sbu::kTorso + 2] - b.positions[3 * sbu::kTorso + 2];
    const float hand = pose[3 * sbu::kRightHand + 2] - b.positions[3 * sbu::kRightHand + 2];
    CHECK(step == Approx(path_in_a ? 0.3f : -0.3f).margin(1e-5));  // A's +Z, or B's forward
    CHECK(hand - step == Approx(-0.2f).margin(1e-5));  // the hand always reaches B's forward
  }
}

TEST_CASE("a decoder in B's frame gives the same B in LibTorch, the runtime and streaming",
          "[model][decoder_frame][runtime]") {
  TempDir dir;
  SynthOptions options;
  Interaction pair = synthesise_interaction(options, "s02s03", 8, 0);
  normalise(pair);
  const Motion b = b_facing_a();
  const int frames = pair.a.frames;
  // b offline and causal, b-pose, a+b offline with a sampler's z, a+b causal.
  for (int mode = 0; mode < 5; ++mode) {
    const bool causal = mode == 1 || mode == 4;
    const char* frame = mode == 2 ? "b-pose" : mode >= 3 ? "a+b" : "b";
    INFO((causal ? "causal " : "offline ") << frame);
    torch::manual_seed(4);
    ModelConfig config = b_frame_config(causal, frame);
    config.noise_dims = mode == 3 ? 3 : 0;  // z and the placement side by side
    ReactionGenerator generator(config);
    generator->eval();
    {  // trained weights move B; the residual start's small output layer would hardly
      torch::NoGradGuard no_grad;
      generator->output->weight.mul_(4.0);
      generator->output->bias.normal_(0.0, 0.02);
    }
    const std::string path = dir.file(std::to_string(mode) + ".safetensors");
    save_generator_safetensors(generator, path);
    const runtime::RuntimeGenerator runtime = runtime::RuntimeGenerator::load(path);
    REQUIRE(runtime.shape().b_frame);
    torch::NoGradGuard no_grad;

    // Three clips: the pair's own B, B turned to face A, and a random start.
    const torch::Tensor a =
        torch::from_blob(pair.a.positions.data(), {1, frames, 45}).clone().expand({3, frames, 45});
    torch::Tensor starts = torch::randn({3, 45}) * 0.3;
    starts[0] = torch::from_blob(pair.b.positions.data(), {45}).clone();
    starts[1] = torch::from_blob(const_cast<float*>(b.positions.data()), {45}).clone();
    const torch::Tensor noise = torch::randn({3, 3});
    const GeneratorOutput expected = generator->forward(
        a.contiguous(), torch::ones({3, frames}), torch::full({3}, frames, torch::kLong), starts,
        config.noise_dims > 0 ? noise : torch::Tensor());
    const torch::Tensor start_rows = starts.contiguous();
    std::vector<const float*> inputs(3, pair.a.positions.data()), start_pointers, noises;
    for (int k = 0; k < 3; ++k) {
      start_pointers.push_back(start_rows[k].data_ptr<float>());
      noises.push_back(config.noise_dims > 0 ? noise[k].data_ptr<float>() : nullptr);
    }
    const auto folded = runtime.forward(inputs, frames, nullptr, start_pointers, noises);
    for (int k = 0; k < 3; ++k) {
      INFO("clip " << k << ", largest coordinate " << expected.poses[k].abs().max().item<float>());
      CHECK(max_difference(expected.poses[k], folded[k]) <= 1e-5f);
    }
    // Many clips take the fused weights.
    const auto fused = runtime.forward(std::vector<const float*>(8, inputs[1]), frames, nullptr,
                                       std::vector<const float*>(8, start_pointers[1]),
                                       std::vector<const float*>(8, noises[1]));
    for (const auto& out : fused) CHECK(max_difference(expected.poses[1], out) <= 1e-5f);
    // B moves: the output is not its start pose held still.
    CHECK((expected.poses[1][frames - 1] - starts[1]).abs().max().item<float>() > 0.05f);
    // B stays near where it stands, rather than near A's origin.
    CHECK(std::abs(expected.poses[1][0][3 * 0 + 2].item<float>() - b.positions[2]) < 0.2f);

    if (!causal) continue;
    // Streaming: A and B in world space, B's start given.
    runtime::StreamingReactor reactor(runtime);
    const NormalisingTransform identity;
    reactor.set_start(b.positions.data());
    std::vector<std::vector<float>> streamed;
    for (int f = 0; f < frames; ++f)
      if (auto out = reactor.push(&pair.a.positions[static_cast<size_t>(f) * 45]))
        streamed.push_back(*out);
    for (auto& out : reactor.finish()) streamed.push_back(out);
    REQUIRE(streamed.size() == static_cast<size_t>(frames));
    // pair.a is normalised already, so streaming's transform is (nearly) the identity.
    const NormalisingTransform transform = normalising_transform(pair.a);
    CHECK(testing::streamed_vs_offline(streamed, fused[0], transform) <= 2e-5f);
  }
}

TEST_CASE("a model's decoder frame is read back and checked", "[model][decoder_frame]") {
  ModelConfig config = b_frame_config(false);
  CHECK(ModelConfig::from_json(config.to_json(), "config.json").decoder_frame == "b");
  config.decoder_frame = "c";
  CHECK_THROWS_WITH(
      ModelConfig::from_json(config.to_json(), "config.json"),
      Catch::Contains("decoder_frame") && Catch::Contains("expected a, b, b-pose or a+b"));
  config.decoder_frame = "a+b", config.decoder_sees_a = true;
  CHECK_THROWS_WITH(ModelConfig::from_json(config.to_json(), "config.json"),
                    Catch::Contains("decoder_sees_a"));
}

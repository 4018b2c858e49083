// The hand reach (ModelConfig::hand_reach): B's hands close their gap to A's nearer hand
// once within a learnt reach. The sum by hand, LibTorch against the Eigen runtime and the
// streaming reactor, a still A, training and bad weights.
#include <cmath>

#include "core/error.h"
#include "core/normalisation.h"
#include "core/skeleton.h"
#include "datasets/synthetic.h"
#include "model/runtime/hand_reach.h"
#include "model/runtime/runtime_generator.h"
#include "model/runtime/streaming_reactor.h"
#include "model/train/batch.h"
#include "model/train/generator_io.h"
#include "model/train/trainer.h"
#include "tests/model/runtime_compare.h"
#include "tests/model/synthetic_data.h"
#include "tests/temp_dir.h"

// After the LibTorch headers: c10's logging defines a CHECK macro of its own.
#include <catch2/catch.hpp>

using namespace reactgan;
using reactgan::testing::max_difference;

namespace {

constexpr int kDims = 45;

float distance(const float* p, const float* q) {
  return std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                   (p[2] - q[2]) * (p[2] - q[2]));
}

// A with its left hand at the origin and its right hand 1 m away; B's right hand `gap`
// metres from A's left hand along +X, its right elbow 0.25 m behind it, the rest far off.
struct HandPair {
  std::vector<float> a = std::vector<float>(kDims, 5.0f), b = std::vector<float>(kDims, -5.0f);
  explicit HandPair(float gap) {
    for (int axis = 0; axis < 3; ++axis) a[3 * sbu::kLeftHand + axis] = 0.0f;
    a[3 * sbu::kRightHand] = -1.0f, a[3 * sbu::kRightHand + 1] = 0.0f;
    a[3 * sbu::kRightHand + 2] = 0.0f;
    b[3 * sbu::kRightHand] = gap, b[3 * sbu::kRightHand + 1] = 0.0f;
    b[3 * sbu::kRightHand + 2] = 0.0f;
    b[3 * sbu::kRightElbow] = gap + 0.25f, b[3 * sbu::kRightElbow + 1] = 0.0f;
    b[3 * sbu::kRightElbow + 2] = 0.0f;
  }
  const float* b_hand() const { return b.data() + 3 * sbu::kRightHand; }
  const float* a_hand() const { return a.data() + 3 * sbu::kLeftHand; }
};

ModelConfig reaching_config() {
  ModelConfig config = testing::causal_gated_config(2);
  config.hand_reach = true;
  return config;
}

// A synthetic handshake in world space whose B starts with its right hand 0.3 m from A's
// left hand: within the reach the test gives its model.
Interaction hands_near() {
  Interaction pair = synthesise_interaction(SynthOptions{}, "s01s02", 5, 1);
  pair.b.at(0, sbu::kRightHand) = pair.a.at(0, sbu::kLeftHand) + Eigen::Vector3f(0.3f, 0, 0);
  return pair;
}

}  // namespace

TEST_CASE("the hand reach closes a hand's gap to A's nearer hand by the gate's share",
          "[runtime][hand_reach]") {
  const runtime::HandReach reach;  // radius 0.3, contact 0.1, softness 0.05
  HandPair pair(0.2f);
  const std::vector<float> before = pair.b;
  reach.apply(1.0f, pair.a.data(), pair.b.data());
  // gate = 1 / (1 + e^-2) = 0.8808; share = gate (1 - 0.1 / 0.2) = 0.4404: the gap of 0.2 m
  // becomes 0.2 (1 - 0.4404) = 0.1119 m, straight towards A's left hand.
  CHECK(distance(pair.b_hand(), pair.a_hand()) == Approx(0.1119f).margin(2e-4));
  CHECK(pair.b_hand()[1] == Approx(0.0f).margin(1e-6));
  // The elbow takes half of the hand's step, 0.044 m.
  CHECK(pair.b[3 * sbu::kRightElbow] == Approx(0.45f - 0.5f * 0.0881f).margin(2e-4));
  // B's other joints, and its left hand 7 m from A's, stay where they were.
  for (int i = 0; i < kDims; ++i)
    if (i / 3 != sbu::kRightHand && i / 3 != sbu::kRightElbow) CHECK(pair.b[i] == before[i]);

  // Within contact it holds; far beyond reach it barely moves; without strength not at all.
  for (const auto& [gap, strength, kept] :
       {std::tuple{0.08f, 1.0f, 0.08f}, std::tuple{1.0f, 1.0f, 1.0f},
        std::tuple{0.2f, 0.0f, 0.2f}}) {
    HandPair other(gap);
    reach.apply(strength, other.a.data(), other.b.data());
    INFO("gap " << gap << ", strength " << strength);
    CHECK(distance(other.b_hand(), other.a_hand()) == Approx(kept).margin(1e-5));
  }
}

TEST_CASE("the hand reach has no jump where A's two hands are equally near",
          "[runtime][hand_reach]") {
  const runtime::HandReach reach;
  // A's hands 0.2 m apart on X, B's hand 0.15 m above their midpoint, crossing it.
  std::vector<float> a(kDims, 5.0f);
  a[3 * sbu::kLeftHand] = -0.1f, a[3 * sbu::kLeftHand + 1] = 0, a[3 * sbu::kLeftHand + 2] = 0;
  a[3 * sbu::kRightHand] = 0.1f, a[3 * sbu::kRightHand + 1] = 0, a[3 * sbu::kRightHand + 2] = 0;
  float largest_step = 0;
  std::vector<float> previous;
  for (int i = -10; i <= 10; ++i) {
    std::vector<float> b(kDims, -5.0f);
    b[3 * sbu::kRightHand] = 0.001f * i, b[3 * sbu::kRightHand + 1] = 0.15f;
    b[3 * sbu::kRightHand + 2] = 0.0f;
    reach.apply(1.0f, a.data(), b.data());
    if (!previous.empty())
      largest_step = std::max(largest_step, distance(b.data() + 3 * sbu::kRightHand,
                                                     previous.data() + 3 * sbu::kRightHand));
    previous = b;
  }
  // 1 mm steps of B's decoded hand move the reached hand by under 3 mm (a hard nearest hand
  // would jump 0.1 m sideways at the midpoint).
  CHECK(largest_step < 0.003f);
}

TEST_CASE("LibTorch, the runtime and the streaming reactor reach alike, and a still A holds B",
          "[model][runtime][hand_reach]") {
  TempDir dir;
  const Interaction world = hands_near();
  const testing::NormalisedClip clip = testing::normalised_clip(world);
  torch::NoGradGuard no_grad;
  torch::manual_seed(31);
  ReactionGenerator generator(reaching_config());
  generator->eval();
  // A wide gate and reach, so that both are between 0 and 1 over most of the clip.
  generator->motion_gate_log_scale.fill_(std::log(0.3f));
  generator->hand_reach_log_radius.fill_(std::log(1.5f));
  generator->hand_reach_log_softness.fill_(std::log(0.3f));
  const torch::Tensor poses = testing::generated_poses(generator, clip);
  generator->config.hand_reach = false;
  const torch::Tensor unreached = testing::generated_poses(generator, clip);
  generator->config.hand_reach = true;
  // The reach moves B's hands towards A's: each frame's right hand is nearer A's left.
  const torch::Tensor a_left = clip.batch.a[0].view({-1, 15, 3}).select(1, sbu::kLeftHand);
  auto gap = [&](const torch::Tensor& b) {
    return (b.view({-1, 15, 3}).select(1, sbu::kRightHand) - a_left).norm(2, 1);
  };
  CHECK((gap(poses) <= gap(unreached) + 1e-6).all().item<bool>());
  CHECK((gap(unreached) - gap(poses)).max().item<float>() > 0.01f);

  const std::string path = dir.file("reach.safetensors");
  save_generator_safetensors(generator, path);
  const runtime::RuntimeGenerator runtime = runtime::RuntimeGenerator::load(path);
  REQUIRE(runtime.shape().hand_reach);
  CHECK(runtime.weights().hand_reach.radius == Approx(1.5f));
  CHECK(runtime.weights().hand_reach.contact == Approx(0.05f));
  testing::check_runtime_agreement(poses, runtime, world, clip);

  // B's start has its hand within the reach, yet for an A that stands still B's
  // hands hold at the start too: the reach is as strong as the motion gate.
  const Motion still_a = clip.pair.a.held_first_frame();
  const std::vector<float> still = runtime.forward(still_a.positions.data(), still_a.frames,
                                                   nullptr, clip.pair.b.positions.data());
  float farthest = 0;
  for (int f = 0; f < still_a.frames; ++f)
    for (int i = 0; i < kDims; ++i)
      farthest = std::max(farthest, std::abs(still[f * kDims + i] - clip.pair.b.positions[i]));
  CHECK(farthest == 0.0f);
}

TEST_CASE("training learns the hand reach, faster with a learning rate of its own",
          "[model][training][hand_reach]") {
  const std::vector<Interaction> data = testing::synthetic(1, {5, 7}, {"s01s02", "s02s03"});
  auto train = [&](float structure_learning_rate) {
    TempDir dir;
    TrainRequest request = testing::tiny_gated_request(dir.path().string());
    request.config.hand_reach = true;
    request.config.structure_learning_rate = structure_learning_rate;
    REQUIRE(train_reaction_gan(request, data, data).epochs_done == 3);
    return runtime::RuntimeGenerator::load(dir.file("generator.safetensors")).weights();
  };
  const runtime::RuntimeGenerator::Weights slow = train(0.0f), fast = train(0.05f);
  const runtime::HandReach& learnt = slow.hand_reach;
  INFO("radius " << learnt.radius << ", contact " << learnt.contact << ", softness "
                 << learnt.softness << "; with its own rate " << fast.hand_reach.radius);
  // The losses reached the reach (from 0.3, 0.1, 0.05) and left it finite.
  CHECK(learnt.radius != Approx(0.3f).epsilon(1e-6));
  CHECK(learnt.contact != Approx(0.1f).epsilon(1e-6));
  CHECK(std::isfinite(learnt.radius * learnt.contact * learnt.softness));
  // At the network's rate a log length moves by about that rate per step; at 0.05 by 50
  // times more, the motion gate's scale too.
  auto moved = [](float value, float from) { return std::abs(std::log(value / from)); };
  CHECK(moved(fast.hand_reach.radius, 0.3f) > 5 * moved(learnt.radius, 0.3f));
  CHECK(moved(fast.motion_gate_scale, 0.03f) > 5 * moved(slow.motion_gate_scale, 0.03f));
  CHECK(std::isfinite(fast.hand_reach.radius * fast.hand_reach.contact * fast.motion_gate_scale));
}

TEST_CASE("the hand reach's contact and radius start where the config says and are saved as learnt",
          "[model][hand_reach]") {
  TempDir dir;
  ModelConfig config = reaching_config();
  CHECK(config.hand_reach_start_contact == Approx(0.05f));  // the default models' start
  config.hand_reach_start_contact = 0.1f;                   // the models before 2026-12-24
  CHECK(config.hand_reach_start_radius == Approx(0.3f));
  config.hand_reach_start_radius = 0.45f;
  ReactionGenerator generator(config);
  CHECK(generator->hand_reach_log_contact.exp().item<float>() == Approx(0.1f));
  CHECK(generator->hand_reach_log_radius.exp().item<float>() == Approx(0.45f));
  const std::string path = dir.file("contact.safetensors");
  save_generator_safetensors(generator, path);
  const runtime::HandReach saved = runtime::RuntimeGenerator::load(path).weights().hand_reach;
  CHECK(saved.contact == Approx(0.1f));
  CHECK(saved.radius == Approx(0.45f));
  // Out of range, the config is refused by name.
  config.hand_reach_start_contact = 2.0f;
  CHECK_THROWS_WITH(ModelConfig::from_json(config.to_json(), "m.json"),
                    Catch::Contains("m.json") && Catch::Contains("'hand_reach_start_contact'"));
  config.hand_reach_start_contact = 0.05f;
  config.hand_reach_start_radius = 0.0f;
  CHECK_THROWS_WITH(ModelConfig::from_json(config.to_json(), "m.json"),
                    Catch::Contains("m.json") && Catch::Contains("'hand_reach_start_radius'"));
}

TEST_CASE("a hand reach with no finite length is refused, and it needs the gate and SBU's joints",
          "[model][runtime][hand_reach][hostile]") {
  TempDir dir;
  for (float log_length : {1000.0f, -1000.0f}) {  // exp: infinity, zero
    ReactionGenerator generator(reaching_config());
    generator->hand_reach_log_contact.detach().fill_(log_length);
    const std::string path = dir.file("hostile.safetensors");
    save_generator_safetensors(generator, path);
    CHECK_THROWS_WITH(
        runtime::RuntimeGenerator::load(path),
        Catch::Contains("hostile.safetensors") && Catch::Contains("hand_reach_log_contact"));
  }
  ModelConfig ungated = reaching_config();
  ungated.motion_gate = false;
  CHECK_THROWS_WITH(ModelConfig::from_json(ungated.to_json(), "m.json"),
                    Catch::Contains("m.json") && Catch::Contains("'hand_reach'") &&
                        Catch::Contains("'motion_gate'"));
  ModelConfig other_joints = reaching_config();
  other_joints.joints = 20;
  other_joints.default_start.clear();
  CHECK_THROWS_WITH(ModelConfig::from_json(other_joints.to_json(), "m.json"),
                    Catch::Contains("'hand_reach'") && Catch::Contains("'joints' 15"));
}

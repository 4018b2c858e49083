// The return gate (ModelConfig::return_gate): B's pose about its torso eases back as A comes
// back from the farthest it has moved, by hand, across LibTorch, the runtime and streaming,
// over a padded batch, in training and against configs that cannot have it.
#include <torch/torch.h>

#include <cmath>

#include "core/normalisation.h"
#include "core/skeleton.h"
#include "datasets/synthetic.h"
#include "model/runtime/motion_gate.h"
#include "model/runtime/runtime_generator.h"
#include "model/train/batch.h"
#include "model/train/generator_io.h"
#include "model/train/trainer.h"
#include "tests/model/runtime_compare.h"
#include "tests/model/synthetic_data.h"
#include "tests/temp_dir.h"

// After the LibTorch headers: c10's logging defines a CHECK macro of its own.
#include <catch2/catch.hpp>

using namespace reactgan;

namespace {

constexpr int kDims = 45;
constexpr int kLead = 2;

ModelConfig returning_config(bool return_gate) {
  ModelConfig config = testing::causal_gated_config(kLead);
  config.path_gate = true;
  config.return_gate = return_gate;
  return config;
}

// A synthetic pair in world space whose A, from frame `back` on, is back in its first pose.
Interaction a_comes_back(int back) {
  Interaction pair = synthesise_interaction(SynthOptions{}, "s01s02", 3, 1);
  for (int f = back; f < pair.a.frames; ++f)
    for (int j = 0; j < pair.a.joints; ++j) pair.a.at(f, j) = pair.a.at(0, j);
  return pair;
}

// Every joint of a pose [J*3] about its torso.
torch::Tensor about_torso(const torch::Tensor& pose) {
  const torch::Tensor joints = pose.view({-1, 3});
  return joints - joints[sbu::kTorso];
}

}  // namespace

TEST_CASE("the return gate keeps the share A holds of B's pose change, torso untouched",
          "[runtime][return_gate]") {
  // A's joints all 0, 0.2, 0.1, then 0.3 m from where they started: A holds all of its
  // farthest motion, then half, then all again.
  std::vector<std::vector<float>> a_frames;
  for (float away : {0.0f, 0.2f, 0.1f, 0.3f}) a_frames.push_back(std::vector<float>(kDims, away));
  runtime::MotionGate now(0, 0.03f), ahead(1, 0.03f);
  for (const auto& frame : a_frames) now.push(frame.data(), kDims), ahead.push(frame.data(), kDims);
  CHECK(now.held(0) == 1.0f);  // A has not moved: the motion gate holds B anyway
  CHECK(now.held(1) == Approx(1.0f));
  CHECK(now.held(2) == Approx(0.5f));
  CHECK(now.held(3) == Approx(1.0f));
  CHECK(ahead.held(1) == Approx(0.5f));  // one frame ahead
  CHECK(ahead.held(3) == Approx(1.0f));  // A's last frame pushed

  std::vector<float> start(kDims), pose(kDims);
  for (int i = 0; i < kDims; ++i) start[i] = 0.01f * static_cast<float>(i);
  // B stepped (0.2, 0.05, 0.1), every joint with its torso, and its right hand 0.3 m more.
  for (int j = 0; j < 15; ++j)
    for (int axis = 0; axis < 3; ++axis)
      pose[3 * j + axis] = start[3 * j + axis] + (axis == 0 ? 0.2f : axis == 1 ? 0.05f : 0.1f);
  pose[3 * sbu::kRightHand + 2] += 0.3f;
  std::vector<float> eased = pose;
  runtime::return_pose(0.25f, start.data(), kDims, eased.data());
  for (int j = 0; j < 15; ++j)
    for (int axis = 0; axis < 3; ++axis) {
      INFO("joint " << j << ", axis " << axis);
      const float extra = j == sbu::kRightHand && axis == 2 ? 0.25f * 0.3f : 0.0f;
      // The step stays (the torso and so the path); the hand keeps a quarter of its reach.
      CHECK(eased[3 * j + axis] - eased[3 * sbu::kTorso + axis] ==
            Approx(start[3 * j + axis] - start[3 * sbu::kTorso + axis] + extra).margin(1e-6));
    }
  for (int axis = 0; axis < 3; ++axis)
    CHECK(eased[3 * sbu::kTorso + axis] == pose[3 * sbu::kTorso + axis]);
}

TEST_CASE("with the return gate B eases back as A comes back, the runtime and streaming alike",
          "[model][runtime][return_gate]") {
  TempDir dir;
  const Interaction world = a_comes_back(20);
  const testing::NormalisedClip clip = testing::normalised_clip(world);
  torch::NoGradGuard no_grad;
  torch::Tensor unreturned;
  for (bool return_gate : {false, true}) {
    torch::manual_seed(37);
    ReactionGenerator generator(returning_config(return_gate));
    generator->eval();
    generator->output->weight.mul_(10);  // an untrained output moves B too little to see
    const torch::Tensor poses = testing::generated_poses(generator, clip);
    if (!return_gate) {
      unreturned = poses;
      continue;
    }
    const torch::Tensor start_about = about_torso(clip.batch.start[0]);
    const int last = world.a.frames - 1;
    INFO("B's pose about its torso from its start's, last frame: without the gate "
         << (about_torso(unreturned[last]) - start_about).abs().max().item<float>());
    // Where A is back in its first pose (from frame 20 on, seen kLead frames ahead), B's pose
    // about its torso is its start's; without the gate it is not.
    for (int f = 20 - kLead; f <= last; ++f)
      CHECK((about_torso(poses[f]) - start_about).abs().max().item<float>() < 1e-5f);
    CHECK((about_torso(unreturned[last]) - start_about).abs().max().item<float>() > 1e-2f);
    // B's torso, and so its way over the floor, is the gates' alone.
    const torch::Tensor torso = poses.view({-1, 15, 3}).select(1, sbu::kTorso);
    const torch::Tensor unreturned_torso = unreturned.view({-1, 15, 3}).select(1, sbu::kTorso);
    CHECK((torso - unreturned_torso).abs().max().item<float>() < 1e-6f);

    const std::string path = dir.file("returning.safetensors");
    save_generator_safetensors(generator, path);
    const runtime::RuntimeGenerator runtime = runtime::RuntimeGenerator::load(path);
    REQUIRE(runtime.shape().return_gate);
    testing::check_runtime_agreement(poses, runtime, world, clip);
  }
}

TEST_CASE("the return gate of a short clip in a padded batch is the clip's own",
          "[model][return_gate]") {
  // The short clip's A is still moving at its last frame: read kLead frames ahead in the
  // padding, its distance would be 0 and B's pose would snap back to its start.
  Interaction short_world = synthesise_interaction(SynthOptions{}, "s01s02", 3, 1);
  const Interaction long_world = synthesise_interaction(SynthOptions{}, "s02s03", 5, 2);
  short_world.a = short_world.a.slice(0, long_world.a.frames / 2);
  short_world.b = short_world.b.slice(0, long_world.a.frames / 2);
  Interaction short_pair = short_world, long_pair = long_world;
  normalise(short_pair);
  normalise(long_pair);
  torch::NoGradGuard no_grad;
  torch::manual_seed(41);
  ReactionGenerator generator(returning_config(true));
  generator->eval();
  generator->output->weight.mul_(10);
  const Batch alone = make_input_batch({&short_pair.a}, {short_pair.b.positions.data()});
  const Batch both = make_input_batch(
      {&short_pair.a, &long_pair.a}, {short_pair.b.positions.data(), long_pair.b.positions.data()});
  const torch::Tensor by_itself =
      generator->forward(alone.a, alone.mask, alone.lengths, alone.start).poses[0];
  const torch::Tensor in_batch =
      generator->forward(both.a, both.mask, both.lengths, both.start).poses[0];
  const int64_t frames = short_pair.a.frames;
  CHECK((in_batch.narrow(0, 0, frames) - by_itself).abs().max().item<float>() < 1e-5f);
}

TEST_CASE("training with the return gate stays finite, and it needs the gate and SBU's joints",
          "[model][training][return_gate][hostile]") {
  const std::vector<Interaction> data = testing::synthetic(1, {3, 5}, {"s01s02", "s02s03"});
  TempDir dir;
  TrainRequest request = testing::tiny_gated_request(dir.path().string());
  request.config.return_gate = true;
  REQUIRE(train_reaction_gan(request, data, data).epochs_done == 3);
  const runtime::RuntimeGenerator runtime =
      runtime::RuntimeGenerator::load(dir.file("generator.safetensors"));
  REQUIRE(runtime.shape().return_gate);
  Interaction pair = data.front();
  const std::vector<float> b =
      runtime.forward(pair.a.positions.data(), pair.a.frames, nullptr, pair.b.positions.data());
  REQUIRE(b.size() == static_cast<size_t>(pair.a.frames) * kDims);
  for (float value : b) REQUIRE(std::isfinite(value));

  ModelConfig ungated = returning_config(true);
  ungated.motion_gate = false;
  ungated.path_gate = false;
  CHECK_THROWS_WITH(ModelConfig::from_json(ungated.to_json(), "m.json"),
                    Catch::Contains("m.json") && Catch::Contains("'return_gate'") &&
                        Catch::Contains("'motion_gate'"));
  ModelConfig other_joints = returning_config(true);
  other_joints.joints = 20;
  other_joints.path_gate = false;
  other_joints.default_start.clear();
  CHECK_THROWS_WITH(ModelConfig::from_json(other_joints.to_json(), "m.json"),
                    Catch::Contains("'return_gate'") && Catch::Contains("'joints' 15"));
}

// The motion gate (ModelConfig::motion_gate): B moves from its start only as far as A has
// moved from its own, so B stands still while A does. LibTorch, the Eigen runtime and the
// streaming reactor give the same B.
#include <cmath>

#include "core/error.h"
#include "core/normalisation.h"
#include "core/skeleton.h"
#include "datasets/synthetic.h"
#include "model/runtime/live_reactor.h"
#include "model/runtime/reaction_pipeline.h"
#include "model/runtime/runtime_generator.h"
#include "model/runtime/settle.h"
#include "model/runtime/streaming_reactor.h"
#include "model/train/batch.h"
#include "model/train/generator_io.h"
#include "model/train/reaction_model.h"
#include "model/train/trainer.h"
#include "tests/model/runtime_compare.h"
#include "tests/model/synthetic_data.h"
#include "tests/temp_dir.h"

// After the LibTorch headers: c10's logging defines a CHECK macro of its own.
#include <catch2/catch.hpp>

using namespace reactgan;
using reactgan::testing::max_difference;

namespace {

constexpr int kStillFrames = 10;  // A stands still for its first 10 frames
constexpr int kLead = 2;

ModelConfig gated_config(bool gate) {
  ModelConfig config = testing::causal_gated_config(kLead);
  config.motion_gate = gate;
  return config;
}

// A synthetic pair in world space whose A holds its first pose for kStillFrames frames.
Interaction late_a() {
  SynthOptions options;
  Interaction pair = synthesise_interaction(options, "s01s02", 5, 1);
  for (int f = 1; f < kStillFrames; ++f)
    for (int j = 0; j < pair.a.joints; ++j) pair.a.at(f, j) = pair.a.at(0, j);
  return pair;
}

// B's largest joint distance from its start at each frame (normalised, [T, 45]).
std::vector<float> away_from_start(const torch::Tensor& poses, const torch::Tensor& start) {
  const torch::Tensor away = (poses - start.view({1, -1})).abs().amax(1);
  return std::vector<float>(away.data_ptr<float>(), away.data_ptr<float>() + away.numel());
}

// An untrained gated causal model (weights from seed), as the runtime loads it. Without a
// start, B waits where the model places it: its default start, here the recorded B's first
// frame in A's normalised frame, so that B waits at one pose with a start or without.
runtime::RuntimeGenerator waiting_model(const Interaction& world, const std::string& path,
                                        uint64_t seed) {
  ModelConfig config = gated_config(true);
  config.fps = world.a.fps;
  config.default_start =
      apply_transform(normalising_transform(world.a), world.b.slice(0, 1)).positions;
  torch::manual_seed(seed);
  ReactionGenerator generator(config);
  save_generator_safetensors(generator, path);
  return runtime::RuntimeGenerator::load(path);
}

// late_a()'s pair at fps (resampled from 15).
Interaction late_a_at(float fps) {
  Interaction pair = late_a();
  if (fps == pair.a.fps) return pair;
  pair.a = resample_motion(pair.a, fps);
  pair.b = resample_motion(pair.b, fps);
  return pair;
}

// What the live tests share: late_a()'s pair at the model's rate, B's recorded start, and
// a waiting model.
struct LiveSetup {
  explicit LiveSetup(uint64_t seed, float fps = 15.0f)
      : world(late_a_at(fps)),
        runtime(waiting_model(world, dir.file("waiting.safetensors"), seed)) {}
  TempDir dir;
  Interaction world;
  Motion start = world.b.slice(0, 1);
  runtime::RuntimeGenerator runtime;
};

// B's frames from a live reactor fed a frame by frame (from start, or none), those it gives
// while A comes and then at finish; ready_from: the first frame of A that gave one.
struct Streamed {
  std::vector<std::vector<float>> frames;
  int ready_from = -1;
  int pending_at_end = 0;
};
Streamed stream_live(const runtime::RuntimeGenerator& runtime, const Motion& a, const Motion* start,
                     float a_fps = 0) {
  runtime::LiveReactor live(runtime, start ? start->positions.data() : nullptr,
                            /*start_as_posed=*/true, a_fps);
  Streamed streamed;
  for (int f = 0; f < a.frames; ++f)
    if (auto b = live.step(&a.positions[static_cast<size_t>(f) * a.joints * 3])) {
      if (streamed.ready_from < 0) streamed.ready_from = f;
      streamed.frames.push_back(*b);
    }
  streamed.pending_at_end = live.frames_pending();
  for (auto& b : live.finish()) streamed.frames.push_back(b);
  return streamed;
}

// The largest difference of any value of the streamed frames from offline's.
float worst_difference(const std::vector<std::vector<float>>& streamed, const Motion& offline) {
  float worst = 0;
  for (size_t f = 0; f < streamed.size(); ++f)
    for (size_t i = 0; i < streamed[f].size(); ++i)
      worst =
          std::max(worst, std::abs(streamed[f][i] - offline.positions[f * streamed[f].size() + i]));
  return worst;
}

}  // namespace

TEST_CASE("the motion gate holds B at its start until A moves and runtime and streaming agree",
          "[model][runtime][motion_gate]") {
  TempDir dir;
  const Interaction world = late_a();
  const testing::NormalisedClip clip = testing::normalised_clip(world);
  torch::NoGradGuard no_grad;
  std::vector<float> ungated_away;
  for (bool gate : {false, true}) {
    torch::manual_seed(21);
    ReactionGenerator generator(gated_config(gate));
    generator->eval();
    // A wide scale, so that the gate is between 0 and 1 over most of the clip.
    if (gate) generator->motion_gate_log_scale.fill_(std::log(0.3f));
    const torch::Tensor poses = testing::generated_poses(generator, clip);
    const std::vector<float> away = away_from_start(poses, clip.batch.start[0]);
    if (!gate) {
      ungated_away = away;
      continue;
    }
    INFO("B's largest joint distance from its start, frame 0 to 9: ungated "
         << ungated_away[0] << " .. " << ungated_away[kStillFrames - 1]);
    // B may move only once A has, seen kLead frames ahead: frames 0-7 are the start itself.
    for (int t = 0; t + kLead < kStillFrames; ++t) {
      CHECK(away[t] == 0.0f);
      CHECK(ungated_away[t] > 1e-3f);  // without the gate the untrained decoder drifts
    }
    CHECK(away[kStillFrames] > 1e-3f);  // A has moved: so does B

    const std::string path = dir.file("gated.safetensors");
    save_generator_safetensors(generator, path);
    const runtime::RuntimeGenerator runtime = runtime::RuntimeGenerator::load(path);
    REQUIRE(runtime.shape().motion_gate);
    CHECK(runtime.weights().motion_gate_scale == Approx(0.3f));
    testing::check_runtime_agreement(poses, runtime, world, clip);
  }
}

TEST_CASE("a live reactor waits out A's opening idle as react does, with a start or without",
          "[runtime][motion_gate]") {
  const LiveSetup setup(23);
  const int lead = runtime::idle_lead_frames(setup.runtime.shape().fps);
  const int idle = runtime::opening_idle_frames(setup.world.a);
  REQUIRE(idle == kStillFrames - lead);
  // A that stands, then moves; and A that never moves; each with B's start and without.
  for (const bool given_start : {true, false})
    for (const Motion& a : {setup.world.a, setup.world.a.held_first_frame()}) {
      INFO((given_start ? "with a start" : "without a start"));
      const Motion* start = given_start ? &setup.start : nullptr;
      const Motion offline = runtime::react_in_world(setup.runtime, a, start).b;
      const Streamed streamed = stream_live(setup.runtime, a, start);
      CHECK(streamed.ready_from == lead);  // B comes the idle lead (= lookahead) behind A
      CHECK(streamed.pending_at_end == lead);
      REQUIRE(streamed.frames.size() == static_cast<size_t>(a.frames));
      CHECK(worst_difference(streamed.frames, offline) <= 1e-4f);
      // B stands at its start (or the default, placed there) while A does.
      float waiting = 0;
      for (int f = 0; f < idle; ++f)
        for (int i = 0; i < 45; ++i)
          waiting = std::max(waiting, std::abs(streamed.frames[f][i] - setup.start.positions[i]));
      CHECK(waiting <= 1e-4f);
    }
}

TEST_CASE("with the motion gate B stands still for an A that does and training learns its scale",
          "[model][training][motion_gate]") {
  TempDir dir;
  const std::vector<Interaction> data = testing::synthetic(1, {5, 8}, {"s01s02", "s02s03"});
  TrainRequest request = testing::tiny_gated_request(dir.path().string());
  REQUIRE(train_reaction_gan(request, data, data).epochs_done == 3);

  const runtime::RuntimeGenerator runtime =
      runtime::RuntimeGenerator::load(dir.file("generator.safetensors"));
  CHECK(runtime.weights().motion_gate_scale != Approx(0.03f).epsilon(1e-6));  // it trained
  const ReactionModel model = ReactionModel::load(dir.path().string());
  const Motion still_a = data[0].a.held_first_frame();
  const Motion start = data[0].b.slice(0, 1);
  const Reaction still = model.react(still_a, &start);
  for (int f = 0; f < still.b.frames; ++f)
    for (int j = 0; j < still.b.joints; ++j)
      CHECK((still.b.at(f, j) - start.at(0, j)).norm() < 1e-5f);
  const Reaction moving = model.react(data[0].a, &start);
  float farthest = 0;
  for (int f = 0; f < moving.b.frames; ++f)
    farthest = std::max(farthest, (moving.b.at(f, 0) - start.at(0, 0)).norm());
  CHECK(farthest > 1e-3f);  // with A moving, B does
}

TEST_CASE("a model whose gate scale is no finite length is refused naming the tensor",
          "[model][runtime][motion_gate][hostile]") {
  TempDir dir;
  for (float log_scale : {1000.0f, -1000.0f}) {  // exp: infinity, zero
    ReactionGenerator generator(gated_config(true));
    generator->motion_gate_log_scale.detach().fill_(log_scale);
    const std::string path = dir.file("hostile.safetensors");
    save_generator_safetensors(generator, path);
    CHECK_THROWS_WITH(
        runtime::RuntimeGenerator::load(path),
        Catch::Contains("hostile.safetensors") && Catch::Contains("motion_gate_log_scale"));
  }
}

TEST_CASE("config: the motion gate needs a start and a causal model lead within its lookahead",
          "[model][motion_gate]") {
  ModelConfig config = gated_config(true);
  CHECK(ModelConfig::from_json(config.to_json(), "m.json").motion_gate_lead == kLead);
  ModelConfig unconditioned = config;
  unconditioned.condition = "none";
  CHECK_THROWS_WITH(ModelConfig::from_json(unconditioned.to_json(), "m.json"),
                    Catch::Contains("m.json") && Catch::Contains("'condition' start"));
  ModelConfig too_far = config;
  too_far.motion_gate_lead = kLead + 1;
  CHECK_THROWS_WITH(ModelConfig::from_json(too_far.to_json(), "m.json"),
                    Catch::Contains("motion_gate_lead") && Catch::Contains("lookahead"));
}

TEST_CASE("the path gate keeps only the gate's share of B's way over the floor",
          "[runtime][motion_gate][path_gate]") {
  std::vector<float> start(45), pose(45);
  for (int i = 0; i < 45; ++i) start[i] = 0.01f * static_cast<float>(i);
  // B stepped (0.2, 0.05, 0.1) and bent: every joint moved with the torso, the hand more.
  for (int j = 0; j < 15; ++j)
    for (int axis = 0; axis < 3; ++axis)
      pose[3 * j + axis] = start[3 * j + axis] + (axis == 0 ? 0.2f : axis == 1 ? 0.05f : 0.1f);
  pose[3 * sbu::kRightHand + 2] += 0.3f;
  std::vector<float> gated = pose;
  runtime::gate_path(0.25f, start.data(), 45, gated.data());
  for (int j = 0; j < 15; ++j) {
    INFO("joint " << j);
    // x and z lose three quarters of the torso's step; the height and the pose are kept.
    CHECK(gated[3 * j] == Approx(pose[3 * j] - 0.75f * 0.2f));
    CHECK(gated[3 * j + 1] == pose[3 * j + 1]);
    CHECK(gated[3 * j + 2] == Approx(pose[3 * j + 2] - 0.75f * 0.1f));
  }
  CHECK(gated[3 * sbu::kRightHand + 2] - gated[3 * sbu::kTorso + 2] ==
        Approx(pose[3 * sbu::kRightHand + 2] - pose[3 * sbu::kTorso + 2]));

  // The gate measures A's torso over the floor: rising is no way, 3 cm sideways half of one.
  std::vector<float> a_first(45, 0.0f), a_risen(45, 0.0f), a_stepped(45, 0.0f);
  a_risen[3 * sbu::kTorso + 1] = 0.5f;
  a_stepped[3 * sbu::kTorso] = 0.03f;
  runtime::MotionGate gate(0, 0.03f, runtime::GateMeasure::torso_path);
  for (const auto* frame : {&a_first, &a_risen, &a_stepped}) gate.push(frame->data(), 45);
  CHECK(gate.at(0) == 0.0f);
  CHECK(gate.at(1) == 0.0f);
  CHECK(gate.at(2) == Approx(0.5f));
}

TEST_CASE("with the path gate B keeps its place while A's torso does, runtime alike",
          "[model][runtime][path_gate]") {
  TempDir dir;
  // A moves its arms and legs but its torso keeps its place on the floor.
  Interaction world = late_a();
  for (int f = 1; f < world.a.frames; ++f) {
    world.a.at(f, sbu::kTorso).x() = world.a.at(0, sbu::kTorso).x();
    world.a.at(f, sbu::kTorso).z() = world.a.at(0, sbu::kTorso).z();
  }
  for (const bool torso_still : {true, false}) {
    Interaction moving = late_a();
    const Interaction& source = torso_still ? world : moving;
    const testing::NormalisedClip clip = testing::normalised_clip(source);
    torch::NoGradGuard no_grad;
    torch::manual_seed(29);
    ModelConfig config = gated_config(true);
    config.path_gate = true;
    ReactionGenerator generator(config);
    generator->eval();
    generator->motion_gate_log_scale.fill_(std::log(0.3f));
    generator->path_gate_log_scale.fill_(std::log(0.1f));
    const torch::Tensor poses = testing::generated_poses(generator, clip);
    const torch::Tensor torso = poses.view({-1, 15, 3}).select(1, sbu::kTorso);
    const torch::Tensor start_torso = clip.batch.start[0].view({15, 3})[sbu::kTorso];
    const float way =
        (torso - start_torso).index_select(1, torch::tensor({0, 2})).abs().max().item<float>();
    const float pose_moved = (poses - clip.batch.start[0].view({1, -1})).abs().max().item<float>();
    INFO((torso_still ? "A's torso keeps its place" : "A's torso moves")
         << ": B's torso way " << way);
    CHECK(pose_moved > 1e-3f);  // B's pose still answers A's arms and legs
    if (torso_still) CHECK(way < 1e-6f);
    if (!torso_still) CHECK(way > 1e-4f);

    const std::string path = dir.file("path.safetensors");
    save_generator_safetensors(generator, path);
    const runtime::RuntimeGenerator runtime = runtime::RuntimeGenerator::load(path);
    REQUIRE(runtime.shape().path_gate);
    CHECK(runtime.weights().path_gate_scale == Approx(0.1f));
    testing::check_runtime_agreement(poses, runtime, source, clip);
  }
}

TEST_CASE("a path gate with no finite scale is refused, and the gate needs the motion gate",
          "[model][runtime][path_gate][hostile]") {
  TempDir dir;
  ModelConfig config = gated_config(true);
  config.path_gate = true;
  for (float log_scale : {1000.0f, -1000.0f}) {
    ReactionGenerator generator(config);
    generator->path_gate_log_scale.detach().fill_(log_scale);
    const std::string path = dir.file("hostile.safetensors");
    save_generator_safetensors(generator, path);
    CHECK_THROWS_WITH(
        runtime::RuntimeGenerator::load(path),
        Catch::Contains("hostile.safetensors") && Catch::Contains("path_gate_log_scale"));
  }
  config.motion_gate = false;
  CHECK_THROWS_WITH(ModelConfig::from_json(config.to_json(), "m.json"),
                    Catch::Contains("m.json") && Catch::Contains("'path_gate'"));
}

TEST_CASE("a live reactor settles B once A stands and reacts afresh when A moves, as react does",
          "[runtime][motion_gate]") {
  // At SBU's rate, and for a model trained at 30 fps (its waits twice the frames).
  for (const float fps : {15.0f, 30.0f}) {
    INFO("a model at " << fps << " fps");
    const LiveSetup setup(29, fps);
    const Motion& a = setup.world.a;
    const int per_15 = static_cast<int>(fps / 15);  // frames per frame at 15 fps
    // A stands, moves, stands 1.3 s, and goes back the way it came.
    const int moved = a.frames;
    const int stand = 20 * per_15;
    Motion take(moved + stand + (moved - kStillFrames * per_15), a.joints, a.fps);
    for (int f = 0; f < take.frames; ++f) {
      const int source = f < moved ? f : f < moved + stand ? moved - 1 : 2 * moved + stand - 1 - f;
      for (int j = 0; j < take.joints; ++j) take.at(f, j) = a.at(source, j);
    }
    // A has stood 0.8 s after its last step (at 30 fps that step may lie within the 2 cm).
    const int stood = runtime::settle_frame(take, runtime::opening_idle_frames(take));
    const int settle = runtime::settle_frames(fps);
    REQUIRE(settle == 12 * per_15);
    REQUIRE(stood <= moved - 1 + settle);
    REQUIRE(stood >= moved - per_15 + settle);
    for (const bool given_start : {true, false}) {
      INFO((given_start ? "with a start" : "without a start"));
      const Motion* start = given_start ? &setup.start : nullptr;
      const Motion offline = runtime::react_in_world(setup.runtime, take, start).b;
      // B rests from the ease's end after it settles until the model takes it on again.
      const int rested = stood + runtime::settle_ease_frames(fps);
      const int again = moved + stand - runtime::idle_lead_frames(fps);
      for (int f = rested + 1; f <= again; ++f)
        CHECK((offline.at(f, sbu::kTorso) - offline.at(rested, sbu::kTorso)).norm() < 1e-4f);
      CHECK((offline.at(take.frames - 1, sbu::kTorso) - offline.at(again, sbu::kTorso)).norm() >
            1e-3f);
      const Streamed streamed = stream_live(setup.runtime, take, start);
      REQUIRE(streamed.frames.size() == static_cast<size_t>(take.frames));
      CHECK(worst_difference(streamed.frames, offline) <= 1e-4f);
    }
  }
}

TEST_CASE("a live reactor at the caller's frame rate gives what react gives a clip at it",
          "[runtime][motion_gate][live]") {
  const LiveSetup setup(31);  // a model at 15 fps
  // A stands, moves, stands 2 s (so that B settles) and goes back: at SBU's 15 fps...
  const Motion& a = setup.world.a;
  Motion take(2 * a.frames + 30, a.joints, a.fps);
  for (int f = 0; f < take.frames; ++f) {
    const int source = f < a.frames ? f : f < a.frames + 30 ? a.frames - 1 : take.frames - 1 - f;
    for (int j = 0; j < take.joints; ++j) take.at(f, j) = a.at(source, j);
  }
  // ...and as a game or a mocap take gives it.
  for (const float fps : {24.0f, 30.0f, 60.0f, 120.0f}) {
    const Motion at_rate = resample_motion(take, fps);
    for (const bool given_start : {true, false}) {
      INFO(fps << " fps, " << (given_start ? "with a start" : "without a start"));
      const Motion* start = given_start ? &setup.start : nullptr;
      const Motion offline = runtime::react_in_world(setup.runtime, at_rate, start).b;
      const Streamed streamed = stream_live(setup.runtime, at_rate, start, fps);
      REQUIRE(streamed.frames.size() == static_cast<size_t>(at_rate.frames));
      CHECK(worst_difference(streamed.frames, offline) <= 1e-4f);
      // B comes no more than 4 model frames (267 ms) behind A: the look-ahead's 2, and at
      // most one more for each blend (about 200 ms, measured with the shipped model).
      const int behind = static_cast<int>(std::ceil(4 * fps / 15)) + 1;
      CHECK(streamed.ready_from <= behind);
      CHECK(streamed.pending_at_end <= behind);
    }
  }
  // A frame rate that is none is refused by name.
  CHECK_THROWS_WITH(runtime::LiveReactor(setup.runtime, nullptr, false, -30.0f),
                    Catch::Contains("frame rate") && Catch::Contains("-30"));
  CHECK_THROWS_WITH(runtime::LiveReactor(setup.runtime, nullptr, false, std::nanf("")),
                    Catch::Contains("frame rate"));
}

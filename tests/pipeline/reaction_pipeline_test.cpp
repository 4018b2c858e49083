// The one reaction pipeline (normalise, resample, forward, windows, resample back, ease into
// the start, denormalise), driven by generators whose answer is known by hand.
#include "model/runtime/reaction_pipeline.h"

#include <cmath>

#include <catch2/catch.hpp>

#include "core/normalisation.h"
#include "core/skeleton.h"
#include "datasets/synthetic.h"
#include "model/runtime/settle.h"

using namespace reactgan;

namespace {

// B = A, in A's normalised frame: the world B must then be A itself.
std::vector<float> copy_of_a(const float* a, int frames, std::vector<float>* attention,
                             const float*) {
  if (attention) attention->assign(static_cast<size_t>(frames) * frames, 1.0f / frames);
  return std::vector<float>(a, a + static_cast<size_t>(frames) * sbu::kJointCount * 3);
}

double worst_distance(const Motion& x, const Motion& y) {
  REQUIRE(x.frames == y.frames);
  double worst = 0;
  for (int f = 0; f < x.frames; ++f)
    for (int j = 0; j < x.joints; ++j)
      worst = std::max<double>(worst, (x.at(f, j) - y.at(f, j)).norm());
  return worst;
}

// A walking in a straight line at constant speed: linear in time, so resampling is exact.
Motion walking_pose(int frames, float fps, const Interaction& source) {
  Motion walk(frames, sbu::kJointCount, fps);
  for (int f = 0; f < frames; ++f)
    for (int j = 0; j < walk.joints; ++j)
      walk.at(f, j) = source.a.at(0, j) + Eigen::Vector3f(0.2f, 0.0f, 0.5f) * (f / fps);
  return walk;
}

// A model whose B goes along with A's pelvis from its start and drifts 1 cm a frame
// besides, as a decoder's ramp runs on; each call's frame count into frames_seen.
runtime::ForwardPass ramp_model(std::vector<int>& frames_seen) {
  return [&frames_seen](const float* a_in, int frames, std::vector<float>*, const float* start) {
    frames_seen.push_back(frames);
    std::vector<float> b(static_cast<size_t>(frames) * sbu::kJointCount * 3);
    for (int t = 0; t < frames; ++t)
      for (int j = 0; j < sbu::kJointCount; ++j)
        for (int axis = 0; axis < 3; ++axis) {
          const size_t pelvis = static_cast<size_t>(t) * 45 + 3 * sbu::kLeftHip + axis;
          b[static_cast<size_t>(t) * 45 + 3 * j + axis] = start[3 * j + axis] + a_in[pelvis] -
                                                          a_in[3 * sbu::kLeftHip + axis] +
                                                          (axis == 0 ? 0.01f * t : 0.0f);
        }
    return b;
  };
}

// A that walks `walking` frames, stands `standing`, then walks on for `walking` more.
Motion walk_stand_walk(int walking, int standing, float fps, const Interaction& source) {
  const int frames = 2 * walking + standing;
  const Motion walk = walking_pose(frames, fps, source);
  Motion a = walk;
  for (int f = 0; f < frames; ++f) {
    const int walked = f < walking ? f : f < walking + standing ? walking - 1 : f - standing;
    for (int j = 0; j < a.joints; ++j) a.at(f, j) = walk.at(walked, j);
  }
  return a;
}

}  // namespace

TEST_CASE("react_in_world: a generator that answers A gives back A in the world", "[pipeline]") {
  const Interaction kick = synthesise_interaction(SynthOptions{}, "s01s02", 3, 0);
  const runtime::ReactionModelInfo model{15.0f, false, true, {}};
  const runtime::WorldReaction same =
      runtime::react_in_world(copy_of_a, model, kick.a, nullptr, true);
  CHECK_FALSE(same.resampled);
  CHECK(worst_distance(same.b, kick.a) < 1e-5);
  // b_normalised is A in its own normalised frame; the attention map is frames x frames.
  CHECK(worst_distance(same.b_normalised, apply_transform(normalising_transform(kick.a), kick.a)) <
        1e-6);
  CHECK(same.attention_frames == kick.a.frames);
  CHECK(same.attention.size() == static_cast<size_t>(kick.a.frames) * kick.a.frames);
}

TEST_CASE("react_in_world: A at another frame rate is resampled to the model's and B back",
          "[pipeline]") {
  const Interaction kick = synthesise_interaction(SynthOptions{}, "s01s02", 3, 0);
  const Motion walk = walking_pose(61, 60.0f, kick);  // 1 s at 60 fps
  int frames_seen = 0;
  const runtime::ForwardPass counting = [&](const float* a, int frames,
                                            std::vector<float>* attention, const float* start) {
    frames_seen = frames;
    return copy_of_a(a, frames, attention, start);
  };
  const runtime::WorldReaction reaction =
      runtime::react_in_world(counting, {15.0f, false, false, {}}, walk, nullptr);
  CHECK(reaction.resampled);
  CHECK(frames_seen == 16);  // 1 s at the model's 15 fps: frames 0..15
  CHECK(reaction.b.frames == 61);
  CHECK(reaction.b.fps == 60.0f);
  CHECK(worst_distance(reaction.b, walk) < 1e-4);  // linear motion: interpolation is exact
}

TEST_CASE("react_in_world: long clips of start-conditioned models react in windows", "[pipeline]") {
  const Interaction kick = synthesise_interaction(SynthOptions{}, "s01s02", 3, 0);
  const Motion walk = walking_pose(300, 15.0f, kick);
  std::vector<int> windows;
  std::vector<bool> started;
  const runtime::ForwardPass recording = [&](const float* a, int frames,
                                             std::vector<float>* attention, const float* start) {
    windows.push_back(frames);
    started.push_back(start != nullptr);
    return copy_of_a(a, frames, attention, start);
  };
  const Motion start = walk.slice(0, 1);
  const runtime::WorldReaction reaction =
      runtime::react_in_world(recording, {15.0f, true, true, {}}, walk, &start);
  CHECK(windows == std::vector<int>{runtime::kReactWindow, runtime::kReactWindow, 44});
  CHECK(started == std::vector<bool>{true, true, true});  // each from where B ended before
  // Each window normalised on its own first frame of A and back: B = A, every frame.
  CHECK(worst_distance(reaction.b, walk) < 1e-4);
  // With the attention map asked for, one call sees the whole clip.
  windows.clear();
  const runtime::WorldReaction whole =
      runtime::react_in_world(recording, {15.0f, true, true, {}}, walk, &start, true);
  CHECK(windows == std::vector<int>{300});
  CHECK(whole.attention_frames == 300);
}

TEST_CASE("react_in_world: a conditioned B starts exactly at its start pose", "[pipeline]") {
  const Interaction shake = synthesise_interaction(SynthOptions{}, "s01s02", 5, 0);
  // A generator whose B is A: B's start (the recorded B's first frame) is far from it, and
  // the first frame must still be exactly the start pose.
  const Motion start = shake.b.slice(0, 1);
  const runtime::WorldReaction reaction =
      runtime::react_in_world(copy_of_a, {15.0f, true, true, {}}, shake.a, &start);
  for (int j = 0; j < start.joints; ++j)
    CHECK((reaction.b.at(0, j) - start.at(0, j)).norm() < 1e-4f);
  // Unconditioned models ignore the start.
  const runtime::WorldReaction free =
      runtime::react_in_world(copy_of_a, {15.0f, false, true, {}}, shake.a, &start);
  CHECK(worst_distance(free.b, shake.a) < 1e-5);
}

TEST_CASE("react_in_world: B waits out A's opening idle and the model reacts from A's start",
          "[pipeline]") {
  const Interaction shake = synthesise_interaction(SynthOptions{}, "s01s02", 5, 0);
  // A stands for 20 frames (1.3 s at 15 fps), then walks at 0.54 m/s: 3.6 cm a frame.
  Motion a = walking_pose(60, 15.0f, shake);
  for (int f = 59; f >= 0; --f)
    for (int j = 0; j < a.joints; ++j) a.at(f, j) = a.at(std::max(f - 19, 0), j);
  const int idle = 20 - 2;  // the idle lead: 2 frames at 15 fps
  REQUIRE(runtime::idle_lead_frames(15.0f) == 2);
  REQUIRE(runtime::opening_idle_frames(a) == idle);
  std::vector<int> frames_seen;
  std::vector<Eigen::Vector3f> first_pelvis;
  const runtime::ForwardPass recording = [&](const float* a_in, int frames,
                                             std::vector<float>* attention, const float* start) {
    frames_seen.push_back(frames);
    first_pelvis.push_back(0.5f * (Eigen::Map<const Eigen::Vector3f>(a_in + 3 * sbu::kLeftHip) +
                                   Eigen::Map<const Eigen::Vector3f>(a_in + 3 * sbu::kRightHip)));
    return copy_of_a(a_in, frames, attention, start);
  };
  const Motion start = shake.b.slice(0, 1);
  const runtime::WorldReaction reaction =
      runtime::react_in_world(recording, {15.0f, true, true, {}}, a, &start, true);
  // The model sees A from 2 frames before it moves, normalised on that frame as a cut clip.
  REQUIRE(frames_seen == std::vector<int>{60 - idle});
  CHECK(first_pelvis[0].norm() < 1e-5f);
  // Until then B stands exactly at its start.
  REQUIRE(reaction.b.frames == 60);
  for (int f = 0; f < idle; ++f)
    for (int j = 0; j < start.joints; ++j)
      CHECK((reaction.b.at(f, j) - start.at(0, j)).norm() < 1e-4f);
  // The attention map covers the whole clip, the waiting frames' rows empty.
  REQUIRE(reaction.attention.size() == 60u * 60u);
  for (int t : {0, idle - 1, idle, 59}) {
    float row = 0;
    for (int s = 0; s < 60; ++s) row += reaction.attention[static_cast<size_t>(t) * 60 + s];
    CHECK(row == Approx(t < idle ? 0.0f : 1.0f).margin(1e-5));
  }
  // An A that never moves: B waits throughout, the model sees one frame.
  frames_seen.clear();
  const Motion still = a.slice(0, 15);
  CHECK(runtime::opening_idle_frames(still) == 15);
  const runtime::WorldReaction waiting =
      runtime::react_in_world(recording, {15.0f, true, true, {}}, still, &start);
  CHECK(frames_seen == std::vector<int>{1});
  for (int f = 0; f < 14; ++f) CHECK((waiting.b.at(f, 0) - start.at(0, 0)).norm() < 1e-4f);
  // An unconditioned model places B itself, as does a conditioned one with neither a start
  // nor a default start: nothing waits.
  frames_seen.clear();
  runtime::react_in_world(recording, {15.0f, false, true, {}}, a, &start);
  runtime::react_in_world(recording, {15.0f, true, true, {}}, a, nullptr);
  CHECK(frames_seen == std::vector<int>{60, 60});
  // Without a start, B waits at the model's default start, placed by A's first frame (here
  // the recorded B's first frame in A's normalised frame, so it waits there in the world),
  // and the model reacts from A's start as with one.
  frames_seen.clear();
  const std::vector<float> default_start =
      apply_transform(normalising_transform(a), start).positions;
  const runtime::WorldReaction unstarted =
      runtime::react_in_world(recording, {15.0f, true, true, default_start}, a, nullptr);
  CHECK(frames_seen == std::vector<int>{60 - idle});
  for (int f = 0; f < idle; ++f)
    for (int j = 0; j < start.joints; ++j)
      CHECK((unstarted.b.at(f, j) - start.at(0, j)).norm() < 1e-4f);
  CHECK(worst_distance(unstarted.b, reaction.b) < 1e-4);  // as if that start were given
}

TEST_CASE(
    "react_in_world: once A has stood after moving B eases to rest, and reacts afresh "
    "when A moves again",
    "[pipeline]") {
  const Interaction shake = synthesise_interaction(SynthOptions{}, "s01s02", 5, 0);
  // A walks 20 frames, stands 30 (2 s at 15 fps), then walks on for 20.
  const Motion a = walk_stand_walk(20, 30, 15.0f, shake);
  std::vector<int> frames_seen;
  const runtime::ForwardPass ramp = ramp_model(frames_seen);
  const Motion start = shake.b.slice(0, 1);
  const runtime::WorldReaction reaction =
      runtime::react_in_world(ramp, {15.0f, true, false, {}}, a, &start);
  const Motion& b = reaction.b_normalised;
  // A has stood 12 frames (0.8 s) by frame 31: the model saw A to there, then from the
  // idle lead's 2 frames before A walks on (frame 50).
  REQUIRE(runtime::settle_frames(15.0f) == 12);
  const int settled = 19 + 12;
  const int again = 50 - 2;
  REQUIRE(frames_seen == std::vector<int>{settled + 1, 70 - again});
  const auto step = [&b](int f) { return (b.at(f, 0) - b.at(f - 1, 0)).norm(); };
  REQUIRE(step(settled) == Approx(0.01f).margin(1e-5));  // the ramp's step, A standing
  // B eases out of that step: half of it, a quarter, an eighth, a sixteenth, then rests.
  REQUIRE(runtime::settle_ease_frames(15.0f) == 4);
  for (int k = 1; k <= 4; ++k)
    CHECK(step(settled + k) == Approx(0.01f * std::pow(0.5f, k)).margin(1e-5));
  for (int f = settled + 4 + 1; f <= again; ++f)
    CHECK(step(f) < 1e-5f);  // and waits where it stopped, into A's next move
  // Without the settle it would have drifted 0.18 m through the stand; it goes 0.94 cm.
  CHECK((b.at(again, 0) - b.at(settled, 0)).norm() == Approx(0.009375f).margin(1e-5));
  // The model goes on from where B stands: B walks on with A.
  CHECK((b.at(69, 0) - b.at(again, 0)).norm() > 0.5f);
  // A that stands only at its very end, or not long enough, is one stretch.
  frames_seen.clear();
  runtime::react_in_world(ramp, {15.0f, true, false, {}}, a.slice(0, settled), &start);
  CHECK(frames_seen == std::vector<int>{settled});
  // An unconditioned model places B itself throughout: nothing settles.
  frames_seen.clear();
  runtime::react_in_world(ramp, {15.0f, false, false, {}}, a, &start);
  CHECK(frames_seen == std::vector<int>{70});
  // Nor does A's opening idle count as standing, B waiting or not (here it does not: no
  // start and no default start to wait at).
  frames_seen.clear();
  Motion late = a;
  for (int f = 0; f < 70; ++f)
    for (int j = 0; j < a.joints; ++j) late.at(f, j) = a.at(std::max(f - 20, 0), j);
  const runtime::ForwardPass copying = [&](const float* a_in, int frames,
                                           std::vector<float>* attention, const float* start) {
    frames_seen.push_back(frames);
    return copy_of_a(a_in, frames, attention, start);
  };
  runtime::react_in_world(copying, {15.0f, true, false, {}}, late.slice(0, 40), nullptr);
  CHECK(frames_seen == std::vector<int>{40});
}

TEST_CASE("react_in_world: a model at 30 fps waits and settles as long in seconds as at 15",
          "[pipeline]") {
  const Interaction shake = synthesise_interaction(SynthOptions{}, "s01s02", 5, 0);
  // The 15 fps test's take at 30 fps: A walks 40 frames, stands 60, walks on for 40.
  const Motion a = walk_stand_walk(40, 60, 30.0f, shake);
  std::vector<int> frames_seen;
  const runtime::ForwardPass ramp = ramp_model(frames_seen);
  const Motion start = shake.b.slice(0, 1);
  const Motion b = runtime::react_in_world(ramp, {30.0f, true, false, {}}, a, &start).b_normalised;
  // 0.8 s is 24 frames: A has stood by frame 38 + 24 (at 1.8 cm a frame, its last step
  // lies within the 2 cm too); the model takes A on again 4 frames (133 ms) before A is
  // 2 cm on (frame 101).
  const int settled = 38 + 24;
  const int again = 101 - 4;
  REQUIRE(frames_seen == std::vector<int>{settled + 1, 140 - again});
  // B eases over 8 frames (267 ms), its step shrinking by half every two frames.
  const auto step = [&b](int f) { return (b.at(f, 0) - b.at(f - 1, 0)).norm(); };
  REQUIRE(step(settled) == Approx(0.01f).margin(1e-5));
  for (int k = 1; k <= 8; ++k)
    CHECK(step(settled + k) == Approx(0.01f * std::pow(0.5f, 0.5f * k)).margin(1e-5));
  for (int f = settled + 9; f <= again; ++f) CHECK(step(f) < 1e-5f);
  // And B waits out an opening idle of 1 s until 4 frames before A is 2 cm on (frame 32).
  Motion late = a;
  for (int f = 0; f < a.frames; ++f)
    for (int j = 0; j < a.joints; ++j) late.at(f, j) = a.at(std::max(f - 30, 0), j);
  CHECK(runtime::opening_idle_frames(late) == 32 - 4);
}

#include "model/train/losses.h"

#include <catch2/catch.hpp>

#include "core/skeleton.h"

using namespace reactgan;

namespace {
// One batch row of `frames` frames, 15 joints, filled by fn(frame, joint) -> (x,y,z).
template <typename Fn>
torch::Tensor poses(int frames, Fn fn) {
  torch::Tensor out = torch::zeros({1, frames, 45});
  for (int t = 0; t < frames; ++t)
    for (int j = 0; j < 15; ++j) {
      const auto [x, y, z] = fn(t, j);
      out[0][t][3 * j] = x, out[0][t][3 * j + 1] = y, out[0][t][3 * j + 2] = z;
    }
  return out;
}
}  // namespace

TEST_CASE("L1 loss by hand, padding ignored", "[model][losses]") {
  const torch::Tensor truth = torch::zeros({1, 3, 45});
  torch::Tensor predicted = torch::zeros({1, 3, 45});
  predicted[0][0][0] = 0.3f;  // frame 0: |0.3| + |-0.1| = 0.4
  predicted[0][0][5] = -0.1f;
  predicted[0][1][7] = 0.2f;  // frame 1: 0.2
  predicted[0][2][0] = 9.0f;  // padding
  const torch::Tensor mask = torch::tensor({{1.f, 1.f, 0.f}});
  CHECK(l1_loss(predicted, truth, mask).item<float>() == Approx(0.3f));  // (0.4 + 0.2) / 2
}

TEST_CASE("shift-tolerant L1 and articulation forgive a reaction a frame early or late, per clip",
          "[model][losses]") {
  // B's right hand moves 0.1 m per step of `hand`; the recording's rises at frame 3.
  auto moving = [](std::vector<float> hand) {
    return poses(static_cast<int>(hand.size()), [=](int t, int j) {
      return std::tuple{j == sbu::kRightHand ? 0.1f * hand[t] : 0.0f, 0.0f, 0.0f};
    });
  };
  const torch::Tensor mask = torch::ones({1, 6});
  const torch::Tensor recorded = moving({0, 0, 0, 1, 2, 2});
  const torch::Tensor early = moving({0, 0, 1, 2, 2, 2});      // a frame early
  const torch::Tensor two_early = moving({0, 1, 2, 2, 2, 2});  // two frames early
  // At shift 0 it is L1 itself: (0.1 + 0.1) / 6 frames.
  CHECK(shift_tolerant_l1_loss(early, recorded, mask, 0).item<float>() ==
        Approx(l1_loss(early, recorded, mask).item<float>()));
  CHECK(l1_loss(early, recorded, mask).item<float>() == Approx(0.2f / 6));
  // Within the shift the timing is free; beyond it the nearest shift counts: two frames
  // early against one frame's shift leaves (0.1 + 0.1) / 6, against frame by frame's 0.4 / 6.
  CHECK(shift_tolerant_l1_loss(early, recorded, mask, 1).item<float>() == Approx(0.0).margin(1e-6));
  CHECK(shift_tolerant_l1_loss(two_early, recorded, mask, 1).item<float>() == Approx(0.2f / 6));
  CHECK(l1_loss(two_early, recorded, mask).item<float>() == Approx(0.4f / 6));
  CHECK(shift_tolerant_l1_loss(two_early, recorded, mask, 2).item<float>() ==
        Approx(0.0).margin(1e-6));
  // Each clip takes its own shift: one early and one late B both cost nothing.
  const torch::Tensor late = moving({0, 0, 0, 0, 1, 2});
  CHECK(shift_tolerant_l1_loss(torch::cat({early, late}), torch::cat({recorded, recorded}),
                               torch::ones({2, 6}), 1)
            .item<float>() == Approx(0.0).margin(1e-6));
  // The recording is held at its last real frame, never read from the padding: a clip of
  // four real frames (then 9 m of padding) against a B a frame early.
  const torch::Tensor padded = moving({0, 0, 0, 1, 90, 90});
  const torch::Tensor four = torch::tensor({{1.f, 1.f, 1.f, 1.f, 0.f, 0.f}});
  CHECK(shift_tolerant_l1_loss(moving({0, 0, 1, 1, 0, 0}), padded, four, 1).item<float>() ==
        Approx(0.0).margin(1e-6));
  // The articulation term (the pose about the torso) takes the same shift.
  CHECK(articulation_loss(early, recorded, mask).item<float>() == Approx(0.2f / 6));
  CHECK(articulation_loss(early, recorded, mask, 1).item<float>() == Approx(0.0).margin(1e-6));
  // Its gradient is finite and reaches B.
  torch::Tensor b = two_early.clone().requires_grad_(true);
  shift_tolerant_l1_loss(b, recorded, mask, 1).backward();
  CHECK(torch::isfinite(b.grad()).all().item<bool>());
  CHECK(b.grad().abs().sum().item<float>() > 0);
}

TEST_CASE("bone loss against one uniform reference skeleton", "[model][losses]") {
  const auto bones = skeleton_bones();
  REQUIRE(bones.size() == 14);
  // Every joint 0.1 m further along x than... all joints at x = 0.1 * joint index: each bone
  // length is 0.1 * |child - parent|.
  const torch::Tensor predicted = poses(2, [](int, int j) {
    return std::tuple{0.1f * j, 0.f, 0.f};
  });
  std::vector<float> expected_lengths;
  for (const auto& [child, parent] : bones)
    expected_lengths.push_back(0.1f * std::abs(child - parent));
  const torch::Tensor mask = torch::ones({1, 2});
  CHECK(bone_loss(predicted, mask, bones, torch::tensor(expected_lengths)).item<float>() ==
        Approx(0.0f).margin(1e-6));
  // Each reference 0.05 m longer: 14 bones x 0.05 per frame.
  std::vector<float> longer = expected_lengths;
  for (float& length : longer) length += 0.05f;
  CHECK(bone_loss(predicted, mask, bones, torch::tensor(longer)).item<float>() ==
        Approx(0.7f).epsilon(1e-4));
}

TEST_CASE("continuity loss by hand - k = 1 is constant", "[model][losses]") {
  // Joint 0 moves 0.1 m per frame along x, the rest stay: ||x_{t+1}-x_t||^2 = 0.01,
  // ||x_{t+2}-x_t||^2 = 0.04, so each term is |0.01 - 0.04 + lambda|.
  const torch::Tensor moving = poses(5, [](int t, int j) {
    return std::tuple{j == 0 ? 0.1f * t : 0.f, 0.f, 0.f};
  });
  const torch::Tensor mask = torch::ones({1, 5});
  CHECK(continuity_loss(moving, mask, 2, 1, 0.001f).item<float>() == Approx(0.029f).epsilon(1e-4));
  CHECK(continuity_loss(moving, mask, 2, 1, 0.05f).item<float>() == Approx(0.02f).epsilon(1e-4));
  CHECK(continuity_loss(moving, mask, 1, 1, 0.1f).item<float>() == Approx(0.1f).epsilon(1e-5));
  // A jittering joint costs more than a smooth one.
  const torch::Tensor jitter = poses(5, [](int t, int j) {
    return std::tuple{j == 0 ? 0.1f * (t % 2) : 0.f, 0.f, 0.f};
  });
  CHECK(continuity_loss(jitter, mask, 2, 1, 0.001f).item<float>() == Approx(0.011f).epsilon(1e-4));
  // Only t with t + k dt a real frame count: with 3 real frames, only t = 0.
  const torch::Tensor short_mask = torch::tensor({{1.f, 1.f, 1.f, 0.f, 0.f}});
  CHECK(continuity_loss(jitter, short_mask, 2, 1, 0.001f).item<float>() ==
        Approx(0.011f).epsilon(1e-4));
}

TEST_CASE("adversarial losses match the formulas", "[model][losses]") {
  // Two classes + synthetic. Logits chosen so probabilities are easy to write down.
  DiscriminatorOutput real{torch::tensor({0.0f}), torch::log(torch::tensor({{0.6f, 0.3f, 0.1f}}))};
  DiscriminatorOutput fake{torch::tensor({0.0f}), torch::log(torch::tensor({{0.2f, 0.3f, 0.5f}}))};
  const torch::Tensor labels = torch::tensor({0}, torch::kLong);
  // D_b: sigmoid(0) = 0.5; BCE(0.5, 0.9) + BCE(0.5, 0) = 2 log 2.
  CHECK(discriminator_unsupervised_loss(real, fake, 0.9f).item<float>() ==
        Approx(2 * std::log(2.0)).epsilon(1e-5));
  // D_m: -(0.9 log 0.6 + 0.1 log 0.1) - log 0.5.
  CHECK(discriminator_supervised_loss(real, fake, labels, 0.9f).item<float>() ==
        Approx(-(0.9 * std::log(0.6) + 0.1 * std::log(0.1)) - std::log(0.5)).epsilon(1e-5));
  // G: -log sigmoid(0) = log 2.
  CHECK(generator_unsupervised_loss(fake).item<float>() == Approx(std::log(2.0)).epsilon(1e-5));
  // G: -log [p(y | y < N+1) / p(N+1)] = -log[(0.2 / 0.5) / 0.5].
  CHECK(generator_supervised_loss(fake, labels).item<float>() ==
        Approx(-std::log(0.4 / 0.5)).epsilon(1e-5));
}

TEST_CASE("motion loss counts how far B moves, not where to", "[model][losses]") {
  const torch::Tensor mask = torch::ones({1, 4});
  // Every joint steps 0.1 m a frame along +x; the mirror steps along -x, as far.
  const torch::Tensor forward = poses(4, [](int t, int j) {
    return std::tuple{0.1f * t + j, 0.0f, 0.0f};
  });
  const torch::Tensor backward = poses(4, [](int t, int j) {
    return std::tuple{-0.1f * t + j, 0.0f, 0.0f};
  });
  const torch::Tensor standing = poses(4, [](int, int j) {
    return std::tuple{float(j), 0.0f, 0.0f};
  });
  CHECK(motion_loss(backward, forward, mask).item<float>() == Approx(0.0).margin(1e-4));
  // Standing still against the step: 15 joints x (0 + 0.1 + 0.2 + 0.3) / 4 frames.
  CHECK(motion_loss(standing, forward, mask).item<float>() == Approx(15 * 0.6 / 4).epsilon(1e-3));
  // Padding does not count: only frames 0-1 are real.
  const torch::Tensor short_mask = torch::tensor({{1.0f, 1.0f, 0.0f, 0.0f}});
  CHECK(motion_loss(standing, forward, short_mask).item<float>() ==
        Approx(15 * 0.1 / 2).epsilon(1e-3));
  // Its gradient exists at frame 0, where both distances are 0.
  const torch::Tensor leaf = standing.clone().requires_grad_(true);
  motion_loss(leaf, forward, mask).backward();
  CHECK(torch::isfinite(leaf.grad()).all().item<bool>());
}

TEST_CASE("velocity loss compares frame-to-frame steps, padding ignored", "[model][losses]") {
  const torch::Tensor walk = poses(4, [](int t, int) { return std::tuple{0.1f * t, 0.0f, 0.0f}; });
  const torch::Tensor shifted = poses(4, [](int t, int) {
    return std::tuple{0.1f * t + 5.0f, 0.0f, 0.0f};
  });
  const torch::Tensor standing = poses(4, [](int, int) { return std::tuple{0.0f, 0.0f, 0.0f}; });
  const torch::Tensor mask = torch::ones({1, 4});
  CHECK(velocity_loss(shifted, walk, mask).item<float>() == Approx(0.0).margin(1e-5));
  CHECK(velocity_loss(standing, walk, mask).item<float>() == Approx(15 * 0.1).epsilon(1e-4));
  const torch::Tensor one_pair = torch::tensor({{1.0f, 1.0f, 0.0f, 0.0f}});
  CHECK(velocity_loss(standing, walk, one_pair).item<float>() == Approx(15 * 0.1).epsilon(1e-4));
}

TEST_CASE("peak speed loss compares B's fastest moment over 5 frames, whenever it comes",
          "[model][losses]") {
  // Every joint holds, steps 0.1 m a frame along +x for frames 4-8, then holds (12 frames).
  auto burst = [](int from) {
    return poses(12, [from](int t, int j) {
      return std::tuple{0.1f * std::clamp(t - from, 0, 4) + j, 0.0f, 0.0f};
    });
  };
  const torch::Tensor person = burst(4), later = burst(6);
  const torch::Tensor standing = poses(12, [](int, int j) {
    return std::tuple{float(j), 0.0f, 0.0f};
  });
  const torch::Tensor mask = torch::ones({1, 12});
  // The same burst two frames later costs nothing: the term does not ask when.
  CHECK(peak_speed_loss(later, person, mask).item<float>() == Approx(0.0).margin(1e-5));
  // Averaged over 5 frames the burst's positions are 0, 0.02, 0.06, 0.12, 0.2, 0.28, 0.34
  // and 0.38 m: its fastest smoothed step is 0.08 m, which standing still misses at each
  // of the 15 joints.
  CHECK(peak_speed_loss(standing, person, mask).item<float>() == Approx(15 * 0.08).epsilon(1e-3));
  // Padding does not count: with only frames 0-5 real, the step from the window of frames
  // 0-4 to that of 1-5 (0 to 0.02 m) is all there is.
  const torch::Tensor short_mask = torch::cat({torch::ones({1, 6}), torch::zeros({1, 6})}, 1);
  CHECK(peak_speed_loss(standing, person, short_mask).item<float>() ==
        Approx(15 * 0.02).epsilon(1e-3));
  // A clip too short for a full step scores 0; a still B has a finite gradient.
  CHECK(
      peak_speed_loss(standing, person, torch::cat({torch::ones({1, 5}), torch::zeros({1, 7})}, 1))
          .item<float>() == 0.0f);
  // Weighed per clip (train --peak-classes): a clip of weight 0 does not count.
  const torch::Tensor two_b = torch::cat({standing, person}),
                      two_truth = torch::cat({person, person});
  const torch::Tensor two_masks = torch::ones({2, 12});
  CHECK(peak_speed_loss(two_b, two_truth, two_masks).item<float>() ==
        Approx(15 * 0.08 / 2).epsilon(1e-3));
  CHECK(peak_speed_loss(two_b, two_truth, two_masks, torch::tensor({1.0f, 0.0f})).item<float>() ==
        Approx(15 * 0.08).epsilon(1e-3));
  CHECK(peak_speed_loss(two_b, two_truth, two_masks, torch::tensor({0.0f, 1.0f})).item<float>() ==
        Approx(0.0).margin(1e-5));
  const torch::Tensor leaf = standing.clone().requires_grad_(true);
  peak_speed_loss(leaf, person, mask).backward();
  CHECK(torch::isfinite(leaf.grad()).all().item<bool>());
  // A B that moves a little is pulled towards the person's peak.
  const torch::Tensor slow = (burst(4) * 0.5f + standing * 0.5f).clone().requires_grad_(true);
  peak_speed_loss(slow, person, mask).backward();
  CHECK(slow.grad().abs().sum().item<float>() > 0.0f);
}

TEST_CASE("timing loss compares when B moves and not how far", "[model][losses]") {
  // B's right hand rises and falls back over six frames (movement 0 1 2 2 1 0 x 0.1 m / 15).
  const std::vector<float> bump = {0, 1, 2, 2, 1, 0};
  auto moving = [](std::vector<float> curve, float size) {
    return poses(static_cast<int>(curve.size()), [=](int t, int j) {
      return std::tuple{0.0f, j == sbu::kRightHand ? size * curve[t] : 0.0f, 0.0f};
    });
  };
  const torch::Tensor mask = torch::ones({1, 6});
  const torch::Tensor recorded = moving(bump, 0.1f);
  // Three times the movement at the same times: the shape is right.
  CHECK(timing_loss(moving(bump, 0.3f), recorded, mask).item<float>() == Approx(0.0).margin(1e-4));
  // An even ramp over the clip is uncorrelated with the rise and fall (by hand: the centred
  // products -2.5 0 -0.5 0.5 0 2.5 sum to 0); a B that sets off as the recording's eases is
  // anti-correlated (by hand: -1 / sqrt(4.833 x 4)).
  CHECK(timing_loss(moving({0, 1, 2, 3, 4, 5}, 0.1f), recorded, mask).item<float>() ==
        Approx(1.0).margin(1e-3));
  CHECK(timing_loss(moving({0, 0, 0, 1, 2, 2}, 0.1f), recorded, mask).item<float>() ==
        Approx(1.2274).margin(1e-3));
  // Padding does not count: the rise alone against a B that rises and then runs off.
  const torch::Tensor rise_mask = torch::tensor({{1.f, 1.f, 1.f, 0.f, 0.f, 0.f}});
  CHECK(timing_loss(moving({0, 1, 2, 9, 9, 9}, 0.1f), recorded, rise_mask).item<float>() ==
        Approx(0.0).margin(1e-4));
  // A B standing still has no shape: correlation 0, and its gradient finite.
  torch::Tensor still = moving({0, 0, 0, 0, 0, 0}, 0.1f).requires_grad_(true);
  const torch::Tensor loss = timing_loss(still, recorded, mask);
  CHECK(loss.item<float>() == Approx(1.0).margin(1e-3));
  loss.backward();
  CHECK(torch::isfinite(still.grad()).all().item<bool>());
  // The batch's mean over clips: the right shape and the ramp average to 0.5.
  const torch::Tensor two = torch::cat({moving(bump, 0.3f), moving({0, 1, 2, 3, 4, 5}, 0.1f)});
  CHECK(timing_loss(two, torch::cat({recorded, recorded}), torch::ones({2, 6})).item<float>() ==
        Approx(0.5).margin(1e-3));
  // Weighed per clip (train --timing-classes): only the ramp's clip counts, or only the
  // right shape's; a batch of no weight costs nothing.
  const torch::Tensor both = torch::cat({recorded, recorded});
  CHECK(timing_loss(two, both, torch::ones({2, 6}), false, torch::tensor({0.0f, 1.0f}))
            .item<float>() == Approx(1.0).margin(1e-3));
  CHECK(timing_loss(two, both, torch::ones({2, 6}), false, torch::tensor({1.0f, 0.0f}))
            .item<float>() == Approx(0.0).margin(1e-3));
  CHECK(timing_loss(two, both, torch::ones({2, 6}), false, torch::tensor({0.0f, 0.0f}))
            .item<float>() == Approx(0.0).margin(1e-6));
}

TEST_CASE("timing loss about the torso shapes the pose's movement and leaves the path",
          "[model][losses]") {
  // The recorded B raises its right hand and lowers it (the bump), standing where it is.
  const std::vector<float> bump = {0, 1, 2, 2, 1, 0};
  auto moving = [](std::vector<float> hand, std::vector<float> walk) {
    return poses(static_cast<int>(hand.size()), [=](int t, int j) {
      return std::tuple{0.1f * walk[t], j == sbu::kRightHand ? 0.1f * hand[t] : 0.0f, 0.0f};
    });
  };
  const torch::Tensor mask = torch::ones({1, 6});
  const torch::Tensor recorded = moving(bump, {0, 0, 0, 0, 0, 0});
  // The same hand while B walks off at an even rate: about the torso the shape is right,
  // on the whole body the walk's ramp dominates the curve and the term punishes it.
  const torch::Tensor walking = moving(bump, {0, 1, 2, 3, 4, 5});
  CHECK(timing_loss(walking, recorded, mask, true).item<float>() == Approx(0.0).margin(1e-4));
  CHECK(timing_loss(walking, recorded, mask, false).item<float>() > 0.5f);
  // A B that only walks, its pose unchanged, has no pose movement: correlation 0 about the
  // torso (its gradient finite), whatever its path.
  torch::Tensor walk_only = moving({0, 0, 0, 0, 0, 0}, {0, 1, 2, 2, 1, 0}).requires_grad_(true);
  const torch::Tensor loss = timing_loss(walk_only, recorded, mask, true);
  CHECK(loss.item<float>() == Approx(1.0).margin(1e-3));
  loss.backward();
  CHECK(torch::isfinite(walk_only.grad()).all().item<bool>());
  CHECK(timing_loss(walk_only, recorded, mask, false).item<float>() == Approx(0.0).margin(1e-4));
}

TEST_CASE("articulation loss compares the pose about the torso, not where B stands",
          "[model][losses]") {
  const torch::Tensor mask = torch::ones({1, 4});
  // B walks 0.1 m a frame along +x, its pose unchanged; the same pose standing still.
  const torch::Tensor walking = poses(4, [](int t, int j) {
    return std::tuple{0.1f * t + 0.05f * j, 0.02f * j, 0.0f};
  });
  const torch::Tensor standing = poses(4, [](int, int j) {
    return std::tuple{0.05f * j, 0.02f * j, 0.0f};
  });
  CHECK(articulation_loss(standing, walking, mask).item<float>() == Approx(0.0).margin(1e-6));
  CHECK(l1_loss(standing, walking, mask).item<float>() > 0.5f);  // L1 counts the path
  // The right hand raised 0.3 m from frame 2 on: 0.3 in two of four frames.
  const torch::Tensor raising = poses(4, [](int t, int j) {
    return std::tuple{0.05f * j, 0.02f * j + (j == sbu::kRightHand && t >= 2 ? 0.3f : 0.0f), 0.0f};
  });
  CHECK(articulation_loss(standing, raising, mask).item<float>() ==
        Approx(0.3 * 2 / 4).epsilon(1e-4));
  // Moving the torso alone moves every other joint about it: 14 joints x 0.3.
  const torch::Tensor torso_up = poses(4, [](int, int j) {
    return std::tuple{0.05f * j, 0.02f * j + (j == sbu::kTorso ? 0.3f : 0.0f), 0.0f};
  });
  CHECK(articulation_loss(torso_up, standing, mask).item<float>() ==
        Approx(14 * 0.3).epsilon(1e-4));
  const torch::Tensor short_mask = torch::tensor({{1.0f, 1.0f, 0.0f, 0.0f}});
  CHECK(articulation_loss(standing, raising, short_mask).item<float>() == Approx(0.0).margin(1e-6));
}

TEST_CASE("reach loss asks B's hand to meet A's once, whenever the recording's does",
          "[model][losses]") {
  const torch::Tensor mask = torch::ones({1, 4});
  const torch::Tensor a = poses(4, [](int, int) { return std::tuple{0.0f, 1.0f, 0.0f}; });
  // B stands 1 m from A; its right hand comes to 5 cm of A's hands at frame `frame`, or to
  // `closest` metres at every frame.
  auto b_reaching = [](int frame, float closest) {
    return poses(4, [=](int t, int j) {
      if (j != sbu::kRightHand) return std::tuple{0.0f, 1.0f, 1.0f};
      return std::tuple{0.0f, 1.0f, frame < 0 ? closest : t == frame ? 0.05f : 1.0f};
    });
  };
  const torch::Tensor recorded = b_reaching(2, 0);
  CHECK(reach_loss(a, b_reaching(3, 0), recorded, mask, 0.3f).item<float>() ==
        Approx(0.0).margin(1e-5));  // a frame late still meets
  CHECK(reach_loss(a, b_reaching(-1, 0.35f), recorded, mask, 0.3f).item<float>() ==
        Approx(0.30).epsilon(1e-4));
  // A recording whose hands never meet asks nothing.
  CHECK(reach_loss(a, b_reaching(-1, 0.35f), b_reaching(-1, 0.8f), mask, 0.3f).item<float>() ==
        Approx(0.0).margin(1e-6));
  // Only real frames count: meeting in the padding is not meeting.
  const torch::Tensor three_real = torch::tensor({{1.0f, 1.0f, 1.0f, 0.0f}});
  CHECK(reach_loss(a, b_reaching(3, 0), recorded, three_real, 0.3f).item<float>() ==
        Approx(0.95).epsilon(1e-4));
  // Averaged over the clips that meet: one that meets (error 0.30), one that does not.
  const torch::Tensor both = torch::cat({recorded, b_reaching(-1, 0.8f)});
  const torch::Tensor generated = torch::cat({b_reaching(-1, 0.35f), b_reaching(-1, 0.35f)});
  CHECK(reach_loss(torch::cat({a, a}), generated, both, torch::ones({2, 4}), 0.3f).item<float>() ==
        Approx(0.30).epsilon(1e-4));
}

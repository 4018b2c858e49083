#include "model/train/losses.h"

#include <algorithm>
#include <cmath>

#include "core/skeleton.h"

namespace reactgan {

namespace {
torch::Tensor frame_mean(const torch::Tensor& per_frame, const torch::Tensor& mask) {
  return (per_frame * mask).sum() / mask.sum().clamp_min(1.0f);
}
torch::Tensor joints_of(const torch::Tensor& poses) {  // [B, T, J*3] -> [B, T, J, 3]
  return poses.view({poses.size(0), poses.size(1), -1, 3});
}

// The recording `shift` frames on, held at each clip's first and last real frames; frame
// [1, T] and last_real [B, 1] are the frame indices and each clip's last real one.
torch::Tensor shifted_in_time(const torch::Tensor& truth, const torch::Tensor& frame,
                              const torch::Tensor& last_real, int shift) {
  const torch::Tensor source = torch::minimum((frame + shift).clamp_min(0), last_real);  // [B, T]
  return truth.gather(1, source.unsqueeze(2).expand({-1, -1, truth.size(2)}));
}

// frame_mean of per_frame(predicted, recording) [B, T] with the recording at each clip's
// best shift from -max_shift to max_shift: frame_mean itself at max_shift 0.
template <typename PerFrame>
torch::Tensor best_shift_frame_mean(const torch::Tensor& predicted, const torch::Tensor& truth,
                                    const torch::Tensor& mask, int max_shift, PerFrame per_frame) {
  if (max_shift <= 0) return frame_mean(per_frame(predicted, truth), mask);
  const auto index_options = torch::TensorOptions().dtype(torch::kLong).device(truth.device());
  const torch::Tensor frame = torch::arange(truth.size(1), index_options).unsqueeze(0);
  const torch::Tensor last_real = (mask.sum(1) - 1).clamp_min(0).to(torch::kLong).unsqueeze(1);
  std::vector<torch::Tensor> per_shift;  // each [B]: the clip's sum over its real frames
  for (int shift = -max_shift; shift <= max_shift; ++shift) {
    const torch::Tensor recording = shifted_in_time(truth, frame, last_real, shift);
    per_shift.push_back((per_frame(predicted, recording) * mask).sum(1));
  }
  return std::get<0>(torch::stack(per_shift).min(0)).sum() / mask.sum().clamp_min(1.0f);
}
}  // namespace

std::vector<std::pair<int, int>> skeleton_bones() {
  const Skeleton& skeleton = sbu_skeleton();
  std::vector<std::pair<int, int>> bones;
  for (int j = 0; j < skeleton.joint_count(); ++j)
    if (skeleton.parents[j] >= 0) bones.emplace_back(j, skeleton.parents[j]);
  return bones;
}

torch::Tensor l1_loss(const torch::Tensor& predicted, const torch::Tensor& truth,
                      const torch::Tensor& mask) {
  return frame_mean((predicted - truth).abs().sum(2), mask);
}

torch::Tensor shift_tolerant_l1_loss(const torch::Tensor& predicted, const torch::Tensor& truth,
                                     const torch::Tensor& mask, int max_shift) {
  return best_shift_frame_mean(
      predicted, truth, mask, max_shift,
      [](const torch::Tensor& p, const torch::Tensor& t) { return (p - t).abs().sum(2); });
}

torch::Tensor motion_loss(const torch::Tensor& predicted, const torch::Tensor& truth,
                          const torch::Tensor& mask) {
  // The norm's gradient is undefined at 0 (frame 0 itself): a small epsilon inside the root.
  auto moved = [](const torch::Tensor& poses) {
    const torch::Tensor joints = joints_of(poses);
    return ((joints - joints.narrow(1, 0, 1)).pow(2).sum(3) + 1e-8).sqrt();  // [B, T, J]
  };
  return frame_mean((moved(predicted) - moved(truth)).abs().sum(2), mask);
}

torch::Tensor articulation_loss(const torch::Tensor& predicted, const torch::Tensor& truth,
                                const torch::Tensor& mask, int max_shift) {
  auto about_torso = [](const torch::Tensor& poses) {
    const torch::Tensor joints = joints_of(poses);
    return joints - joints.narrow(2, sbu::kTorso, 1);  // [B, T, J, 3]
  };
  return best_shift_frame_mean(predicted, truth, mask, max_shift,
                               [&](const torch::Tensor& p, const torch::Tensor& t) {
                                 return (about_torso(p) - about_torso(t)).abs().sum({2, 3});
                               });
}

torch::Tensor class_loss(const torch::Tensor& logits, const torch::Tensor& labels,
                         const torch::Tensor& mask) {
  const int64_t frames = logits.size(1), classes = logits.size(2);
  const torch::Tensor labelled = (labels >= 0).to(mask.dtype()).unsqueeze(1) * mask;  // [B, T]
  const torch::Tensor targets =
      labels.clamp_min(0).to(torch::kLong).unsqueeze(1).expand({-1, frames}).reshape({-1});
  const torch::Tensor per_frame =
      torch::nn::functional::cross_entropy(
          logits.reshape({-1, classes}), targets,
          torch::nn::functional::CrossEntropyFuncOptions().reduction(torch::kNone))
          .view_as(labelled);
  return frame_mean(per_frame, labelled);
}

torch::Tensor velocity_loss(const torch::Tensor& predicted, const torch::Tensor& truth,
                            const torch::Tensor& mask) {
  const int64_t steps = predicted.size(1) - 1;
  if (steps < 1) return torch::zeros({}, predicted.options());
  auto step = [&](const torch::Tensor& poses) {
    return poses.narrow(1, 1, steps) - poses.narrow(1, 0, steps);
  };
  const torch::Tensor both_real = mask.narrow(1, 1, steps) * mask.narrow(1, 0, steps);
  return frame_mean((step(predicted) - step(truth)).abs().sum(2), both_real);
}

namespace {

constexpr int kSpeedWindow = 5;  // frames: core/reaction_metrics.h's smoothing

// Poses [B, T, D] averaged over each full window of kSpeedWindow frames [B, T - 4, D].
torch::Tensor window_mean(const torch::Tensor& x) {
  const int64_t windows = x.size(1) - kSpeedWindow + 1;
  torch::Tensor sum = x.narrow(1, 0, windows);
  for (int k = 1; k < kSpeedWindow; ++k) sum = sum + x.narrow(1, k, windows);
  return sum / static_cast<float>(kSpeedWindow);
}

}  // namespace

torch::Tensor peak_speed_loss(const torch::Tensor& predicted, const torch::Tensor& truth,
                              const torch::Tensor& mask, const torch::Tensor& clip_weights) {
  const int64_t steps = predicted.size(1) - kSpeedWindow;
  if (steps < 1) return torch::zeros({}, predicted.options());
  // A smoothed frame is real where its whole window is; a step where both its frames are.
  const torch::Tensor real_window = window_mean(mask.unsqueeze(2)).squeeze(2).eq(1.0f);
  const torch::Tensor real_step =
      (real_window.narrow(1, 1, steps) & real_window.narrow(1, 0, steps)).to(predicted.dtype());
  const double joints = static_cast<double>(predicted.size(2)) / 3.0;
  auto peak = [&](const torch::Tensor& poses) {  // [B]
    const torch::Tensor smooth = joints_of(window_mean(poses));
    const torch::Tensor step = smooth.narrow(1, 1, steps) - smooth.narrow(1, 0, steps);
    // The epsilon inside the root: a B that stands still has a finite gradient.
    const torch::Tensor speed = (step.pow(2).sum(3) + 1e-10).sqrt().mean(2);  // [B, steps]
    return std::get<0>((speed * real_step).max(1));
  };
  torch::Tensor clips = (real_step.sum(1) > 0).to(predicted.dtype());  // [B]
  if (clip_weights.defined()) clips = clips * clip_weights;
  const torch::Tensor per_clip = joints * (peak(predicted) - peak(truth)).abs();
  return (per_clip * clips).sum() / clips.sum().clamp_min(1.0f);
}

torch::Tensor timing_loss(const torch::Tensor& predicted, const torch::Tensor& truth,
                          const torch::Tensor& mask, bool about_torso,
                          const torch::Tensor& clip_weights) {
  auto movement = [about_torso](const torch::Tensor& poses) {  // [B, T]
    torch::Tensor joints = joints_of(poses);
    if (about_torso) joints = joints - joints.narrow(2, sbu::kTorso, 1);
    return ((joints - joints.narrow(1, 0, 1)).pow(2).sum(3) + 1e-8).sqrt().mean(2);
  };
  const torch::Tensor frames = mask.sum(1).clamp_min(1.0f);  // [B]
  auto centred = [&](const torch::Tensor& curve) {
    return (curve - ((curve * mask).sum(1) / frames).unsqueeze(1)) * mask;
  };
  const torch::Tensor p = centred(movement(predicted)), r = centred(movement(truth));
  // The epsilon inside the root keeps a B that stands still (no spread) at correlation 0
  // with a finite gradient.
  const torch::Tensor corr = (p * r).sum(1) / (p.pow(2).sum(1) * r.pow(2).sum(1) + 1e-12f).sqrt();
  if (!clip_weights.defined()) return (1.0f - corr).mean();
  return ((1.0f - corr) * clip_weights).sum() / clip_weights.sum().clamp_min(1e-12f);
}

torch::Tensor l2_loss(const torch::Tensor& predicted, const torch::Tensor& truth,
                      const torch::Tensor& mask) {
  return frame_mean((predicted - truth).pow(2).sum(2), mask);
}

torch::Tensor reaction_distance(const torch::Tensor& first, const torch::Tensor& second,
                                const torch::Tensor& mask) {
  const double joints = static_cast<double>(first.size(2)) / 3.0;
  const torch::Tensor per_frame = (first - second).pow(2).sum(2) / joints;  // [B, T]
  return (per_frame * mask).sum(1) / mask.sum(1).clamp_min(1.0);
}

torch::Tensor diversity_loss(const torch::Tensor& first, const torch::Tensor& second,
                             const torch::Tensor& mask, float target) {
  // On the root of the distance (metres): the squared distance's gradient vanishes where
  // the samples coincide, so a collapsed sampler would never be pushed apart.
  const torch::Tensor spread = (reaction_distance(first, second, mask) + 1e-8).sqrt();
  return (std::sqrt(target) - spread).clamp_min(0.0).mean();
}

torch::Tensor bone_lengths(const torch::Tensor& poses,
                           const std::vector<std::pair<int, int>>& bones) {
  std::vector<int64_t> children, parents;
  for (const auto& [child, parent] : bones) children.push_back(child), parents.push_back(parent);
  std::vector<int64_t> shape = poses.sizes().vec();
  shape.back() = -1;
  shape.push_back(3);
  const torch::Tensor joints = poses.reshape(shape);  // [..., J, 3]
  const int64_t axis = joints.dim() - 2;
  const torch::Tensor child_index = torch::tensor(children, torch::kLong).to(poses.device());
  const torch::Tensor parent_index = torch::tensor(parents, torch::kLong).to(poses.device());
  return (joints.index_select(axis, child_index) - joints.index_select(axis, parent_index))
      .norm(2, -1);
}

torch::Tensor bone_loss(const torch::Tensor& predicted, const torch::Tensor& mask,
                        const std::vector<std::pair<int, int>>& bones,
                        const torch::Tensor& reference) {
  const torch::Tensor lengths = bone_lengths(predicted, bones);
  return frame_mean((lengths - reference.to(predicted.device())).abs().sum(2), mask);
}

torch::Tensor interaction_loss(const torch::Tensor& a, const torch::Tensor& predicted,
                               const torch::Tensor& truth, const torch::Tensor& mask, float reach) {
  const torch::Tensor a_joints = joints_of(a).unsqueeze(3);  // [B, T, J, 1, 3]
  const torch::Tensor real = (a_joints - joints_of(truth).unsqueeze(2)).norm(2, 4);  // [B,T,J,J]
  const torch::Tensor generated = (a_joints - joints_of(predicted).unsqueeze(2)).norm(2, 4);
  const torch::Tensor near = (real < reach).to(real.dtype());
  return frame_mean((near * (generated - real).abs()).sum({2, 3}), mask);
}

ReachTerm reach_term(const torch::Tensor& a, const torch::Tensor& predicted,
                     const torch::Tensor& truth, const torch::Tensor& mask, float reach) {
  const torch::Tensor hands =
      torch::tensor({sbu::kLeftHand, sbu::kRightHand}, torch::kLong).to(a.device());
  const torch::Tensor a_hands = joints_of(a).index_select(2, hands).unsqueeze(3);  // [B,T,2,1,3]
  const torch::Tensor padding = (1.0f - mask) * 1e3f;  // padded frames are never the closest
  auto closest = [&](const torch::Tensor& poses) {     // [B]
    const torch::Tensor b_hands = joints_of(poses).index_select(2, hands).unsqueeze(2);
    // The root's gradient is undefined at 0: a small epsilon inside it.
    const torch::Tensor distance = ((a_hands - b_hands).pow(2).sum(4) + 1e-8).sqrt();
    return std::get<0>((std::get<0>(distance.flatten(2).min(2)) + padding).min(1));
  };
  const torch::Tensor real = closest(truth);
  const torch::Tensor meets = (real < reach).to(real.dtype());
  return {(meets * (closest(predicted) - real).abs()).sum(), meets.sum().item<double>()};
}

torch::Tensor reach_loss(const torch::Tensor& a, const torch::Tensor& predicted,
                         const torch::Tensor& truth, const torch::Tensor& mask, float reach) {
  const ReachTerm term = reach_term(a, predicted, truth, mask, reach);
  return term.error_sum / std::max(term.meeting_clips, 1.0);
}

torch::Tensor ground_loss(const torch::Tensor& a, const torch::Tensor& predicted,
                          const torch::Tensor& truth, const torch::Tensor& mask) {
  const torch::Tensor feet =
      torch::tensor({sbu::kLeftFoot * 3 + 1, sbu::kRightFoot * 3 + 1}, torch::kLong).to(a.device());
  const torch::Tensor padding = (1.0f - mask).unsqueeze(2) * 1e6f;  // padded frames never lowest
  // The floor as evaluation sees it (floor_height in core/contact_metrics.h): the lowest
  // real foot of A and B over the clip.
  const torch::Tensor real_feet =
      torch::cat({a.index_select(2, feet), truth.index_select(2, feet)}, 2) + padding;
  const torch::Tensor floor = std::get<0>(real_feet.flatten(1).min(1)).view({-1, 1, 1});
  const torch::Tensor sink = (floor - predicted.index_select(2, feet)).clamp_min(0.0f);
  return frame_mean(sink.sum(2), mask);
}

torch::Tensor continuity_loss(const torch::Tensor& predicted, const torch::Tensor& mask, int k,
                              int dt, float lambda) {
  const int64_t frames = predicted.size(1), reach = static_cast<int64_t>(k) * dt;
  if (frames <= reach || dt <= 0) return predicted.sum() * 0.0f;
  const int64_t count = frames - reach;
  const torch::Tensor start = predicted.slice(1, 0, count);
  const torch::Tensor near = predicted.slice(1, dt, dt + count) - start;
  const torch::Tensor far = predicted.slice(1, reach, reach + count) - start;
  const torch::Tensor gap = (near.pow(2).sum(2) - far.pow(2).sum(2) + lambda).abs().clamp_min(0.0f);
  return frame_mean(gap, mask.slice(1, reach, reach + count));  // t + k dt must be a real frame
}

torch::Tensor discriminator_unsupervised_loss(const DiscriminatorOutput& real,
                                              const DiscriminatorOutput& fake, float real_label) {
  namespace F = torch::nn::functional;
  return F::binary_cross_entropy_with_logits(real.real_logit,
                                             torch::full_like(real.real_logit, real_label)) +
         F::binary_cross_entropy_with_logits(fake.real_logit, torch::zeros_like(fake.real_logit));
}

torch::Tensor discriminator_supervised_loss(const DiscriminatorOutput& real,
                                            const DiscriminatorOutput& fake,
                                            const torch::Tensor& labels, float real_label) {
  const int64_t synthetic = real.class_logits.size(1) - 1;
  const torch::Tensor real_log_p = torch::log_softmax(real.class_logits, 1);
  const torch::Tensor fake_log_p = torch::log_softmax(fake.class_logits, 1);
  // One-sided smoothing: a real reaction's target is real_label on its class and the rest
  // on "synthetic"; generated reactions keep the hard target.
  const torch::Tensor real_nll =
      -(real_label * real_log_p.gather(1, labels.unsqueeze(1)).squeeze(1) +
        (1.0f - real_label) * real_log_p.select(1, synthetic));
  const torch::Tensor fake_nll = -fake_log_p.select(1, synthetic);
  return real_nll.mean() + fake_nll.mean();
}

torch::Tensor generator_unsupervised_loss(const DiscriminatorOutput& fake) {
  namespace F = torch::nn::functional;
  return F::binary_cross_entropy_with_logits(fake.real_logit, torch::ones_like(fake.real_logit));
}

torch::Tensor generator_supervised_loss(const DiscriminatorOutput& fake,
                                        const torch::Tensor& labels) {
  const int64_t synthetic = fake.class_logits.size(1) - 1;
  const torch::Tensor log_p = torch::log_softmax(fake.class_logits, 1);
  // log p(y | y < N+1) - log p(N+1): the class-conditional normaliser cancels in the
  // ratio's numerator up to log(1 - p(N+1)); it is kept so the value follows eq. (9).
  const torch::Tensor log_real_mass =
      torch::log1p(-log_p.select(1, synthetic).exp().clamp_max(1.0f - 1e-6f));
  const torch::Tensor log_p_class = log_p.gather(1, labels.unsqueeze(1)).squeeze(1) - log_real_mass;
  // The synthetic log-probability is floored so the loss stays bounded once D_m is fooled.
  return (log_p.select(1, synthetic).clamp_min(-10.0f) - log_p_class).mean();
}

}  // namespace reactgan

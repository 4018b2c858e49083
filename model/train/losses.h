#pragma once
// The losses of section 3.3 on padded batches. Every loss takes the frame mask: padded
// frames contribute nothing. Sums over joints/bones follow the paper's equations; sums
// over time are normalised by the number of real frames so that the weights alpha, beta,
// gamma mean the same for short and long sequences.
#include <torch/torch.h>

#include <vector>

#include "model/train/discriminator.h"

namespace reactgan {

// L_1 = sum_t |x_hat_t - x_t| (all coordinates), per real frame.
torch::Tensor l1_loss(const torch::Tensor& predicted, const torch::Tensor& truth,
                      const torch::Tensor& mask);

// L_1 against the recording shifted by s frames, s from -max_shift to max_shift, the best
// s per clip: sum_t |x_hat_t - x_{t+s}|, x held at the clip's first and last real frames
// beyond them; per real frame over the batch, as l1_loss (which it is at max_shift 0).
// Frame by frame, a reaction whose timing differs from take to take is learnt as the blur of
// those timings; within the shift, B may keep one take's sharper shape.
torch::Tensor shift_tolerant_l1_loss(const torch::Tensor& predicted, const torch::Tensor& truth,
                                     const torch::Tensor& mask, int max_shift);

// L_skl = sum_t sum_j |skl(x_hat_t, j) - skl_ref(j)|, per real frame. bones: (child,
// parent) joint pairs; reference [bones] metres.
torch::Tensor bone_loss(const torch::Tensor& predicted, const torch::Tensor& mask,
                        const std::vector<std::pair<int, int>>& bones,
                        const torch::Tensor& reference);

// L_2 = sum_t |x_hat_t - x_t|^2 (all coordinates), per real frame.
torch::Tensor l2_loss(const torch::Tensor& predicted, const torch::Tensor& truth,
                      const torch::Tensor& mask);

// L_motion = sum_j | |x_hat_tj - x_hat_0j| - |x_tj - x_0j| |, per real frame: how far each
// joint has come from B's first frame, whatever the direction. L1 alone lets an uncertain
// model hedge with the mean reaction, a B that moves half as far as people do; this term
// asks for the recorded amount of movement.
torch::Tensor motion_loss(const torch::Tensor& predicted, const torch::Tensor& truth,
                          const torch::Tensor& mask);

// L_art = sum_t sum_j |(x_hat_tj - x_hat_t,torso) - (x_tj - x_t,torso)|, per real frame: the
// pose about B's torso, apart from where B stands. L1 on the joints alone takes the sign of
// each joint's whole error, which the torso's path dominates (on SBU's held-out people the
// network's pose about the torso was no closer to the recording than B's start pose).
// max_shift: at each clip's best shift of the recording, as shift_tolerant_l1_loss.
torch::Tensor articulation_loss(const torch::Tensor& predicted, const torch::Tensor& truth,
                                const torch::Tensor& mask, int max_shift = 0);

// L_vel = sum_t |(x_hat_t - x_hat_t-1) - (x_t - x_t-1)| (all coordinates), per real pair of
// frames: B's speed and timing against the recording's.
torch::Tensor velocity_loss(const torch::Tensor& predicted, const torch::Tensor& truth,
                            const torch::Tensor& mask);

// L_peak = J |s_hat - s|, per clip over the batch's clips that have a real step after the
// smoothing: s is the clip's peak speed, the largest mean joint step (metres per frame) of B
// averaged over 5 frames (core/reaction_metrics.h's peak speed, with only full windows).
// Timing-free and direction-free: L1 frame by frame rewards a B whose uncertain step is
// spread over the clip, a slow drift at half the recording's peak speed; this asks only
// that B's fastest moment is as fast as the person's, whenever it comes. clip_weights [B]
// (optional) weigh the clips, as timing_loss's (ModelConfig::peak_classes).
torch::Tensor peak_speed_loss(const torch::Tensor& predicted, const torch::Tensor& truth,
                              const torch::Tensor& mask, const torch::Tensor& clip_weights = {});

// L_time = 1 - corr(m_hat, m), per clip over its real frames, averaged over the batch; m_t is
// the mean distance of B's joints from B's first frame at t. The shape of B's movement over
// the clip, whatever its size: L1 is lowest for a B that drifts at an even rate whatever A
// does (when B's step comes is uncertain, the mean of steps at unknown times is a ramp),
// while a person's movement rises as A strikes and eases after; a ramp against that curve
// scores well below 1 in correlation, and the size is left to the other terms. With
// about_torso, m_t is the distance of B's joints from the first frame's about B's torso:
// the pose's movement without the path's. clip_weights [B] (optional): the mean over the
// batch weighs each clip so (ModelConfig::timing_classes); 0 for a batch of weight 0.
torch::Tensor timing_loss(const torch::Tensor& predicted, const torch::Tensor& truth,
                          const torch::Tensor& mask, bool about_torso = false,
                          const torch::Tensor& clip_weights = {});

// L_class = the cross-entropy of logits [B, T, classes] against each clip's labels [B] (-1:
// not a model class, left out), per real frame of mask [B, T]: A's class told from every
// frame's encoder state, so that the states the decoder attends carry it (the generator is
// never told the class; a per-class template of B's pose beats its pose on kicking and
// shaking hands). 0 for a batch without a labelled clip.
torch::Tensor class_loss(const torch::Tensor& logits, const torch::Tensor& labels,
                         const torch::Tensor& mask);

// Bone lengths [..., bones] of poses [..., J*3].
torch::Tensor bone_lengths(const torch::Tensor& poses,
                           const std::vector<std::pair<int, int>>& bones);

// Contact: sum over A-B joint pairs of |d_generated - d_real|, weighted where the real
// distance is below reach (InterGen's masked distance map), per real frame. a, predicted,
// truth [B, T, J*3].
torch::Tensor interaction_loss(const torch::Tensor& a, const torch::Tensor& predicted,
                               const torch::Tensor& truth, const torch::Tensor& mask, float reach);

// Reach: for clips whose recorded hands come within reach of A's (a handshake, an object
// handed over), |closest generated - closest recorded|, the closest approach of B's hands
// to A's hands over the clip's real frames (metres), averaged over those clips; 0 when a
// batch has none. Timing-free: L1 frame by frame pulls a hand whose timing is uncertain back
// to the middle, so that it never meets A's; this term asks only that it does, once.
torch::Tensor reach_loss(const torch::Tensor& a, const torch::Tensor& predicted,
                         const torch::Tensor& truth, const torch::Tensor& mask, float reach);

// The reach term's parts: the summed error over the meeting clips, and how many clips
// meet. Data-parallel training divides the sum by the whole batch's count, not a shard's,
// so that the shards' gradients add up to the batch's.
struct ReachTerm {
  torch::Tensor error_sum;
  double meeting_clips = 0;
};
ReachTerm reach_term(const torch::Tensor& a, const torch::Tensor& predicted,
                     const torch::Tensor& truth, const torch::Tensor& mask, float reach);

// Ground: how far the generated feet go below the clip's floor (the lowest real foot of A
// and B over the clip's real frames), summed over both feet, per real frame. Y is up.
torch::Tensor ground_loss(const torch::Tensor& a, const torch::Tensor& predicted,
                          const torch::Tensor& truth, const torch::Tensor& mask);

// Per sequence, the AFD between two reactions [B, T, J*3]: the squared joint distance
// averaged over joints and real frames (m^2). Returns [B].
torch::Tensor reaction_distance(const torch::Tensor& first, const torch::Tensor& second,
                                const torch::Tensor& mask);
// The sampler's diversity hinge: mean over sequences of max(sqrt(target) - sqrt(distance),
// 0) (metres), so two samples of the same A differ by an AFD of at least target (m^2) and
// are not pushed further apart.
torch::Tensor diversity_loss(const torch::Tensor& first, const torch::Tensor& second,
                             const torch::Tensor& mask, float target);

// L_con = sum_t max(| ||x_{t+dt}-x_t||^2 - ||x_{t+k dt}-x_t||^2 + lambda |, 0), over the t
// where t + k dt is a real frame, per such t.
torch::Tensor continuity_loss(const torch::Tensor& predicted, const torch::Tensor& mask, int k,
                              int dt, float lambda);

// Discriminator side of L_unsup (binary cross-entropy, real targets smoothed to
// real_label, synthetic targets 0) and of L_sup (real: class y, smoothed the same way
// toward "synthetic"; generated: class N).
torch::Tensor discriminator_unsupervised_loss(const DiscriminatorOutput& real,
                                              const DiscriminatorOutput& fake, float real_label);
torch::Tensor discriminator_supervised_loss(const DiscriminatorOutput& real,
                                            const DiscriminatorOutput& fake,
                                            const torch::Tensor& labels, float real_label);
// Generator side: -log D_b(G(x)) (the non-saturating form of E log(1 - D_b(G(x)))), and
// the paper's -E log p(y|x, y<N+1) / p(y=N+1|x) for generated x with A's class y.
torch::Tensor generator_unsupervised_loss(const DiscriminatorOutput& fake);
torch::Tensor generator_supervised_loss(const DiscriminatorOutput& fake,
                                        const torch::Tensor& labels);

// The skeleton's bones as (child, parent) pairs.
std::vector<std::pair<int, int>> skeleton_bones();

}  // namespace reactgan

#include "model/train/generator.h"

#include <cmath>

#include "core/skeleton.h"
#include "model/runtime/hand_reach.h"
#include "model/runtime/motion_gate.h"
#include "model/train/internal/decoder_frames.h"
#include "model/train/internal/fused_decoder.h"
#include "model/train/internal/fused_encoder.h"

namespace reactgan {

torch::Tensor last_valid(const torch::Tensor& states, const torch::Tensor& lengths) {
  const torch::Tensor index =
      (lengths - 1).clamp_min(0).view({-1, 1, 1}).expand({states.size(0), 1, states.size(2)});
  return states.gather(1, index).squeeze(1);
}

ReactionGeneratorImpl::ReactionGeneratorImpl(const ModelConfig& model_config)
    : config(model_config) {
  const int64_t dims = config.joints * 3;
  const Skeleton& skeleton = sbu_skeleton();
  encoders = register_module("encoders", torch::nn::ModuleList());
  if (config.generator == "seq2seq") {
    encoder_dim = kBodyPartCount * config.part_units;
    encoders->push_back(
        torch::nn::LSTM(torch::nn::LSTMOptions(dims, encoder_dim).batch_first(true)));
  } else {
    for (int p = 0; p < kBodyPartCount; ++p) {
      std::vector<int64_t> coordinates;
      for (int joint : skeleton.part_joints(static_cast<BodyPart>(p)))
        for (int axis = 0; axis < 3; ++axis) coordinates.push_back(joint * 3 + axis);
      part_indices.push_back(torch::tensor(coordinates, torch::kLong));
      encoders->push_back(torch::nn::LSTM(
          torch::nn::LSTMOptions(static_cast<int64_t>(coordinates.size()), config.part_units)
              .batch_first(true)));
    }
    encoder_dim = kBodyPartCount * config.part_units;
  }
  if (config.generator == "part_attentive")
    attention = register_module(
        "attention", BahdanauAttention(encoder_dim, config.decoder_units, config.decoder_units));
  const int64_t state_dims = config.decoder_state_dims();
  const int64_t decoder_input = state_dims + encoder_dim + (config.decoder_sees_a ? dims : 0) +
                                config.noise_dims + config.placement_dims();
  decoder = register_module("decoder", torch::nn::LSTMCell(decoder_input, config.decoder_units));
  output = register_module("output", torch::nn::Linear(config.decoder_units, state_dims));
  if (config.residual()) {
    // A residual decoder starts close to "B stays where it stands": small initial steps,
    // so that an untrained model does not drift metres away over 40 frames.
    torch::NoGradGuard no_grad;
    output->weight.mul_(0.1);
    output->bias.zero_();
  }
  if (config.class_loss)
    class_head = register_module(
        "class_head",
        torch::nn::Linear(encoder_dim, static_cast<int64_t>(config.class_ids.size())));
  // From 3 cm: about Kinect's jitter on a standing person, so a still A holds B still.
  if (config.motion_gate)
    motion_gate_log_scale =
        register_parameter("motion_gate_log_scale", torch::full({1}, std::log(0.03f)));
  if (config.path_gate)
    path_gate_log_scale =
        register_parameter("path_gate_log_scale", torch::full({1}, std::log(0.03f)));
  // From runtime::HandReach's softness and the config's radius and contact: a hand within
  // 30 cm of A's closes to 5 cm (hand_reach_start_radius, hand_reach_start_contact).
  if (config.hand_reach) {
    const runtime::HandReach reach;
    hand_reach_log_radius = register_parameter(
        "hand_reach_log_radius", torch::full({1}, std::log(config.hand_reach_start_radius)));
    hand_reach_log_contact = register_parameter(
        "hand_reach_log_contact", torch::full({1}, std::log(config.hand_reach_start_contact)));
    hand_reach_log_softness =
        register_parameter("hand_reach_log_softness", torch::full({1}, std::log(reach.softness)));
  }
}

torch::Tensor ReactionGeneratorImpl::class_logits(const torch::Tensor& encoded) {
  return class_head->forward(encoded);
}

std::vector<torch::Tensor> ReactionGeneratorImpl::structural_parameters() const {
  std::vector<torch::Tensor> lengths;
  for (const torch::Tensor& length :
       {motion_gate_log_scale, path_gate_log_scale, hand_reach_log_radius, hand_reach_log_contact,
        hand_reach_log_softness})
    if (length.defined()) lengths.push_back(length);
  return lengths;
}

namespace {

// The mean distance of A's joints [B, T, J*3] from A's first frame [B, T]
// (runtime::distance_from_first).
torch::Tensor body_away(const torch::Tensor& a) {
  const int64_t batch = a.size(0), frames = a.size(1);
  const torch::Tensor joints = a.view({batch, frames, -1, 3});
  return (joints - joints.narrow(1, 0, 1)).norm(2, 3).mean(2);
}

// g_t = m_t^2 / (m_t^2 + s^2) [B, T, 1] from away [B, T], A's distance from its first frame
// by some measure: m_t is its largest up to frame t + lead (runtime::MotionGate).
torch::Tensor gate_of(const torch::Tensor& away, const torch::Tensor& mask, int lead,
                      const torch::Tensor& log_scale) {
  const int64_t frames = away.size(1);
  // Padding counts as no motion, so the largest distance is over real frames only.
  const torch::Tensor farthest = std::get<0>((away * mask).cummax(1));  // [B, T]
  const torch::Tensor seen =
      torch::arange(frames, torch::TensorOptions().dtype(torch::kLong).device(away.device()))
          .add(lead)
          .clamp_max(frames - 1);
  const torch::Tensor reach = farthest.index_select(1, seen).square();
  const torch::Tensor scale = log_scale.exp().square();
  // Clamped so that a still A under a vanishing scale gives 0 (B holds), not 0 / 0.
  return (reach / (reach + scale).clamp_min(1e-20)).unsqueeze(2);
}

// B's torso's way over the floor since origin kept by gate [B, T, 1]: every joint moved by
// -(1 - gate) d, d the torso's (x, z) displacement (runtime::gate_path).
torch::Tensor gate_path(const torch::Tensor& poses, const torch::Tensor& origin,
                        const torch::Tensor& gate) {
  const int64_t batch = poses.size(0), frames = poses.size(1);
  const torch::Tensor joints = poses.view({batch, frames, -1, 3});
  const torch::Tensor torso = joints.select(2, sbu::kTorso) -
                              origin.view({batch, 1, -1, 3}).select(2, sbu::kTorso);  // [B, T, 3]
  const torch::Tensor floor_only = torch::tensor({1.0f, 0.0f, 1.0f}, poses.options());
  const torch::Tensor kept_away = ((1 - gate) * torso * floor_only).unsqueeze(2);  // [B, T, 1, 3]
  return (joints - kept_away).view(poses.sizes());
}

// B's pose about its torso, as changed since origin [B, 1, J*3], kept by held [B, T, 1]; the
// torso stays (runtime::return_pose).
torch::Tensor return_pose(const torch::Tensor& poses, const torch::Tensor& origin,
                          const torch::Tensor& held) {
  const int64_t batch = poses.size(0), frames = poses.size(1);
  const torch::Tensor joints = poses.view({batch, frames, -1, 3});
  const torch::Tensor torso = joints.select(2, sbu::kTorso).unsqueeze(2);  // [B, T, 1, 3]
  const torch::Tensor start = origin.view({batch, 1, -1, 3});
  const torch::Tensor rest = start - start.select(2, sbu::kTorso).unsqueeze(2);  // [B, 1, J, 3]
  return (torso + rest + held.unsqueeze(3) * (joints - torso - rest)).view(poses.sizes());
}

}  // namespace

torch::Tensor ReactionGeneratorImpl::motion_gate(const torch::Tensor& away,
                                                 const torch::Tensor& mask) const {
  return gate_of(away, mask, config.motion_gate_lead, motion_gate_log_scale);
}

torch::Tensor ReactionGeneratorImpl::path_gate(const torch::Tensor& a,
                                               const torch::Tensor& mask) const {
  const int64_t batch = a.size(0), frames = a.size(1);
  const torch::Tensor torso = a.view({batch, frames, -1, 3}).select(2, sbu::kTorso);
  const torch::Tensor moved = torso - torso.narrow(1, 0, 1);
  // sqrt of a sum clamped away from 0: a still A's torso has a finite gradient.
  const torch::Tensor away =
      (moved.select(2, 0).square() + moved.select(2, 2).square()).clamp_min(1e-12).sqrt();
  return gate_of(away, mask, config.motion_gate_lead, path_gate_log_scale);
}

torch::Tensor ReactionGeneratorImpl::held_share(const torch::Tensor& body_away,
                                                const torch::Tensor& mask) const {
  const int64_t frames = body_away.size(1);
  const torch::Tensor away = body_away * mask;
  const torch::Tensor farthest = std::get<0>(away.cummax(1));  // [B, T]
  // Frame t + lead, but no later than each clip's last real frame, where the runtime's A ends.
  const auto long_options = torch::TensorOptions().dtype(torch::kLong).device(away.device());
  const torch::Tensor last = mask.sum(1, true).to(torch::kLong).sub(1).clamp_min(0);  // [B, 1]
  const torch::Tensor seen = torch::min(
      torch::arange(frames, long_options).add(config.motion_gate_lead).view({1, -1}), last);
  const torch::Tensor now = away.gather(1, seen), most = farthest.gather(1, seen);
  const float floor = runtime::MotionGate::kHeldFloor;
  return torch::where(most > floor, now / most.clamp_min(floor), torch::ones_like(most))
      .unsqueeze(2);
}

torch::Tensor ReactionGeneratorImpl::reach_hands(const torch::Tensor& b, const torch::Tensor& a,
                                                 const torch::Tensor& gate) const {
  using runtime::HandReach;
  const int64_t batch = b.size(0), frames = b.size(1);
  const torch::Tensor a_joints = a.view({batch, frames, -1, 3});
  const torch::Tensor b_joints = b.reshape({batch, frames, -1, 3});
  const auto long_options = torch::TensorOptions().dtype(torch::kLong).device(b.device());
  const torch::Tensor a_hands =
      a_joints.index_select(2, torch::tensor({sbu::kLeftHand, sbu::kRightHand}, long_options));
  auto length = [](const torch::Tensor& v) {
    return (v.square().sum(-1) + HandReach::kEpsilon).sqrt();  // finite gradient at 0
  };
  const torch::Tensor radius = hand_reach_log_radius.exp();
  const torch::Tensor contact = hand_reach_log_contact.exp();
  const torch::Tensor softness = hand_reach_log_softness.exp();
  torch::Tensor moved = b_joints;
  for (const auto& [hand, elbow] :
       {std::pair{sbu::kLeftHand, sbu::kLeftElbow}, std::pair{sbu::kRightHand, sbu::kRightElbow}}) {
    const torch::Tensor b_hand = b_joints.select(2, hand);  // [B, T, 3]
    // A's hand nearer B's, as a soft minimum over both (no jump where they tie).
    const torch::Tensor to_each = length(a_hands - b_hand.unsqueeze(2));  // [B, T, 2]
    const torch::Tensor weights = torch::softmax(-to_each / HandReach::kNearness, 2);
    const torch::Tensor target = (weights.unsqueeze(3) * a_hands).sum(2);
    const torch::Tensor gap = target - b_hand;
    const torch::Tensor distance = length(gap).unsqueeze(2);  // [B, T, 1]
    const torch::Tensor share = gate * torch::sigmoid((radius - distance) / softness) *
                                (1 - contact / distance).clamp_min(0);
    const torch::Tensor step = share * gap;
    const torch::Tensor offsets = torch::zeros_like(b_joints);
    offsets.select(2, hand).copy_(step);
    offsets.select(2, elbow).copy_(HandReach::kElbowShare * step);
    moved = moved + offsets;
  }
  return moved.reshape(b.sizes());
}

torch::Tensor ReactionGeneratorImpl::encode(const torch::Tensor& a) {
  if (part_indices.empty()) return std::get<0>(encoders[0]->as<torch::nn::LSTM>()->forward(a));
  if (fused) {
    std::vector<FusedEncoderPart> parts;
    for (size_t p = 0; p < part_indices.size(); ++p) {
      // One lookup of the part's parameters (named_parameters builds a new dictionary).
      const auto weights = encoders[p]->as<torch::nn::LSTM>()->named_parameters();
      parts.push_back({a.index_select(2, part_indices[p].to(a.device())), weights["weight_ih_l0"],
                       weights["weight_hh_l0"], weights["bias_ih_l0"], weights["bias_hh_l0"]});
    }
    if (fused_encoder_applies(parts)) return fused_part_encoders(parts);
  }
  std::vector<torch::Tensor> states;
  for (size_t p = 0; p < part_indices.size(); ++p) {
    const torch::Tensor part = a.index_select(2, part_indices[p].to(a.device()));
    states.push_back(std::get<0>(encoders[p]->as<torch::nn::LSTM>()->forward(part)));
  }
  return torch::cat(states, 2);  // h_s = h_s^1 (+) ... (+) h_s^5
}

torch::Tensor ReactionGeneratorImpl::encoder_view(const torch::Tensor& a) const {
  if (config.encoder_motion_gain == 1.0f) return a;
  const torch::Tensor first = a.narrow(1, 0, 1);
  return first + config.encoder_motion_gain * (a - first);
}

torch::Tensor ReactionGeneratorImpl::initial_pose(const torch::Tensor& a,
                                                  const torch::Tensor& start) const {
  const int64_t batch = a.size(0), dims = a.size(2);
  if (!config.conditioned()) return torch::zeros({batch, dims}, a.options());
  if (start.defined()) return start.to(a.options()).view({batch, dims});
  if (config.default_start.empty()) return torch::zeros({batch, dims}, a.options());
  return torch::tensor(config.default_start).to(a.options()).view({1, dims}).expand({batch, dims});
}

namespace {

// The fused decoder's inputs: the generator's weights and this batch's tensors.
FusedDecoderInputs fused_decoder_inputs_of(const ReactionGeneratorImpl& g,
                                           const torch::Tensor& keys, const torch::Tensor& states,
                                           const torch::Tensor& mask, const torch::Tensor& previous,
                                           const torch::Tensor& a, const torch::Tensor& z) {
  FusedDecoderInputs in;
  in.keys = keys, in.states = states, in.mask = mask, in.start = previous;
  if (g.config.decoder_sees_a) in.a = a;
  in.noise = z;
  in.query_weight = g.attention->query_projection->weight;
  in.score_weight = g.attention->score->weight;
  in.w_ih = g.decoder->weight_ih, in.w_hh = g.decoder->weight_hh;
  in.b_ih = g.decoder->bias_ih, in.b_hh = g.decoder->bias_hh;
  in.w_out = g.output->weight, in.b_out = g.output->bias;
  in.residual = g.config.residual();
  in.causal = g.config.causal;
  in.lookahead = g.config.lookahead;
  in.attention_prior = g.config.attention_prior;
  return in;
}

}  // namespace

GeneratorOutput ReactionGeneratorImpl::forward(const torch::Tensor& a, const torch::Tensor& mask,
                                               const torch::Tensor& lengths,
                                               const torch::Tensor& start,
                                               const torch::Tensor& noise) {
  GeneratorOutput out = forward_ungated(a, mask, lengths, start, noise);
  if (!config.motion_gate) return out;
  const torch::Tensor origin = initial_pose(a, start).unsqueeze(1);  // [B, 1, J*3]
  const torch::Tensor away = body_away(a);  // shared by the motion and the return gate
  const torch::Tensor gate = motion_gate(away, mask);
  out.poses = origin + gate * (out.poses - origin);
  if (config.path_gate) out.poses = gate_path(out.poses, origin, path_gate(a, mask));
  if (config.return_gate) out.poses = return_pose(out.poses, origin, held_share(away, mask));
  if (config.hand_reach) out.poses = reach_hands(out.poses, a, gate);
  return out;
}

GeneratorOutput ReactionGeneratorImpl::forward_ungated(const torch::Tensor& a,
                                                       const torch::Tensor& mask,
                                                       const torch::Tensor& lengths,
                                                       const torch::Tensor& start,
                                                       const torch::Tensor& noise) {
  const int64_t batch = a.size(0);
  torch::Tensor z;  // the same at every frame
  if (config.noise_dims > 0)
    z = noise.defined() ? noise.to(a.options()).view({batch, config.noise_dims})
                        : torch::zeros({batch, config.noise_dims}, a.options());
  const torch::Tensor states = encode(encoder_view(a));
  torch::Tensor keys, fixed_context;
  if (attention)
    keys = attention->project_keys(states);
  else
    fixed_context = last_valid(states, lengths);

  torch::Tensor previous = initial_pose(a, start);  // x_hat(-1)
  GeneratorOutput out = decode_in_frame(a, mask, keys, states, fixed_context, z, previous);
  out.encoded = states;
  return out;
}

GeneratorOutput ReactionGeneratorImpl::decode_in_frame(
    const torch::Tensor& a, const torch::Tensor& mask, const torch::Tensor& keys,
    const torch::Tensor& states, const torch::Tensor& fixed_context, const torch::Tensor& z,
    const torch::Tensor& previous) {
  if (!config.b_frame()) return decode(a, mask, keys, states, fixed_context, z, previous);
  // The decoder works in B's frame, its constant input also holding where A stands, and
  // its poses come back to A's frame for the losses.
  const DecoderFrames frames =
      decoder_frames_of(previous, config.joints, config.decoder_frame == "b-pose");
  const torch::Tensor constant =
      z.defined() ? torch::cat({z, frames.placement}, 1) : frames.placement;
  if (config.decoder_frame != "a+b") {
    GeneratorOutput out = decode(a, mask, keys, states, fixed_context, constant, frames.start);
    out.poses = from_decoder_frames(out.poses, frames);
    return out;
  }
  // "a+b": [B's motion in A's frame ; B's pose in B's frame], from [0 ; start in B's frame].
  const int64_t dims = previous.size(1);
  GeneratorOutput out = decode(a, mask, keys, states, fixed_context, constant,
                               torch::cat({torch::zeros_like(frames.start), frames.start}, 1));
  out.poses =
      out.poses.narrow(2, 0, dims) + from_decoder_frames(out.poses.narrow(2, dims, dims), frames);
  return out;
}

GeneratorOutput ReactionGeneratorImpl::decode(const torch::Tensor& a, const torch::Tensor& mask,
                                              const torch::Tensor& keys,
                                              const torch::Tensor& states,
                                              const torch::Tensor& fixed_context,
                                              const torch::Tensor& z,
                                              const torch::Tensor& previous) {
  if (fused && attention && !(config.dropout > 0 && is_training())) {
    // The whole decoder loop as one operation (train/internal/fused_decoder.h).
    const FusedDecoderInputs in =
        fused_decoder_inputs_of(*this, keys, states, mask, previous, a, z);
    if (fused_decoder_applies(in)) {
      const FusedDecoderOutputs out = fused_attentive_decoder(in);
      return {out.poses, out.attention, {}};
    }
  }
  return decode_stepwise(a, mask, keys, states, fixed_context, z, previous);
}

GeneratorOutput ReactionGeneratorImpl::decode_stepwise(
    const torch::Tensor& a, const torch::Tensor& mask, const torch::Tensor& keys,
    const torch::Tensor& states, const torch::Tensor& fixed_context, const torch::Tensor& z,
    torch::Tensor previous) {
  const int64_t batch = a.size(0), frames = a.size(1);
  torch::Tensor h = torch::zeros({batch, config.decoder_units}, a.options());
  torch::Tensor c = torch::zeros_like(h);
  std::vector<torch::Tensor> poses, weights;
  poses.reserve(frames);
  const torch::Tensor steps = torch::arange(frames, a.options()).unsqueeze(0);  // [1, S]
  for (int64_t t = 0; t < frames; ++t) {
    torch::Tensor context = fixed_context;
    if (attention) {
      // Streaming models see A only up to t + lookahead.
      const torch::Tensor visible =
          config.causal
              ? mask * (steps <= static_cast<double>(t + config.lookahead)).to(mask.dtype())
              : mask;
      torch::Tensor prior;
      if (config.attention_prior > 0)
        prior = -(steps - static_cast<double>(t)).square() /
                (2.0 * config.attention_prior * config.attention_prior);
      auto [r, alpha] = attention->forward(keys, states, h, visible, prior);  // uses h_dec(t-1)
      context = r;
      weights.push_back(alpha);
    }
    torch::Tensor seen = config.decoder_sees_a ? torch::cat({context, a.select(1, t)}, 1) : context;
    if (config.dropout > 0)
      seen = torch::nn::functional::dropout(
          seen,
          torch::nn::functional::DropoutFuncOptions().p(config.dropout).training(is_training()));
    const torch::Tensor input =
        z.defined() ? torch::cat({previous, seen, z}, 1) : torch::cat({previous, seen}, 1);
    std::tie(h, c) = decoder->forward(input, std::make_tuple(h, c));
    // Residual decoding: the output layer says how B moves from the previous frame.
    previous = config.residual() ? previous + output->forward(h) : output->forward(h);
    poses.push_back(previous);
  }
  GeneratorOutput out;
  out.poses = torch::stack(poses, 1);
  if (!weights.empty()) out.attention = torch::stack(weights, 1);
  return out;
}

}  // namespace reactgan

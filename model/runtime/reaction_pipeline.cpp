#include "model/runtime/reaction_pipeline.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/body_size.h"
#include "core/normalisation.h"
#include "model/runtime/motion_gate.h"
#include "model/runtime/runtime_generator.h"
#include "model/runtime/settle.h"

namespace reactgan::runtime {

namespace {

// from's frames written into to from frame at on.
void copy_frames(const Motion& from, Motion& to, int at) {
  std::copy(from.positions.begin(), from.positions.end(),
            to.positions.begin() + static_cast<size_t>(at) * to.joints * 3);
}

// B for a normalised clip in one generator call.
Motion react_whole(const ForwardPass& forward, const Motion& a, const Motion& start,
                   std::vector<float>* attention) {
  Motion b(a.frames, a.joints, a.fps);
  b.positions = forward(a.positions.data(), a.frames, attention,
                        start.empty() ? nullptr : start.positions.data());
  return b;
}

// B for a long normalised clip, window after window, each normalised on its own first
// frame of A (as the model expects) and started where B ended in the window before.
Motion react_in_windows(const ForwardPass& forward, const Motion& a, const Motion& start) {
  Motion b(a.frames, a.joints, a.fps);
  Motion from = start;  // B's state entering the window (empty: the model's default)
  for (int begin = 0; begin < a.frames; begin += kReactWindow) {
    const int count = std::min(kReactWindow, a.frames - begin);
    const Motion window = a.slice(begin, count);
    const NormalisingTransform local = normalising_transform(window);
    const Motion local_start = from.empty() ? Motion() : apply_transform(local, from);
    const Motion piece = invert_transform(
        local, react_whole(forward, apply_transform(local, window), local_start, nullptr));
    copy_frames(piece, b, begin);
    from = piece.slice(count - 1, 1);
  }
  return b;
}

// B for a normalised clip at the model's rate: whole, or in windows when it is long.
Motion react_at_model_rate(const ForwardPass& forward, const ReactionModelInfo& model,
                           const Motion& a, const Motion& start, std::vector<float>* attention) {
  if (model.conditioned && !attention && a.frames > kReactWindow)
    return react_in_windows(forward, a, start);
  return react_whole(forward, a, start, attention);
}

// piece's attention map (frames x frames) placed at frames [at, at + frames) of the take's.
void place_attention(const std::vector<float>& piece, int frames, int at, int take_frames,
                     std::vector<float>& attention) {
  for (int t = 0; t < frames; ++t)
    std::copy(piece.begin() + static_cast<size_t>(t) * frames,
              piece.begin() + static_cast<size_t>(t + 1) * frames,
              attention.begin() + static_cast<size_t>(t + at) * take_frames + at);
}

// B for A's frames [from, end) of a, started at start (empty: the model's default). A's
// first stretch is in its own frame already; a later one is normalised on its first frame,
// as SBU's clips are cut. Fills attention (the stretch's frames squared) when not null.
Motion react_stretch(const ForwardPass& forward, const ReactionModelInfo& model, const Motion& a,
                     int from, int end, const Motion& start, std::vector<float>* attention) {
  const Motion stretch = a.slice(from, end - from);
  const NormalisingTransform local =
      from > 0 ? normalising_transform(stretch) : NormalisingTransform{};
  return invert_transform(
      local,
      react_at_model_rate(forward, model, apply_transform(local, stretch),
                          start.empty() ? Motion() : apply_transform(local, start), attention));
}

// B for a take at the model's rate, a start-conditioned model's: the model reacts to each
// stretch of A's motion. While A stands first, B waits at wait_at (when given) and the
// model reacts from kIdleLeadSeconds before A moves (A's last frame when it never does);
// once A has stood after moving (settle.h), B eases to rest and waits there until A moves
// again. The attention map, when asked for, holds each stretch's at its frames (the
// waiting rows are 0).
Motion react_take(const ForwardPass& forward, const ReactionModelInfo& model, const Motion& a,
                  const Motion& start, const Motion& wait_at, std::vector<float>* attention) {
  Motion b(a.frames, a.joints, a.fps);
  if (attention) attention->assign(static_cast<size_t>(a.frames) * a.frames, 0.0f);
  std::optional<WaitingB> waiting;
  if (!wait_at.empty()) waiting = WaitingB{wait_at.positions, {}, a.fps};
  const auto pose = [&a](const std::vector<float>& p) {
    return pose_motion(p.data(), a.joints, a.fps);
  };
  for (int begin = 0; begin < a.frames;) {
    const int idle = waiting ? std::min(opening_idle_frames(a, begin), a.frames - begin - 1) : 0;
    for (int f = 0; f < idle; ++f) copy_frames(pose(waiting->at(f)), b, begin + f);
    // The model starts where B stands: its start, or its waiting pose once it has waited.
    const bool from_waiting = waiting && (idle > 0 || waiting->settled());
    const int from = begin + idle;
    const int stood = settle_frame(a, from);
    const int end = stood < 0 ? a.frames : stood + 1;
    std::vector<float> stretch_attention;
    copy_frames(
        react_stretch(forward, model, a, from, end, from_waiting ? pose(waiting->at(idle)) : start,
                      attention ? &stretch_attention : nullptr),
        b, from);
    if (attention) place_attention(stretch_attention, end - from, from, a.frames, *attention);
    if (stood < 0) break;
    waiting = WaitingB{b.slice(stood, 1).positions, b.slice(stood - 1, 1).positions, a.fps};
    begin = end;
  }
  return b;
}

}  // namespace

Motion default_start_motion(const ReactionModelInfo& model) {
  if (!model.conditioned || model.default_start.empty()) return Motion();
  Motion start(1, static_cast<int>(model.default_start.size() / 3), model.fps);
  start.positions = model.default_start;
  return start;
}

int opening_idle_frames(const Motion& a, int from) {
  const size_t pose = static_cast<size_t>(a.joints) * 3;
  const float* first = a.positions.data() + from * pose;
  for (int f = from; f < a.frames; ++f)
    if (distance_from_first(first, a.positions.data() + f * pose, static_cast<int>(pose)) >=
        kIdleDistance)
      return std::max(f - from - idle_lead_frames(a.fps), 0);
  return a.frames - from;
}

WorldReaction react_in_world(const ForwardPass& forward, const ReactionModelInfo& model,
                             const Motion& a_world, const Motion* start_world,
                             bool with_attention) {
  const NormalisingTransform transform = normalising_transform(a_world);
  const Motion a = apply_transform(transform, a_world);
  const Motion start = start_world && !start_world->empty()
                           ? apply_transform(transform, start_world->slice(0, 1))
                           : Motion();
  WorldReaction reaction;
  // The model sees A at the frame rate it was trained at (SBU: 15 fps), so that a kick
  // takes as many frames as in training; B comes back at A's own rate and length.
  reaction.resampled = std::abs(a.fps - model.fps) > 0.01f * model.fps;
  const Motion a_model = reaction.resampled ? resample_motion(a, model.fps) : a;
  const bool attention = with_attention && model.has_attention;
  std::vector<float>* attention_map = attention ? &reaction.attention : nullptr;
  // B waits at its start, or without one where the model places B by A's first frame.
  const Motion wait_at = start.empty() ? default_start_motion(model) : start;
  Motion b = model.conditioned ? react_take(forward, model, a_model, start, wait_at, attention_map)
                               : react_at_model_rate(forward, model, a_model, start, attention_map);
  if (attention) reaction.attention_frames = a_model.frames;
  if (reaction.resampled) b = resample_motion(b, a.fps, a.frames);
  // B starts as it stands and keeps its body: the start pose's bone lengths throughout
  // (without a start, those of its first frame, where the model places it).
  if (model.conditioned) b = start.empty() ? on_own_first_body(b) : from_start(b, start);
  reaction.b = invert_transform(transform, b);
  reaction.b_normalised = std::move(b);
  return reaction;
}

WorldReaction react_in_world(const RuntimeGenerator& generator, const Motion& a_world,
                             const Motion* start_world, bool with_attention,
                             const std::vector<float>* noise) {
  const float* z = noise && !noise->empty() ? noise->data() : nullptr;
  // Long clips react in windows: each takes the same z, so B stays one sample throughout.
  const ForwardPass forward = [&generator, z](const float* a, int frames,
                                              std::vector<float>* attention, const float* start) {
    return generator.forward(a, frames, attention, start, z);
  };
  const GeneratorShape& shape = generator.shape();
  return react_in_world(
      forward,
      {shape.fps, shape.conditioned, shape.generator == "part_attentive", shape.default_start},
      a_world, start_world, with_attention);
}

}  // namespace reactgan::runtime

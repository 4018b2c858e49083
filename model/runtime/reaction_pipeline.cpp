#include "model/runtime/reaction_pipeline.h"

#include <algorithm>
#include <cmath>

#include "core/body_size.h"
#include "core/normalisation.h"
#include "model/runtime/runtime_generator.h"

namespace reactgan::runtime {

namespace {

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
    std::copy(piece.positions.begin(), piece.positions.end(),
              b.positions.begin() + static_cast<size_t>(begin) * a.joints * 3);
    from = piece.slice(count - 1, 1);
  }
  return b;
}

}  // namespace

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
  Motion b = model.conditioned && !attention && a_model.frames > kReactWindow
                 ? react_in_windows(forward, a_model, start)
                 : react_whole(forward, a_model, start, attention ? &reaction.attention : nullptr);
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
  return react_in_world(forward,
                        {shape.fps, shape.conditioned, shape.generator == "part_attentive"},
                        a_world, start_world, with_attention);
}

}  // namespace reactgan::runtime

#pragma once
// The one way reactgan turns A's motion in the world into B's: every front end (react,
// batch react, the Blender add-on through the CLI, the training side's ReactionModel, a
// game engine) goes through react_in_world, so they cannot drift apart.
//
//   A (world) -> A's frame (A faces +Z, pelvis at the origin at frame 0)
//     -> the model's frame rate -> B waits out A's opening idle
//     -> the generator (long clips in windows)
//     -> A's frame rate and length -> B eased into its start pose, keeping its bone lengths
//     -> the world
#include <algorithm>
#include <functional>
#include <vector>

#include "core/motion.h"

namespace reactgan::runtime {

class RuntimeGenerator;

// One generator call on a normalised clip: a is frames x dims, start (dims values, or null
// for the model's default). Fills attention (frames x frames) when it is not null.
using ForwardPass = std::function<std::vector<float>(
    const float* a, int frames, std::vector<float>* attention, const float* start)>;

struct ReactionModelInfo {
  float fps = 15.0f;         // the frame rate the model was trained at
  bool conditioned = false;  // B's start pose is an input (condition "start")
  bool has_attention = false;
  // Where the model places B without a start (conditioned models; in A's normalised frame,
  // dims values, or empty): B waits there through A's opening idle.
  std::vector<float> default_start;
};

struct WorldReaction {
  Motion b;             // world space, at A's frame rate and length
  Motion b_normalised;  // the same B in A's normalised frame
  // attention[t * attention_frames + s]: weight of A's frame s (at the model's rate) for
  // B's frame t; empty unless asked for.
  std::vector<float> attention;
  int attention_frames = 0;
  bool resampled = false;  // A was resampled to the model's frame rate and B back
};

// Long clips of start-conditioned models react in windows of this many frames, each
// started where B ended in the one before: the model was trained on clips of up to 46
// frames, and attention over a whole long clip costs frames^2.
inline constexpr int kReactWindow = 128;

// A take that opens with idle: a start-conditioned B stands at its start (without one, at
// the model's default start placed by A's first frame) until A's joints have moved
// kIdleDistance (mean over the joints, metres) from A's first frame, and the generator
// reacts from kIdleLeadSeconds before that, as SBU's clips are cut where A starts:
// otherwise its clock runs through the idle and B lags or jumps.
inline constexpr float kIdleDistance = 0.02f;
// 133 ms: 2 frames at SBU's 15 fps.
inline constexpr float kIdleLeadSeconds = 2.0f / 15.0f;
inline int idle_lead_frames(float fps) { return frames_in(kIdleLeadSeconds, fps); }
// The frames of a's (model rate) opening idle from frame `from` on that B waits out (A's
// motion measured from its frame `from`): 0 when A moves at once, all of them when A never
// moves.
int opening_idle_frames(const Motion& a, int from = 0);
// The model's default start as a one-frame motion in A's normalised frame; empty for a
// model without one.
Motion default_start_motion(const ReactionModelInfo& model);

// start_world: B's start pose (its first frame is used), or null. with_attention: also
// return the frames x frames attention map (then the clip is never split into windows).
WorldReaction react_in_world(const ForwardPass& forward, const ReactionModelInfo& model,
                             const Motion& a_world, const Motion* start_world,
                             bool with_attention = false);
// noise: z for a model with a sampler (runtime/reaction_noise.h); null or empty: z = 0.
WorldReaction react_in_world(const RuntimeGenerator& generator, const Motion& a_world,
                             const Motion* start_world, bool with_attention = false,
                             const std::vector<float>* noise = nullptr);

}  // namespace reactgan::runtime

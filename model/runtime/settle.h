#pragma once
// A take whose A stands after it has moved: B's reaction would otherwise run on through
// the idle at the rate the decoder last moved it (SBU's clips are cut where A stops, so the
// model never saw A stand for long). Once A has stood for kSettleSeconds, B eases to rest
// over kSettleEaseSeconds and waits there, and reacts afresh when A moves again
// (reaction_pipeline.h's opening idle, from where B stands).
// react_in_world and LiveReactor decide it with the same StandingWatch.
#include <vector>

#include "core/motion.h"
#include "model/runtime/reaction_pipeline.h"

namespace reactgan::runtime {

// 0.8 s (12 frames at SBU's 15 fps): no clip of SBU's kicking, pushing, punching, shaking
// hands or exchanging has A stand that long before its last frame (approaching has seven:
// there A stands and B walks up).
inline constexpr float kSettleSeconds = 0.8f;
// 267 ms: 4 frames at 15 fps.
inline constexpr float kSettleEaseSeconds = 4.0f / 15.0f;
// B's step shrinks by this factor each eased frame at 15 fps (it goes on about one more step
// in all), and with the same half-life at any rate.
inline constexpr float kSettleDecay = 0.5f;
// Those at a model's rate (core/motion.h's frames_in).
inline int settle_frames(float fps) { return frames_in(kSettleSeconds, fps); }
inline int settle_ease_frames(float fps) { return frames_in(kSettleEaseSeconds, fps); }
float settle_decay(float fps);

// Watches A frame by frame: it has stood once it has moved kIdleDistance (mean over the
// joints) from the first frame watched and its last `settle_frames` + 1 frames all lie within
// kIdleDistance of the oldest of them. (A that has not moved yet is in its opening idle.)
// The frames are kept in a ring, so that a live reactor's step allocates nothing.
class StandingWatch {
 public:
  explicit StandingWatch(int settle_frames) : kept_frames_(settle_frames + 1) {}
  void push(const float* a_frame, int dims);
  bool stood() const;
  void reset();

 private:
  const float* kept(int slot) const { return kept_.data() + static_cast<size_t>(slot) * dims_; }

  int kept_frames_;
  int dims_ = 0;
  std::vector<float> first_;
  bool moved_ = false;
  std::vector<float> kept_;  // the last kept_frames_ frames, frame pushed_ % kept_frames_ oldest
  int pushed_ = 0;           // frames pushed since the last reset
};

// The first frame of a, from frame `from` on, by which A has stood (StandingWatch at a's
// rate fed from `from`), or -1 when A does not stand before its end.
int settle_frame(const Motion& a, int from);

// B's pose k >= 1 frames after the frame it settles at: last (B's pose there) carried on
// along last - before (its step into it) by d^1 + ... + d^k of that step, d the
// settle_decay and k capped at the settle_ease_frames at fps (dims values each).
std::vector<float> settled_pose(const std::vector<float>& last, const std::vector<float>& before,
                                int k, float fps);

// Where B stands while it waits for A to move: at its start (the opening idle), or, once it
// has settled, eased on from its last two poses and then held.
struct WaitingB {
  std::vector<float> last;    // B's start, or its pose at the frame it settled at
  std::vector<float> before;  // its pose the frame before that; empty at the opening idle
  float fps;                  // the model's rate
  bool settled() const { return !before.empty(); }
  // B's pose at frame k >= 0 of the wait.
  std::vector<float> at(int k) const {
    return settled() ? settled_pose(last, before, k + 1, fps) : last;
  }
};

}  // namespace reactgan::runtime

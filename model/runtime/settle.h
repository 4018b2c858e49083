#pragma once
// A take whose A stands after it has moved: B's reaction would otherwise run on through
// the idle at the rate the decoder last moved it (SBU's clips are cut where A stops, so the
// model never saw A stand for long). Once A has stood for kSettleFrames frames (at the
// model's rate), B eases to rest over kSettleEaseFrames frames and waits there, and reacts
// afresh when A moves again (reaction_pipeline.h's opening idle, from where B stands).
// react_in_world and LiveReactor decide it with the same StandingWatch.
#include <vector>

#include "core/motion.h"

namespace reactgan::runtime {

// 0.8 s at SBU's 15 fps: no clip of SBU's kicking, pushing, punching, shaking hands or
// exchanging has A stand that long before its last frame (approaching has seven: there A
// stands and B walks up).
inline constexpr int kSettleFrames = 12;
inline constexpr int kSettleEaseFrames = 4;
// B's step shrinks by this factor each eased frame: it goes on about one more step in all.
inline constexpr float kSettleDecay = 0.5f;

// Watches A frame by frame: it has stood once it has moved kIdleDistance (mean over the
// joints) from the first frame watched and its last settle_frames + 1 frames all lie within
// kIdleDistance of the oldest of them. (A that has not moved yet is in its opening idle.)
// The frames are kept in a ring, so that a live reactor's step allocates nothing.
class StandingWatch {
 public:
  explicit StandingWatch(int settle_frames = kSettleFrames) : kept_frames_(settle_frames + 1) {}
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

// The first frame of a, from frame `from` on, by which A has stood (StandingWatch fed from
// `from`), or -1 when A does not stand before its end.
int settle_frame(const Motion& a, int from);

// B's pose k >= 1 frames after the frame it settles at: last (B's pose there) carried on
// along last - before (its step into it) by kSettleDecay^1 + ... + kSettleDecay^k of
// that step, k capped at kSettleEaseFrames (dims values each).
std::vector<float> settled_pose(const std::vector<float>& last, const std::vector<float>& before,
                                int k);

// Where B stands while it waits for A to move: at its start (the opening idle), or, once it
// has settled, eased on from its last two poses and then held.
struct WaitingB {
  std::vector<float> last;    // B's start, or its pose at the frame it settled at
  std::vector<float> before;  // its pose the frame before that; empty at the opening idle
  bool settled() const { return !before.empty(); }
  // B's pose at frame k >= 0 of the wait.
  std::vector<float> at(int k) const {
    return settled() ? settled_pose(last, before, k + 1) : last;
  }
};

}  // namespace reactgan::runtime

#pragma once
// B keeps its body: a generated motion is put onto the bone lengths of a given pose (B's
// start state), so a reaction never shrinks or stretches the character it animates.
#include <vector>

#include "core/motion.h"

namespace reactgan {

// Lengths of the skeleton's bones at one frame, in skeleton joint order of the child
// (joints without a parent are skipped). The built-in 15-joint skeleton.
std::vector<float> bone_lengths_at(const Motion& motion, int frame);

// Every frame with each bone scaled to lengths (as bone_lengths_at gives them), keeping
// the root where it is and each bone's direction; children move with their parent.
Motion with_bone_lengths(const Motion& motion, const std::vector<float>& lengths);

// A pose (joints x 3 floats) as a one-frame motion.
Motion pose_motion(const float* pose, int joints, float fps);

// A generated B made to start as B stands: the first frame's offset from the start pose is
// taken out, fading to nothing over `ease_frames` (the model's first step may land a few cm
// off, which an animator sees as a jump from the pose the character stood in), then every
// frame put onto the start pose's bone lengths.
Motion from_start(const Motion& generated, const Motion& start, int ease_frames);
// The same over kStartEaseSeconds at the generated motion's rate: 4 frames at SBU's 15 fps,
// 16 at 60, so that the offset fades as slowly at every rate.
inline constexpr float kStartEaseSeconds = 4.0f / 15.0f;
int start_ease_frames(float fps);
Motion from_start(const Motion& generated, const Motion& start);

// A B generated without a start pose (where the model places it) kept on the body of its
// own first frame, as from_start keeps a start's: without it the bones drift by a few cm
// over a clip, and a rig fitted to the first frame cannot follow a stretched arm.
Motion on_own_first_body(const Motion& generated);

// from_start one frame at a time, for a B that streams: keep(frame 0), keep(frame 1), ...
// give from_start's frames, each as soon as it is generated.
class StartKeeper {
 public:
  // The offset eases out over start_ease_frames at start's rate (its fps: the frames'),
  // as from_start's.
  explicit StartKeeper(const Motion& start);
  StartKeeper(const Motion& start, int ease_frames);
  // on_own_first_body one frame at a time: the first pose kept is the start.
  StartKeeper(int joints, float fps);
  // The generated pose of the next frame (joints x 3 floats), changed in place.
  void keep(float* pose);
  void reset();

 private:
  Motion start_;  // empty until the first pose, for a keeper of B's own first frame
  std::vector<float> lengths_, first_offset_;
  int joints_;
  float fps_;
  bool starts_at_first_pose_ = false;
  int ease_frames_, frame_ = 0;
};

}  // namespace reactgan

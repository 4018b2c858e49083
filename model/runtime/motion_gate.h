#pragma once
// The motion gate (ModelConfig::motion_gate), and the path gate beside it: B's pose at frame t is
// start + g_t (decoded - start), where g_t = m_t^2 / (m_t^2 + s^2) grows with m_t, the largest mean
// joint distance of A from its first frame up to frame t + lead. So B stands still while A does and
// may move only as far ahead of A's motion as the lead. The LibTorch generator computes the same in
// tensor expressions (its scale is learnt); the runtime and the streaming reactor use these.
#include <cstddef>
#include <vector>

namespace reactgan::runtime {

// The mean distance of A's joints from A's first frame, for one frame (dims = joints x 3).
float distance_from_first(const float* first, const float* frame, int dims);
// How far A's torso has gone over the floor (x, z) from its first frame (SBU's joints).
float torso_path_from_first(const float* first, const float* frame, int dims);

// What a gate measures of A: its joints' mean distance from A's first frame (the motion
// gate), or its torso's way over the floor (the path gate, ModelConfig::path_gate).
enum class GateMeasure { body, torso_path };

// Tracks A frame by frame and gives the gate of each decoded frame.
class MotionGate {
 public:
  // Metres: a farthest distance under this counts as no motion in held() (and in LibTorch's).
  static constexpr float kHeldFloor = 1e-3f;
  MotionGate(int lead, float scale, GateMeasure measure = GateMeasure::body)
      : lead_(lead), scale_(scale), measure_(measure) {}
  // A's next frame (normalised, dims values); its first frame is the reference.
  void push(const float* a_frame, int dims);
  // The gate of frame t, from A up to t + lead (or A's last frame pushed).
  float at(int t) const;
  // The share of its farthest distance so far that A holds at frame t + lead (or A's last
  // frame pushed): 1 while A moves away, less as A comes back (the return gate); 1 for an
  // A that has not moved, whose gate holds B anyway.
  float held(int t) const;

 private:
  // The frame of A that decoded frame t sees: t + lead, or A's last frame pushed (non-empty).
  size_t seen(int t) const;

  int lead_;
  float scale_;
  GateMeasure measure_;
  std::vector<float> first_;
  std::vector<float> distances_;  // the distance from the first frame at each frame
  std::vector<float> farthest_;   // the largest distance from the first frame up to each frame
};

// pose = start + gate (pose - start), over dims values.
void gate_pose(float gate, const float* start, int dims, float* pose);
// The path gate: B's torso's way over the floor since its start, d (x, z), is kept only
// by the gate, every joint moved by -(1 - gate) d, so that B's pose about its torso is
// untouched and B steps only as far as A's torso has gone (SBU's joints).
void gate_path(float gate, const float* start, int dims, float* pose);
// The return gate: B's pose about its torso, as changed since its start, is kept by the
// share A holds of its farthest motion (MotionGate::held), so that B's flinch eases as A's
// kick comes back; B's torso, and so its way over the floor, is untouched (SBU's joints).
void return_pose(float held, const float* start, int dims, float* pose);

}  // namespace reactgan::runtime

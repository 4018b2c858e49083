#pragma once
// The hand reach (ModelConfig::hand_reach): each of B's hands closes its gap to A's nearer
// hand once it is within reach, as a person's hand finishes a handshake or a handover that
// it has begun. For B's hand h at frame t and A's hands at the same frame, the target is
// A's hand nearer h (a soft minimum over both, so that nothing jumps where they are
// equally near), d its distance, and
//   g = strength / (1 + exp((d - radius) / softness)),
//   h <- h + g max(0, 1 - contact / d) (target - h),
// with the elbow moved by kElbowShare of the hand's step, so that the forearm follows.
// radius, contact and softness are learnt (metres); strength is the motion gate's g_t
// (runtime/motion_gate.h), so that B's hands too hold still for an A that stands still.
// The LibTorch generator computes the same in tensor expressions; the runtime and the
// streaming reactor use this.

namespace reactgan::runtime {

struct HandReach {
  static constexpr float kElbowShare = 0.5f;
  static constexpr float kNearness = 0.05f;  // metres: the soft minimum's temperature
  static constexpr float kEpsilon = 1e-12f;  // under the square roots, as LibTorch's
  float radius = 0.3f, contact = 0.1f, softness = 0.05f;

  // One pose of B (SBU's 15 joints x 3, A's normalised frame) beside A's pose at the same
  // frame, in place.
  void apply(float strength, const float* a_pose, float* b_pose) const;
};

}  // namespace reactgan::runtime

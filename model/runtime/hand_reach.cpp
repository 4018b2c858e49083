#include "model/runtime/hand_reach.h"

#include <algorithm>
#include <cmath>

#include "core/skeleton.h"

namespace reactgan::runtime {

namespace {

float distance(const float* p, const float* q) {
  const float dx = p[0] - q[0], dy = p[1] - q[1], dz = p[2] - q[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz + HandReach::kEpsilon);
}

// A's hand nearer `hand`, as the soft minimum over both of A's hands.
void nearer_hand(const float* a_pose, const float* hand, float* target) {
  const float* left = a_pose + 3 * sbu::kLeftHand;
  const float* right = a_pose + 3 * sbu::kRightHand;
  const float d_left = distance(left, hand), d_right = distance(right, hand);
  const float nearest = std::min(d_left, d_right);
  const float w_left = std::exp(-(d_left - nearest) / HandReach::kNearness);
  const float w_right = std::exp(-(d_right - nearest) / HandReach::kNearness);
  const float sum = w_left + w_right;
  for (int axis = 0; axis < 3; ++axis)
    target[axis] = (w_left * left[axis] + w_right * right[axis]) / sum;
}

}  // namespace

void HandReach::apply(float strength, const float* a_pose, float* b_pose) const {
  const int hands[2][2] = {{sbu::kLeftHand, sbu::kLeftElbow}, {sbu::kRightHand, sbu::kRightElbow}};
  float steps[2][3];
  for (int side = 0; side < 2; ++side) {  // both hands from B's decoded pose
    const float* hand = b_pose + 3 * hands[side][0];
    float target[3];
    nearer_hand(a_pose, hand, target);
    const float gap = distance(target, hand);
    const float gate = strength / (1.0f + std::exp((gap - radius) / softness));
    const float share = gate * std::max(0.0f, 1.0f - contact / gap);
    for (int axis = 0; axis < 3; ++axis) steps[side][axis] = share * (target[axis] - hand[axis]);
  }
  for (int side = 0; side < 2; ++side)
    for (int axis = 0; axis < 3; ++axis) {
      b_pose[3 * hands[side][0] + axis] += steps[side][axis];
      b_pose[3 * hands[side][1] + axis] += kElbowShare * steps[side][axis];
    }
}

}  // namespace reactgan::runtime

#include "contact_solver.h"

#include <algorithm>
#include <limits>

#include "core/contact_metrics.h"
#include "core/skeleton.h"
#include "two_bone_ik.h"

namespace reactgan {

namespace {
using namespace sbu;

struct Arm {
  int shoulder, elbow, hand;
};
constexpr Arm kArms[2] = {{kLeftShoulder, kLeftElbow, kLeftHand},
                          {kRightShoulder, kRightElbow, kRightHand}};

// Per frame, A's hand nearest to B's `hand` and whether it is within reach.
struct HandContact {
  std::vector<int> a_hand;
  std::vector<char> touching;
};
HandContact find_contact(const Motion& a, const Motion& b, int hand, float reach) {
  HandContact contact{std::vector<int>(b.frames, kLeftHand), std::vector<char>(b.frames, 0)};
  for (int f = 0; f < b.frames && f < a.frames; ++f) {
    float nearest = std::numeric_limits<float>::infinity();
    for (int a_hand : {kLeftHand, kRightHand}) {
      const float d = (a.at(f, a_hand) - b.at(f, hand)).norm();
      if (d < nearest) nearest = d, contact.a_hand[f] = a_hand;
    }
    contact.touching[f] = nearest < reach;
  }
  return contact;
}

// 1 inside a contact, falling linearly to 0 over `blend` frames on either side.
std::vector<float> contact_weights(const std::vector<char>& touching, int blend) {
  const int n = static_cast<int>(touching.size());
  std::vector<float> weight(n, 0.0f);
  for (int f = 0; f < n; ++f) {
    if (!touching[f]) continue;
    for (int g = std::max(0, f - blend); g <= std::min(n - 1, f + blend); ++g)
      weight[g] = std::max(weight[g], 1.0f - static_cast<float>(std::abs(g - f)) / (blend + 1));
  }
  return weight;
}

// B's arm re-solved, frame by frame, so its hand moves towards A's by the weight.
void meet_hands(const Motion& a, Motion& b, const Arm& arm, const ContactOptions& options) {
  const HandContact contact = find_contact(a, b, arm.hand, options.hand_reach_m);
  const std::vector<float> weight = contact_weights(contact.touching, options.blend_frames);
  for (int f = 0; f < b.frames && f < a.frames; ++f) {
    if (weight[f] <= 0) continue;
    const Eigen::Vector3f shoulder = b.at(f, arm.shoulder), elbow = b.at(f, arm.elbow),
                          hand = b.at(f, arm.hand);
    const float upper = (elbow - shoulder).norm(), lower = (hand - elbow).norm();
    // The meeting point: gap short of A's hand, on the way from B's.
    const Eigen::Vector3f other = a.at(f, contact.a_hand[f]);
    const Eigen::Vector3f away = hand - other;
    const float distance = away.norm();
    const Eigen::Vector3f meet = distance > options.hand_gap_m
                                     ? Eigen::Vector3f(other + away / distance * options.hand_gap_m)
                                     : hand;
    const Eigen::Vector3f target = hand + weight[f] * (meet - hand);
    const Eigen::Vector3f new_elbow = solve_middle_joint(shoulder, target, elbow, upper, lower);
    b.at(f, arm.elbow) = new_elbow;
    const Eigen::Vector3f forearm = target - new_elbow;
    b.at(f, arm.hand) =
        new_elbow + (forearm.norm() > 1e-6f ? Eigen::Vector3f(forearm.normalized() * lower)
                                            : Eigen::Vector3f(hand - elbow));
  }
}

void keep_feet_above(Motion& b, float floor) {
  for (int f = 0; f < b.frames; ++f) {
    const float lowest = std::min(b.at(f, kLeftFoot).y(), b.at(f, kRightFoot).y());
    if (lowest >= floor) continue;
    for (int j = 0; j < b.joints; ++j) b.at(f, j).y() += floor - lowest;
  }
}
}  // namespace

Motion solve_contacts(const Motion& a, const Motion& b, const ContactOptions& options) {
  Motion out = b;
  if (b.empty() || a.empty()) return out;
  if (options.feet) keep_feet_above(out, floor_height(a, b.slice(0, 1)));
  if (options.hands)
    for (const Arm& arm : kArms) meet_hands(a, out, arm, options);
  return out;
}

}  // namespace reactgan

#include "retarget/contact_solver.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <limits>

#include "core/contact_metrics.h"
#include "core/skeleton.h"
#include "retarget/internal/two_bone_ik.h"

namespace reactgan {

namespace {
using namespace sbu;

struct Arm {
  int shoulder, elbow, hand;
};
constexpr Arm kArms[2] = {{kLeftShoulder, kLeftElbow, kLeftHand},
                          {kRightShoulder, kRightElbow, kRightHand}};

// Per frame, A's hand nearest to B's `hand` and how far it is.
struct HandContact {
  std::vector<int> a_hand;
  std::vector<float> distance;
};
HandContact find_contact(const Motion& a, const Motion& b, int hand) {
  const int frames = std::min(a.frames, b.frames);
  HandContact contact{std::vector<int>(frames, kLeftHand),
                      std::vector<float>(frames, std::numeric_limits<float>::infinity())};
  for (int f = 0; f < frames; ++f)
    for (int a_hand : {kLeftHand, kRightHand}) {
      const float d = (a.at(f, a_hand) - b.at(f, hand)).norm();
      if (d < contact.distance[f]) contact.distance[f] = d, contact.a_hand[f] = a_hand;
    }
  return contact;
}

// How far each frame's hand moves to the meeting point. An approach is a run of frames with
// the hands within `approach_m`; within it the weight rises from 0 at approach_m to 1 at
// reach_m, or at the run's closest frame when the hands never come that close (a hand the
// model sends late or short arrives at the closest moment). Continuous in the distance, so
// no frame jumps.
std::vector<float> approach_weights(const std::vector<float>& distance, float reach_m,
                                    float approach_m) {
  const int n = static_cast<int>(distance.size());
  std::vector<float> weight(n, 0.0f);
  for (int start = 0; start < n;) {
    if (distance[start] >= approach_m) {
      ++start;
      continue;
    }
    int end = start;
    float closest = distance[start];
    while (end < n && distance[end] < approach_m) closest = std::min(closest, distance[end++]);
    const float full = std::max(reach_m, closest);
    for (int f = start; f < end; ++f)
      weight[f] = full >= approach_m
                      ? 1.0f
                      : std::clamp((approach_m - distance[f]) / (approach_m - full), 0.0f, 1.0f);
    start = end;
  }
  return weight;
}

// B's arm re-solved, frame by frame, so its hand moves towards A's by the weight.
// Where the meeting point is beyond the arm's reach, B bows towards it: the upper body
// (torso, neck, head, both arms) turns about the hip line, by the least angle up to
// max_lean that brings the shoulder within reach, scaled by the contact's weight. The hips
// and legs stay, and so does every bone's length.
void lean_towards(Motion& b, int f, const Arm& arm, const Eigen::Vector3f& target, float reach,
                  float weight, float max_lean) {
  using Vec = Eigen::Vector3f;
  const Vec left_hip = b.at(f, kLeftHip), right_hip = b.at(f, kRightHip);
  const Vec pivot = 0.5f * (left_hip + right_hip);
  const Vec axis = (left_hip - right_hip).normalized();
  if (!axis.allFinite() || (target - b.at(f, arm.shoulder)).norm() <= reach) return;
  // Which way about the hip line brings the shoulder forward to the target.
  float best_angle = 0, best_distance = (target - b.at(f, arm.shoulder)).norm();
  for (float sign : {1.0f, -1.0f})
    for (int step = 1; step <= 30; ++step) {
      const float angle = sign * max_lean * step / 30.0f;
      const Vec shoulder = pivot + Eigen::AngleAxisf(angle, axis) * (b.at(f, arm.shoulder) - pivot);
      const float distance = (target - shoulder).norm();
      if (distance < best_distance) best_distance = distance, best_angle = angle;
      if (distance <= reach) break;
    }
  const Eigen::AngleAxisf lean(weight * best_angle, axis);
  for (int j : {kHead, kNeck, kTorso, kLeftShoulder, kLeftElbow, kLeftHand, kRightShoulder,
                kRightElbow, kRightHand})
    b.at(f, j) = pivot + lean * (b.at(f, j) - pivot);
}

void meet_hands(const Motion& a, Motion& b, const Arm& arm, const ContactOptions& options) {
  const HandContact contact = find_contact(a, b, arm.hand);
  const std::vector<float> weight =
      approach_weights(contact.distance, options.hand_reach_m, options.hand_approach_m);
  for (int f = 0; f < b.frames && f < a.frames; ++f) {
    if (weight[f] <= 0) continue;
    // The meeting point: gap short of A's hand, on the way from B's.
    const Eigen::Vector3f other = a.at(f, contact.a_hand[f]);
    const Eigen::Vector3f away = b.at(f, arm.hand) - other;
    const float distance = away.norm();
    const Eigen::Vector3f meet = distance > options.hand_gap_m
                                     ? Eigen::Vector3f(other + away / distance * options.hand_gap_m)
                                     : Eigen::Vector3f(b.at(f, arm.hand));
    const float arm_length = (b.at(f, arm.elbow) - b.at(f, arm.shoulder)).norm() +
                             (b.at(f, arm.hand) - b.at(f, arm.elbow)).norm();
    lean_towards(b, f, arm, meet, 0.98f * arm_length, weight[f], options.max_lean_rad);
    const Eigen::Vector3f shoulder = b.at(f, arm.shoulder), elbow = b.at(f, arm.elbow),
                          hand = b.at(f, arm.hand);
    const float upper = (elbow - shoulder).norm(), lower = (hand - elbow).norm();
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

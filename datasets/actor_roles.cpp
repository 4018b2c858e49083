#include "datasets/actor_roles.h"

#include <algorithm>

#include "core/error.h"
#include "core/skeleton.h"

namespace reactgan {

namespace {

// SBU's folder numbers
constexpr int kKicking = 3, kPushing = 4, kShakingHands = 5, kHugging = 6, kExchanging = 7,
              kPunching = 8;

float foot_lift(const Motion& m) {
  float lift = 0;
  for (int foot : {sbu::kLeftFoot, sbu::kRightFoot})
    for (int t = 0; t < m.frames; ++t) lift = std::max(lift, m.at(t, foot).y() - m.at(0, foot).y());
  return lift;
}

// The farthest the torso gets toward where the other person's torso started, over the floor.
float torso_advance(const Motion& m, const Motion& other) {
  Eigen::Vector3f toward = other.at(0, sbu::kTorso) - m.at(0, sbu::kTorso);
  toward.y() = 0;
  if (toward.norm() < 1e-6f) return 0;
  toward.normalize();
  float advance = 0;
  for (int t = 0; t < m.frames; ++t)
    advance = std::max(advance, (m.at(t, sbu::kTorso) - m.at(0, sbu::kTorso)).dot(toward));
  return advance;
}

bool is_sbu_pair(const Interaction& interaction) {
  return interaction.a.joints == sbu::kJointCount && interaction.b.joints == sbu::kJointCount &&
         interaction.a.frames > 0 && interaction.b.frames > 0;
}

}  // namespace

Roles roles_from_name(const std::string& name, const std::string& given_as) {
  if (name == "recorded") return Roles::recorded;
  if (name == "actor-first") return Roles::actor_first;
  throw InputError(given_as + ": '" + name + "' is neither 'recorded' nor 'actor-first'");
}

std::string roles_name(Roles roles) {
  return roles == Roles::actor_first ? "actor-first" : "recorded";
}

ActorCues actor_cues(const Interaction& interaction) {
  ActorCues cues;
  if (!is_sbu_pair(interaction)) return cues;
  cues.foot_lift_a = foot_lift(interaction.a), cues.foot_lift_b = foot_lift(interaction.b);
  cues.torso_advance_a = torso_advance(interaction.a, interaction.b);
  cues.torso_advance_b = torso_advance(interaction.b, interaction.a);
  return cues;
}

bool is_mutual_class(int label) {
  return label == kShakingHands || label == kHugging || label == kExchanging;
}

bool second_is_actor(const Interaction& interaction) {
  const ActorCues cues = actor_cues(interaction);  // all zero for another skeleton: no swap
  switch (interaction.label) {
    case kKicking:
      return cues.foot_lift_b > cues.foot_lift_a;
    case kPushing:
    case kPunching:
      return cues.torso_advance_b > cues.torso_advance_a;
    default:
      return false;  // shaking hands and exchanging: both reach, neither strikes
  }
}

bool put_actor_first(Interaction& interaction) {
  if (!second_is_actor(interaction)) return false;
  swap_people(interaction);
  return true;
}

}  // namespace reactgan

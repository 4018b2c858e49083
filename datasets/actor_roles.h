#pragma once
// Who acts in a recorded interaction. SBU's README says its first skeleton is the active one,
// but in 55 of its 119 strikes the kicker, pusher or puncher is the second: each pair
// recorded each strike twice, taking turns (docs/evaluation.md, "Who acts in SBU's
// strikes"). A model that learns from both takes learns to strike back almost half the
// time; put_actor_first gives every strike its actor as A.
#include <string>

#include "core/interaction.h"

namespace reactgan {

enum class Roles {
  recorded,     // A and B as the files have them
  actor_first,  // A is whoever acts (strikes); shaking hands and exchanging keep the files'
};

// What train and crossval use without --roles (the paper's mode: recorded).
inline constexpr Roles kTrainingRoles = Roles::actor_first;

// "recorded" or "actor-first"; else InputError naming `given_as` (the option or argument).
Roles roles_from_name(const std::string& name, const std::string& given_as = "--roles");
std::string roles_name(Roles roles);

// What tells the actor in a strike, in metres, Y up (SBU's joints).
struct ActorCues {
  float foot_lift_a = 0, foot_lift_b = 0;          // the highest a foot rises above its start
  float torso_advance_a = 0, torso_advance_b = 0;  // how far the torso goes toward the other
};
ActorCues actor_cues(const Interaction& interaction);

// True when the interaction's class has an actor and B is it: the higher foot in a kick,
// the torso that advances in a push or a punch. On SBU the actor so found takes turns with
// its set's other take in 47 of the 49 sets of two takes; the hands' reach agrees less.
bool second_is_actor(const Interaction& interaction);

// Shaking hands, hugging, exchanging: both people reach, neither strikes, so either one's
// motion answers the other's (train --both-ways).
bool is_mutual_class(int label);

// Swaps A and B (and their subjects) when B acts; true when it did.
bool put_actor_first(Interaction& interaction);

}  // namespace reactgan

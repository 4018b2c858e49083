#include "datasets/actor_roles.h"

#include <catch2/catch.hpp>

#include "core/error.h"
#include "datasets/synthetic.h"

using namespace reactgan;

namespace {
constexpr int kKicking = 3, kPushing = 4, kShakingHands = 5, kPunching = 8;

std::vector<Interaction> synthetic(std::vector<int> classes) {
  SynthOptions options;
  options.sequences_per_class = 1;
  options.classes = std::move(classes);
  return synthesise_dataset(options);
}

Interaction swapped(Interaction interaction) {
  swap_people(interaction);
  return interaction;
}
}  // namespace

TEST_CASE("the synthetic strikes' actor is A; swapped, put_actor_first swaps it back",
          "[datasets][roles]") {
  const std::vector<Interaction> strikes = synthetic({kKicking, kPushing, kPunching});
  REQUIRE(strikes.size() == 63);
  for (const Interaction& strike : strikes) {
    INFO(strike.set_name << " class " << strike.label);
    const ActorCues cues = actor_cues(strike);
    if (strike.label == kKicking) CHECK(cues.foot_lift_a > cues.foot_lift_b + 0.1f);
    CHECK_FALSE(second_is_actor(strike));
    Interaction turned = swapped(strike);
    REQUIRE(second_is_actor(turned));
    CHECK(put_actor_first(turned));
    CHECK(turned.a.positions == strike.a.positions);
    CHECK(turned.b.positions == strike.b.positions);
    CHECK(turned.subject_a == strike.subject_a);
    CHECK(turned.subject_b == strike.subject_b);
    CHECK_FALSE(put_actor_first(turned));  // already actor-first: left as it is
  }
}

TEST_CASE("handshakes, other skeletons and empty motions keep the recorded roles",
          "[datasets][roles]") {
  for (const Interaction& shake : synthetic({kShakingHands})) {
    Interaction turned = swapped(shake);
    CHECK_FALSE(put_actor_first(turned));  // both reach: neither is the actor
    CHECK(turned.a.positions == shake.b.positions);
  }
  Interaction odd;
  odd.label = kKicking;
  odd.a = Motion(10, 22, 30.0f), odd.b = Motion(10, 22, 30.0f);
  odd.b.at(5, 11).y() = 1.0f;
  CHECK_FALSE(second_is_actor(odd));  // not SBU's 15 joints: no foot to read
  Interaction empty;
  empty.label = kKicking;
  CHECK_FALSE(put_actor_first(empty));
}

TEST_CASE("the roles by name: recorded and actor-first", "[datasets][roles]") {
  CHECK(roles_from_name("recorded") == Roles::recorded);
  CHECK(roles_from_name("actor-first") == Roles::actor_first);
  CHECK(roles_name(Roles::actor_first) == "actor-first");
  CHECK_THROWS_AS(roles_from_name("actor"), InputError);
}

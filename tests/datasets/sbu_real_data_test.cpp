// On the real SBU copy (see sbu_main.cpp for where it is looked for).
#include <catch2/catch.hpp>
#include <map>
#include <set>

#include "core/normalisation.h"
#include "core/rest_pose_start.h"
#include "datasets/actor_roles.h"
#include "datasets/dataset_summary.h"
#include "datasets/folds.h"
#include "datasets/sbu_reader.h"
#include "tests/sbu_location.h"

using namespace reactgan;

namespace {
const DatasetScan& sbu() {
  static const DatasetScan scan = scan_sbu_dataset(sbu_test_dir(), 15.0f);
  return scan;
}
}  // namespace

TEST_CASE("all 261 SBU sequences load, 10 to 46 frames each", "[sbu]") {
  CHECK(sbu().bad_files.empty());
  REQUIRE(sbu().interactions.size() == 261);
  const DatasetSummary summary = summarise(sbu().interactions);
  CHECK(summary.total.min_frames == 10);
  CHECK(summary.total.max_frames == 46);
  CHECK(summary.per_set.size() == 21);
}

TEST_CASE("per-class counts match the copy's README", "[sbu]") {
  // Folder 01 holds approaching and departing (02 absent), 06 hugging is absent.
  const DatasetSummary summary = summarise(sbu().interactions);
  std::map<int, int> counts;
  for (const auto& [label, c] : summary.per_class) counts[label] = c.sequences;
  CHECK(counts == std::map<int, int>{{1, 85}, {3, 40}, {4, 41}, {5, 18}, {7, 39}, {8, 38}});
}

TEST_CASE("the official folds partition the 21 sets of the real data", "[sbu]") {
  std::set<std::string> sets;
  for (const Interaction& i : sbu().interactions) sets.insert(i.set_name);
  std::vector<std::string> official = all_official_sets();
  CHECK(sets == std::set<std::string>(official.begin(), official.end()));
  size_t covered = 0;
  for (int fold = 1; fold <= kOfficialFoldCount; ++fold)
    covered += split_by_official_fold(sbu().interactions, fold).test.size();
  CHECK(covered == sbu().interactions.size());
}

TEST_CASE("normalised SBU: A faces +Z at the origin, B mostly in front, round trip 1e-6", "[sbu]") {
  int in_front = 0;
  double worst = 0.0;
  for (Interaction interaction : sbu().interactions) {
    const Interaction world = interaction;
    const NormalisingTransform transform = normalise(interaction);
    REQUIRE(pelvis(interaction.a, 0).norm() < 1e-5f);
    REQUIRE(facing_direction(interaction.a, 0).z() == Approx(1.0f).margin(1e-5));
    if (pelvis(interaction.b, 0).z() > 0.0f) ++in_front;
    for (const auto* pair : {&world.a, &world.b}) {
      const Motion& original = *pair;
      const Motion back = invert_transform(transform, apply_transform(transform, original));
      for (size_t k = 0; k < back.positions.size(); ++k)
        worst = std::max(worst, double(std::abs(back.positions[k] - original.positions[k])));
    }
  }
  INFO("B in front of A in " << in_front << " of 261");
  CHECK(in_front > 0.9 * 261);
  CHECK(worst < 1e-6);
}

TEST_CASE("no recorded person starts in what reads as a rest pose (arms out to the sides)",
          "[sbu]") {
  // core/rest_pose_start.h replaces a T- or A-posed start with a natural standing pose: no
  // real start may be taken for one, not even a B that stands with its arms raised.
  int rest_poses = 0;
  for (const Interaction& interaction : sbu().interactions)
    for (const Motion* person : {&interaction.a, &interaction.b})
      rest_poses += looks_like_rest_pose(person->slice(0, 1));
  CHECK(rest_poses == 0);
}

TEST_CASE("SBU's strikes take turns: the actor is the second skeleton in 55 of 119", "[sbu]") {
  // Each pair recorded each strike twice, swapping who strikes: the actor put_actor_first
  // finds is a different skeleton in the two takes of 47 of the 49 sets with two takes of a
  // strike, so the README's "A is the active one" holds for only about six strikes in ten.
  std::map<std::pair<std::string, int>, std::vector<bool>> takes;  // (set, class) -> B acts
  int strikes = 0, second = 0;
  for (const Interaction& i : sbu().interactions) {
    if (i.label != 3 && i.label != 4 && i.label != 8) continue;
    ++strikes;
    const bool b_acts = second_is_actor(i);
    second += b_acts;
    takes[{i.set_name, i.label}].push_back(b_acts);
  }
  CHECK(strikes == 119);
  CHECK(second == 55);
  int pairs = 0, turns = 0;
  for (const auto& [key, acts] : takes)
    if (acts.size() == 2) ++pairs, turns += acts[0] != acts[1];
  CHECK(pairs == 49);
  CHECK(turns == 47);
}

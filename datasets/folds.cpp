#include "datasets/folds.h"

#include <map>
#include <set>
#include <stdexcept>

#include "core/error.h"

namespace reactgan {

const std::vector<std::string>& official_fold_sets(int fold) {
  static const std::vector<std::vector<std::string>> folds = {
      {"s01s02", "s03s04", "s05s02", "s06s04"},           {"s02s03", "s02s07", "s03s05", "s05s03"},
      {"s01s03", "s01s07", "s07s01", "s07s03"},           {"s02s01", "s02s06", "s03s02", "s03s06"},
      {"s04s02", "s04s03", "s04s06", "s06s02", "s06s03"},
  };
  if (fold < 1 || fold > kOfficialFoldCount)
    throw InputError("--fold " + std::to_string(fold) + ": no such fold; SBU has folds 1-5");
  return folds[fold - 1];
}

int official_fold_of_set(const std::string& set_name) {
  for (int fold = 1; fold <= kOfficialFoldCount; ++fold)
    for (const std::string& name : official_fold_sets(fold))
      if (name == set_name) return fold;
  return 0;
}

std::vector<std::string> all_official_sets() {
  std::vector<std::string> sets;
  for (int fold = 1; fold <= kOfficialFoldCount; ++fold)
    for (const std::string& name : official_fold_sets(fold)) sets.push_back(name);
  return sets;
}

Split split_by_official_fold(const std::vector<Interaction>& interactions, int fold) {
  official_fold_sets(fold);  // validates the fold number
  Split split;
  for (int i = 0; i < static_cast<int>(interactions.size()); ++i)
    (official_fold_of_set(interactions[i].set_name) == fold ? split.test : split.train)
        .push_back(i);
  return split;
}

Split split_leave_subject_out(const std::vector<Interaction>& interactions, int subject) {
  Split split;
  for (int i = 0; i < static_cast<int>(interactions.size()); ++i) {
    const bool held_out =
        interactions[i].subject_a == subject || interactions[i].subject_b == subject;
    (held_out ? split.test : split.train).push_back(i);
  }
  if (split.test.empty())
    throw InputError("--loso " + std::to_string(subject) +
                     ": the data has no sequence with this subject in it");
  return split;
}

std::vector<int> subjects_of(const std::vector<Interaction>& interactions) {
  std::set<int> subjects;
  for (const Interaction& interaction : interactions) {
    if (interaction.subject_a > 0) subjects.insert(interaction.subject_a);
    if (interaction.subject_b > 0) subjects.insert(interaction.subject_b);
  }
  return {subjects.begin(), subjects.end()};
}

}  // namespace reactgan

namespace reactgan {

Split carve_validation(const std::vector<Interaction>& interactions, const std::vector<int>& train,
                       int every) {
  Split split;
  std::map<int, int> seen_per_class;
  for (int index : train) {
    const int seen = seen_per_class[interactions[index].label]++;
    (every > 0 && seen % every == every / 2 ? split.test : split.train).push_back(index);
  }
  return split;
}

}  // namespace reactgan

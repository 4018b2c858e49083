#pragma once
// Train/test splits: SBU's official five folds (by set) and leave-one-subject-out.
#include <string>
#include <vector>

#include "core/interaction.h"

namespace reactgan {

inline constexpr int kOfficialFoldCount = 5;

// The sets of official fold k (1-based), as listed in the SBU README.
const std::vector<std::string>& official_fold_sets(int fold);
// The fold (1..5) a set belongs to, or 0 when it is in none.
int official_fold_of_set(const std::string& set_name);
// All 21 sets in fold order.
std::vector<std::string> all_official_sets();

struct Split {
  std::vector<int> train;  // indices into the interactions given
  std::vector<int> test;
};

// Fold k held out; throws InputError for k outside 1..5 (and for a subject in no sequence).
Split split_by_official_fold(const std::vector<Interaction>& interactions, int fold);
// Every set with the subject in it (as A or B) held out.
Split split_leave_subject_out(const std::vector<Interaction>& interactions, int subject);
// Subjects that appear in the interactions, sorted.
std::vector<int> subjects_of(const std::vector<Interaction>& interactions);

}  // namespace reactgan

namespace reactgan {

// A validation split carved from training indices, for choosing checkpoints without
// touching the held-out fold: every `every`-th training sequence of each class (in set
// order), so each class is represented. Returns {train, validation} in Split's fields
// {train, test}.
Split carve_validation(const std::vector<Interaction>& interactions, const std::vector<int>& train,
                       int every);

}  // namespace reactgan

#include "datasets/folds.h"

#include <catch2/catch.hpp>
#include <set>

#include "core/error.h"
#include "datasets/synthetic.h"

using namespace reactgan;

TEST_CASE("the official folds partition SBU's 21 sets", "[datasets][folds]") {
  std::set<std::string> seen;
  size_t total = 0;
  for (int fold = 1; fold <= kOfficialFoldCount; ++fold) {
    for (const std::string& set : official_fold_sets(fold)) {
      CHECK(official_fold_of_set(set) == fold);
      seen.insert(set);
      ++total;
    }
  }
  CHECK(total == 21);
  CHECK(seen.size() == 21);
  CHECK(official_fold_sets(1) == std::vector<std::string>{"s01s02", "s03s04", "s05s02", "s06s04"});
  CHECK(official_fold_sets(5).size() == 5);
  CHECK(official_fold_of_set("s09s01") == 0);
  CHECK_THROWS_AS(official_fold_sets(6), InputError);  // --fold 6: the user's to fix
}

TEST_CASE("fold and leave-one-subject-out splits", "[datasets][folds]") {
  SynthOptions options;
  options.sequences_per_class = 1;
  options.classes = {3, 5};
  const std::vector<Interaction> data = synthesise_dataset(options);
  REQUIRE(data.size() == 42);

  const Split fold1 = split_by_official_fold(data, 1);
  CHECK(fold1.test.size() == 8);  // 4 sets x 2 classes
  CHECK(fold1.train.size() == 34);
  for (int i : fold1.test) CHECK(official_fold_of_set(data[i].set_name) == 1);
  for (int i : fold1.train) CHECK(official_fold_of_set(data[i].set_name) != 1);

  CHECK(subjects_of(data) == std::vector<int>{1, 2, 3, 4, 5, 6, 7});
  const Split loso = split_leave_subject_out(data, 7);
  CHECK(loso.test.size() == 8);  // s01s07 s02s07 s07s01 s07s03
  for (int i : loso.train) CHECK((data[i].subject_a != 7 && data[i].subject_b != 7));
  CHECK(loso.test.size() + loso.train.size() == data.size());
  CHECK_THROWS_AS(split_leave_subject_out(data, 9), InputError);
}

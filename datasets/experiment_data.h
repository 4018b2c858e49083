#pragma once
// The data of a training or evaluation run: the source, the classes, the held-out fold (or
// subject), a validation split carved from the training sets, all normalised.
#include <string>
#include <vector>

#include "core/interaction.h"
#include "datasets/data_source.h"
#include "datasets/sbu_reader.h"

namespace reactgan {

struct SplitOptions {
  int fold = 1;                      // official fold held out (1-5); 0: none (every clip trains)
  int subject = 0;                   // > 0: leave this subject out instead
  std::vector<std::string> classes;  // empty: the paper's six, as far as the data holds them
  int validation_every = 6;
};

struct ExperimentData {
  std::vector<Interaction> train, validation, test;  // normalised
  std::vector<int> class_ids;
  std::string description;
  std::vector<BadFile> skipped;  // files of the source that could not be read
  // train + validation: what the classifier and the nearest-neighbour baseline learn from.
  std::vector<Interaction> all_training() const;
};

// The bad files it skipped are in `skipped`. Throws InputError when a split is empty.
ExperimentData prepare_experiment(const DataSource& source, const SplitOptions& split);
std::vector<int> parse_class_list(const std::vector<std::string>& names);

}  // namespace reactgan

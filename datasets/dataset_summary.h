#pragma once
// Counts of a dataset: sequences and frames per class and per set.
#include <map>
#include <string>
#include <vector>

#include "core/interaction.h"

namespace reactgan {

struct SequenceCounts {
  int sequences = 0;
  long frames = 0;
  int min_frames = 0;
  int max_frames = 0;
  void add(int frame_count);
};

struct DatasetSummary {
  std::map<int, SequenceCounts> per_class;        // by class id
  std::map<std::string, SequenceCounts> per_set;  // by set name
  SequenceCounts total;
};

DatasetSummary summarise(const std::vector<Interaction>& interactions);

}  // namespace reactgan

#include "datasets/dataset_summary.h"

#include <algorithm>

namespace reactgan {

void SequenceCounts::add(int frame_count) {
  min_frames = sequences == 0 ? frame_count : std::min(min_frames, frame_count);
  max_frames = std::max(max_frames, frame_count);
  ++sequences;
  frames += frame_count;
}

DatasetSummary summarise(const std::vector<Interaction>& interactions) {
  DatasetSummary summary;
  for (const Interaction& interaction : interactions) {
    summary.per_class[interaction.label].add(interaction.a.frames);
    summary.per_set[interaction.set_name.empty() ? "(none)" : interaction.set_name].add(
        interaction.a.frames);
    summary.total.add(interaction.a.frames);
  }
  return summary;
}

}  // namespace reactgan

#pragma once
// Small normalised synthetic datasets for the model tests.
#include <string>
#include <utility>
#include <vector>

#include "core/normalisation.h"
#include "datasets/synthetic.h"

namespace reactgan::testing {

// per_class sequences of each class in each set, at most 30 frames, normalised.
inline std::vector<Interaction> synthetic(int per_class, std::vector<int> classes,
                                          std::vector<std::string> sets) {
  SynthOptions options;
  options.sequences_per_class = per_class;
  options.classes = std::move(classes);
  options.sets = std::move(sets);
  options.max_frames = 30;
  std::vector<Interaction> out = synthesise_dataset(options);
  for (Interaction& interaction : out) normalise(interaction);
  return out;
}

}  // namespace reactgan::testing

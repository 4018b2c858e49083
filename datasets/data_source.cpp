#include "datasets/data_source.h"

#include "datasets/synthetic.h"

namespace reactgan {

std::string DataSource::describe() const {
  const std::string what = !data_dir.empty()
                               ? data_dir
                               : "synthetic default (seed " + std::to_string(seed) + ", " +
                                     std::to_string(per_class) + " per set and class)";
  return roles == Roles::actor_first ? what + ", each strike's actor as A" : what;
}

DatasetScan load_data_source(const DataSource& source) {
  if (!source.data_dir.empty()) return scan_sbu_dataset(source.data_dir, source.fps);
  SynthOptions options;
  options.seed = source.seed;
  options.sequences_per_class = source.per_class;
  options.fps = source.fps;
  DatasetScan scan;
  scan.root = source.describe();
  scan.interactions = synthesise_dataset(options);
  return scan;
}

}  // namespace reactgan

#pragma once
// Where a command's interactions come from: an SBU-layout folder given with --data, or,
// without it, the embedded synthetic default (generated in memory from --seed).
#include <cstdint>
#include <string>

#include "datasets/actor_roles.h"
#include "datasets/sbu_reader.h"

namespace reactgan {

struct DataSource {
  std::string data_dir;  // empty: synthetic default
  uint64_t seed = 1;
  int per_class = 2;
  float fps = 15.0f;
  Roles roles = Roles::recorded;  // actor_first: each strike's actor made A (actor_roles.h)
  std::string describe() const;
};

DatasetScan load_data_source(const DataSource& source);

}  // namespace reactgan

#pragma once
// Prints a dataset scan as readable tables: per class, per set, and the bad files.
#include <cstdio>

#include "datasets/sbu_reader.h"

namespace reactgan::cli {

void print_dataset_summary(const DatasetScan& scan, bool per_set, std::FILE* out);

}  // namespace reactgan::cli

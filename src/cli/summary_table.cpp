#include "src/cli/summary_table.h"

#include "datasets/dataset_summary.h"
#include "datasets/folds.h"
#include "datasets/sbu_format.h"

namespace reactgan::cli {

namespace {
void print_row(std::FILE* out, const std::string& name, const SequenceCounts& counts) {
  std::fprintf(out, "  %-18s %9d %8ld %6d %6d\n", name.c_str(), counts.sequences, counts.frames,
               counts.min_frames, counts.max_frames);
}
void print_header(std::FILE* out, const char* first) {
  std::fprintf(out, "  %-18s %9s %8s %6s %6s\n", first, "sequences", "frames", "min", "max");
}
}  // namespace

void print_dataset_summary(const DatasetScan& scan, bool per_set, std::FILE* out) {
  const DatasetSummary summary = summarise(scan.interactions);
  std::fprintf(out, "dataset: %s\n", scan.root.c_str());
  print_header(out, "class");
  for (const auto& [label, counts] : summary.per_class) {
    char id[8];
    std::snprintf(id, sizeof id, "%02d ", label);
    print_row(out, id + sbu_format::class_name(label), counts);
  }
  print_row(out, "all", summary.total);
  if (per_set) {
    print_header(out, "set (fold)");
    for (const auto& [set, counts] : summary.per_set) {
      const int fold = official_fold_of_set(set);
      print_row(out, set + (fold ? " (" + std::to_string(fold) + ")" : " (-)"), counts);
    }
  }
  if (scan.bad_files.empty()) {
    std::fprintf(out, "bad files: none\n");
  } else {
    std::fprintf(out, "bad files: %zu (skipped)\n", scan.bad_files.size());
    for (const BadFile& bad : scan.bad_files) std::fprintf(out, "  %s\n", bad.reason.c_str());
  }
}

}  // namespace reactgan::cli

#pragma once
// Cross-validation's report: each held-out unit's (fold's or subject's) evaluation report,
// their mean and standard deviation over units, as JSON others can script against and a
// markdown table. Works on eval's JSON reports (EvaluationReport::to_json), so a unit
// finished in an earlier, interrupted run counts as it was. No LibTorch here.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace reactgan {

struct CrossvalUnit {
  int unit = 0;         // fold 1-5, or subject 1-7
  nlohmann::json eval;  // {"<class>": {...}, "mean": {...}} as eval --report writes it
};

// {"split": split, "folds": [{"fold": k, "mean": {...}, "classes": {...}}, ...],
//  "mean": {...}, "std": {...}}; mean and std over units of each unit's mean scores
// (afd, afd_nn, afd_still, mpjpe_cm, accuracy, accuracy_prototype), std the sample one
// (0 for a single unit).
nlohmann::json crossval_report(const std::string& split, const std::vector<CrossvalUnit>& units);

// The report as markdown: one row per unit, then mean and std; then AFD per class and unit.
std::string crossval_markdown(const nlohmann::json& report);

// An earlier run's eval.json, checked by building the report from it alone: what the report
// reads is there, with the types it reads. A string for afd, a million nested arrays or a
// truncated file is an InputError naming the file (and saying to delete it to redo the
// unit), never an internal error.
nlohmann::json read_unit_report(const std::string& path);

}  // namespace reactgan

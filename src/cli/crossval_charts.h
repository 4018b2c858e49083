#pragma once
// The crossval report drawn: OUT/afd_per_fold.png (each held-out unit's mean AFD beside
// the nearest-neighbour and "still" baselines), OUT/afd_per_class.png (the same per class,
// averaged over units) and OUT/training_curves.png (validation AFD per epoch of each unit,
// from UNIT/training_log.csv).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "exporters/plot.h"

namespace reactgan::cli {

Chart afd_per_fold_chart(const nlohmann::json& report);
Chart afd_per_class_chart(const nlohmann::json& report);
// unit_dirs[i]: the folder of report["folds"][i], holding its training_log.csv.
Chart training_curves_chart(const nlohmann::json& report,
                            const std::vector<std::string>& unit_dirs);

// Writes the three PNGs into out_dir; returns their paths.
std::vector<std::string> write_crossval_charts(const nlohmann::json& report,
                                               const std::vector<std::string>& unit_dirs,
                                               const std::string& out_dir);

}  // namespace reactgan::cli

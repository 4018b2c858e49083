#include "src/cli/crossval_charts.h"

#include <filesystem>
#include <map>

#include "model/train/training_log.h"

namespace reactgan::cli {

namespace {

const char* kScores[] = {"afd", "afd_nn", "afd_still"};
const char* kScoreNames[] = {"generated", "nearest neighbour", "still"};

std::string unit_name(const nlohmann::json& report) {
  return report.value("split", "folds") == "loso" ? "subject" : "fold";
}

// Generated, nearest neighbour and still: one series each.
std::vector<Series> score_series() {
  std::vector<Series> series;
  for (int s = 0; s < 3; ++s)
    series.push_back({kScoreNames[s], series_color(s == 0 ? 1 : s == 1 ? 0 : 7), {}});
  return series;
}

}  // namespace

Chart afd_per_fold_chart(const nlohmann::json& report) {
  Chart chart;
  const std::string unit = unit_name(report);
  chart.title = "AFD per held-out " + unit + " (lower is better)";
  chart.x_label = "held-out " + unit;
  chart.y_label = "AFD (m^2)";
  chart.series = score_series();
  for (const nlohmann::json& fold : report.at("folds")) {
    chart.groups.push_back(std::to_string(fold.at("fold").get<int>()));
    for (int s = 0; s < 3; ++s) chart.series[s].values.push_back(fold.at("mean").at(kScores[s]));
  }
  chart.groups.push_back("mean");
  for (int s = 0; s < 3; ++s) chart.series[s].values.push_back(report.at("mean").at(kScores[s]));
  return chart;
}

Chart afd_per_class_chart(const nlohmann::json& report) {
  Chart chart;
  chart.title = "AFD per class, mean over held-out " + unit_name(report) + "s";
  chart.x_label = "class";
  chart.y_label = "AFD (m^2)";
  chart.series = score_series();
  std::map<std::string, std::array<std::vector<double>, 3>> per_class;
  for (const nlohmann::json& fold : report.at("folds"))
    for (const auto& [name, scores] : fold.at("classes").items())
      for (int s = 0; s < 3; ++s)
        if (scores.contains(kScores[s])) per_class[name][s].push_back(scores.at(kScores[s]));
  for (const auto& [name, scores] : per_class) {
    chart.groups.push_back(name);
    for (int s = 0; s < 3; ++s) {
      double sum = 0;
      for (double value : scores[s]) sum += value;
      chart.series[s].values.push_back(scores[s].empty() ? NAN : sum / scores[s].size());
    }
  }
  return chart;
}

Chart training_curves_chart(const nlohmann::json& report,
                            const std::vector<std::string>& unit_dirs) {
  Chart chart;
  const std::string unit = unit_name(report);
  chart.title = "validation AFD while training, per held-out " + unit;
  chart.x_label = "epoch";
  chart.y_label = "validation AFD (m^2)";
  const nlohmann::json& folds = report.at("folds");
  for (size_t i = 0; i < folds.size() && i < unit_dirs.size(); ++i) {
    Series series{unit + " " + std::to_string(folds[i].at("fold").get<int>()),
                  series_color(static_cast<int>(i)),
                  {}};
    for (const LoggedEpoch& epoch : read_training_log(unit_dirs[i]))
      series.values.push_back(epoch.validation_afd);
    chart.series.push_back(std::move(series));
  }
  return chart;
}

std::vector<std::string> write_crossval_charts(const nlohmann::json& report,
                                               const std::vector<std::string>& unit_dirs,
                                               const std::string& out_dir) {
  const std::filesystem::path out(out_dir);
  const std::vector<std::pair<std::string, Image>> charts = {
      {"afd_per_fold.png", bar_chart(afd_per_fold_chart(report))},
      {"afd_per_class.png", bar_chart(afd_per_class_chart(report))},
      {"training_curves.png", line_chart(training_curves_chart(report, unit_dirs))},
  };
  std::vector<std::string> paths;
  for (const auto& [name, image] : charts) {
    paths.push_back((out / name).string());
    write_png(paths.back(), image);
  }
  return paths;
}

}  // namespace reactgan::cli

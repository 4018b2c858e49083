#include "model/train/crossval_report.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <set>

namespace reactgan {

namespace {

const std::vector<std::string>& scored_fields() {
  static const std::vector<std::string> fields = {"afd",      "afd_nn",   "afd_still",
                                                  "mpjpe_cm", "accuracy", "accuracy_prototype"};
  return fields;
}

double mean_of(const std::vector<double>& values) {
  double sum = 0;
  for (double v : values) sum += v;
  return values.empty() ? 0 : sum / values.size();
}

double sample_std(const std::vector<double>& values) {
  if (values.size() < 2) return 0;
  const double mean = mean_of(values);
  double sum = 0;
  for (double v : values) sum += (v - mean) * (v - mean);
  return std::sqrt(sum / (values.size() - 1));
}

}  // namespace

nlohmann::json crossval_report(const std::string& split, const std::vector<CrossvalUnit>& units) {
  nlohmann::json report = {{"split", split}, {"folds", nlohmann::json::array()}};
  std::map<std::string, std::vector<double>> per_field;
  for (const CrossvalUnit& unit : units) {
    nlohmann::json classes = nlohmann::json::object();
    for (const auto& [name, scores] : unit.eval.items())
      if (name != "mean") classes[name] = scores;
    const nlohmann::json& mean = unit.eval.at("mean");
    report["folds"].push_back({{"fold", unit.unit}, {"mean", mean}, {"classes", classes}});
    for (const std::string& field : scored_fields())
      per_field[field].push_back(mean.at(field).get<double>());
  }
  for (const std::string& field : scored_fields()) {
    report["mean"][field] = mean_of(per_field[field]);
    report["std"][field] = sample_std(per_field[field]);
  }
  return report;
}

std::string crossval_markdown(const nlohmann::json& report) {
  std::string out;
  char line[512];
  const std::string unit = report.at("split") == "loso" ? "subject" : "fold";
  std::snprintf(line, sizeof line,
                "| held-out %s | sequences | AFD | AFD \"still\" | AFD nearest neighbour | "
                "MPJPE (cm) | accuracy | prototype |\n|---|---|---|---|---|---|---|---|\n",
                unit.c_str());
  out += line;
  for (const nlohmann::json& fold : report.at("folds")) {
    const nlohmann::json& m = fold.at("mean");
    std::snprintf(line, sizeof line, "| %d | %d | %.4f | %.4f | %.4f | %.2f | %.3f | %.3f |\n",
                  fold.at("fold").get<int>(), m.value("sequences", 0), m.at("afd").get<double>(),
                  m.at("afd_still").get<double>(), m.at("afd_nn").get<double>(),
                  m.at("mpjpe_cm").get<double>(), m.at("accuracy").get<double>(),
                  m.at("accuracy_prototype").get<double>());
    out += line;
  }
  const nlohmann::json &mean = report.at("mean"), &std = report.at("std");
  auto pm = [&](const char* field, const char* format) {
    char cell[64];
    std::snprintf(cell, sizeof cell, format, mean.at(field).get<double>(),
                  std.at(field).get<double>());
    return std::string(cell);
  };
  out += "| **mean +- std** | | " + pm("afd", "%.4f +- %.4f") + " | " +
         pm("afd_still", "%.4f +- %.4f") + " | " + pm("afd_nn", "%.4f +- %.4f") + " | " +
         pm("mpjpe_cm", "%.2f +- %.2f") + " | " + pm("accuracy", "%.3f +- %.3f") + " | " +
         pm("accuracy_prototype", "%.3f +- %.3f") + " |\n";
  // AFD per class and unit.
  std::set<std::string> classes;
  for (const nlohmann::json& fold : report.at("folds"))
    for (const auto& [name, scores] : fold.at("classes").items()) classes.insert(name);
  out += "\n| AFD by class |";
  std::string rule = "|---|";
  for (const nlohmann::json& fold : report.at("folds")) {
    out += " " + unit + " " + std::to_string(fold.at("fold").get<int>()) + " |";
    rule += "---|";
  }
  out += "\n" + rule + "\n";
  for (const std::string& name : classes) {
    out += "| " + name + " |";
    for (const nlohmann::json& fold : report.at("folds")) {
      const nlohmann::json& scores = fold.at("classes");
      if (scores.contains(name)) {
        std::snprintf(line, sizeof line, " %.4f |", scores.at(name).at("afd").get<double>());
        out += line;
      } else {
        out += " - |";
      }
    }
    out += "\n";
  }
  return out;
}

}  // namespace reactgan

#include "model/train/crossval_report.h"

#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <map>
#include <optional>
#include <set>

#include "core/error.h"
#include "core/json_depth.h"
#include "core/regular_file.h"

namespace reactgan {

namespace {

const std::vector<std::string>& scored_fields() {
  static const std::vector<std::string> fields = {"afd",      "afd_nn",   "afd_still",
                                                  "mpjpe_cm", "accuracy", "accuracy_prototype"};
  return fields;
}

// The per-class entries of a unit's eval.json: every key but the mean over classes and a
// sampler's scores ("sampling").
bool is_class(const std::string& key) { return key != "mean" && key != "sampling"; }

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

// A number at a path of keys in an eval report's class entry, or nothing (an older report,
// a class without an approach, a model without attention).
std::optional<double> number_at(const nlohmann::json& scores,
                                const std::vector<const char*>& keys) {
  const nlohmann::json* at = &scores;
  for (const char* key : keys) {
    if (!at->is_object() || !at->contains(key)) return std::nullopt;
    at = &(*at)[key];
  }
  if (!at->is_number()) return std::nullopt;
  return at->get<double>();
}

// What B does per class, averaged over the units that have the class: the reaction's size,
// speed and timing against the recording, the network's own closest approach, attention.
nlohmann::json reaction_per_class(const std::vector<CrossvalUnit>& units) {
  // A vector, not an initializer_list: a list's array would die with the braces that made
  // it, leaving the table pointing at a stack that is gone (ASan, fuzz_crossval_json).
  using Path = std::vector<const char*>;
  const std::vector<std::pair<std::string, Path>> fields = {
      {"afd", {"afd"}},
      {"afd_still", {"afd_still"}},
      {"movement_ratio", {"reaction", "movement_ratio"}},
      {"speed_ratio", {"reaction", "speed_ratio"}},
      {"onset_error_frames", {"reaction", "onset_error_frames"}},
      {"attention_alignment", {"reaction", "attention_alignment"}},
      {"still_a_movement_ratio", {"reaction", "still_a_movement_ratio"}},
      {"closest_approach_cm", {"generated", "closest_approach_cm"}},
      {"closest_approach_recorded_cm", {"recorded", "closest_approach_cm"}},
      {"samples_afd", {"reaction", "samples", "afd_per_sample"}},
      {"samples_movement_ratio", {"reaction", "samples", "movement_ratio"}},
      {"samples_speed_ratio", {"reaction", "samples", "speed_ratio"}},
      {"samples_onset_error_frames", {"reaction", "samples", "onset_error_frames"}}};
  std::map<std::string, std::map<std::string, std::vector<double>>> values;
  for (const CrossvalUnit& unit : units)
    for (const auto& [name, scores] : unit.eval.items()) {
      if (!is_class(name)) continue;
      for (const auto& [field, path] : fields)
        if (const std::optional<double> value = number_at(scores, path))
          values[name][field].push_back(*value);
    }
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [name, by_field] : values)
    for (const auto& [field, list] : by_field) out[name][field] = mean_of(list);
  return out;
}

// A sampler's scores (K reactions per A) averaged over the units, when every unit has them.
std::optional<nlohmann::json> sampling_over(const std::vector<CrossvalUnit>& units) {
  std::map<std::string, std::vector<double>> values;
  for (const CrossvalUnit& unit : units)
    for (const char* field : {"afd_mean", "afd_best_of_k", "apd", "samples"}) {
      const std::optional<double> value = number_at(unit.eval, {"sampling", field});
      if (!value) return std::nullopt;
      values[field].push_back(*value);
    }
  if (units.empty()) return std::nullopt;
  // The samples' movement and speed, where every unit's eval measured them (since
  // 2026-12-20).
  for (const char* field : {"movement_ratio", "speed_ratio"})
    for (const CrossvalUnit& unit : units)
      if (const std::optional<double> value = number_at(unit.eval, {"sampling", field}))
        values[field].push_back(*value);
  nlohmann::json out;
  for (const auto& [field, list] : values)
    if (list.size() == units.size()) out[field] = mean_of(list);
  return out;
}

}  // namespace

nlohmann::json crossval_report(const std::string& split, const std::vector<CrossvalUnit>& units) {
  nlohmann::json report = {{"split", split}, {"folds", nlohmann::json::array()}};
  std::map<std::string, std::vector<double>> per_field;
  for (const CrossvalUnit& unit : units) {
    nlohmann::json classes = nlohmann::json::object();
    for (const auto& [name, scores] : unit.eval.items())
      if (is_class(name)) classes[name] = scores;
    const nlohmann::json& mean = unit.eval.at("mean");
    report["folds"].push_back({{"fold", unit.unit}, {"mean", mean}, {"classes", classes}});
    for (const std::string& field : scored_fields())
      per_field[field].push_back(mean.at(field).get<double>());
  }
  for (const std::string& field : scored_fields()) {
    report["mean"][field] = mean_of(per_field[field]);
    report["std"][field] = sample_std(per_field[field]);
  }
  report["classes"] = reaction_per_class(units);
  if (const std::optional<nlohmann::json> sampling = sampling_over(units))
    report["sampling"] = *sampling;
  return report;
}

namespace {

// What B does per class, over the units: beside AFD and "still", how far and how fast B
// moves against the recording, its onset error, the network's own closest approach (no
// contact solver) against the recording's, the attention's alignment with time, and how far
// What a sampler's samples do per class, over the units (when the units measured them):
// each sample against the recording, as the table above measures the typical reaction.
template <typename Cell>
std::string samples_markdown(const nlohmann::json& report, const Cell& cell) {
  std::string out;
  for (const auto& [name, scores] : report.at("classes").items())
    if (scores.contains("samples_afd"))
      out += "| " + name + " | " + cell(scores, "samples_afd", "%.4f") + " | " +
             cell(scores, "afd_still", "%.4f") + " | " +
             cell(scores, "samples_movement_ratio", "%.2f") + " | " +
             cell(scores, "samples_speed_ratio", "%.2f") + " | " +
             cell(scores, "samples_onset_error_frames", "%.1f") + " |\n";
  if (out.empty()) return out;
  return "\n| what each sample does, mean over units | AFD per sample | AFD \"still\" | movement / "
         "recorded | peak speed / recorded | onset error (frames) |\n|---|---|---|---|---|---|\n" +
         out;
}

// B moves for an A that stands still against how far it moves with A.
std::string reaction_markdown(const nlohmann::json& report) {
  if (!report.contains("classes") || report.at("classes").empty()) return "";
  std::string out =
      "\n| what B does, mean over units | AFD | AFD \"still\" | movement / recorded | peak "
      "speed / recorded | onset error (frames) | closest approach, generated / recorded (cm) "
      "| attention alignment | movement for a still A / with A |\n"
      "|---|---|---|---|---|---|---|---|---|\n";
  auto cell = [](const nlohmann::json& scores, const char* field, const char* format) {
    if (!scores.contains(field)) return std::string("-");
    char text[32];
    std::snprintf(text, sizeof text, format, scores.at(field).get<double>());
    return std::string(text);
  };
  for (const auto& [name, scores] : report.at("classes").items()) {
    std::string approach = "-";
    if (scores.contains("closest_approach_cm"))
      approach = cell(scores, "closest_approach_cm", "%.1f") + " / " +
                 cell(scores, "closest_approach_recorded_cm", "%.1f");
    out += "| " + name + " | " + cell(scores, "afd", "%.4f") + " | " +
           cell(scores, "afd_still", "%.4f") + " | " + cell(scores, "movement_ratio", "%.2f") +
           " | " + cell(scores, "speed_ratio", "%.2f") + " | " +
           cell(scores, "onset_error_frames", "%.1f") + " | " + approach + " | " +
           cell(scores, "attention_alignment", "%.2f") + " | " +
           cell(scores, "still_a_movement_ratio", "%.2f") + " |\n";
  }
  return out + samples_markdown(report, cell);
}

}  // namespace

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
  out += reaction_markdown(report);
  if (report.contains("sampling")) {
    const nlohmann::json& s = report.at("sampling");
    std::snprintf(line, sizeof line,
                  "\nThe sampler, %.0f reactions per A, mean over units: AFD per sample %.4f, the "
                  "best of the %.0f %.4f, APD (AFD between two samples of one A) %.4f.\n",
                  s.at("samples").get<double>(), s.at("afd_mean").get<double>(),
                  s.at("samples").get<double>(), s.at("afd_best_of_k").get<double>(),
                  s.at("apd").get<double>());
    out += line;
    if (s.contains("movement_ratio") && s.contains("speed_ratio")) {
      std::snprintf(line, sizeof line,
                    "Its samples move %.2f of the recording's, at %.2f of its peak speed.\n",
                    s.at("movement_ratio").get<double>(), s.at("speed_ratio").get<double>());
      out += line;
    }
  }
  return out;
}

}  // namespace reactgan

namespace reactgan {

nlohmann::json read_unit_report(const std::string& path) {
  const std::string redo = "; delete it to redo that unit";
  require_regular_file(path);
  std::string text;
  try {
    text = read_json_text(path, 16).value_or("");
  } catch (const InputError& error) {
    throw InputError(error.what() + redo);
  }
  const nlohmann::json json = nlohmann::json::parse(text, nullptr, false);
  if (json.is_discarded() || !json.is_object() || !json.contains("mean"))
    throw InputError(path + ": not an evaluation report" + redo);
  try {
    crossval_markdown(crossval_report("folds", {CrossvalUnit{1, json}}));
  } catch (const nlohmann::json::exception& error) {
    throw InputError(path + ": not an evaluation report reactgan wrote (" +
                     printable(error.what(), 120) + ")" + redo);
  }
  return json;
}

}  // namespace reactgan

#include "model/train/training_log.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"

namespace reactgan {

namespace {

constexpr const char* kHeader =
    "epoch,generator_loss,discriminator_loss,l1,bone,continuity,validation_afd,has_validation,"
    "seconds";

std::string log_path(const std::string& model_dir) {
  return (std::filesystem::path(model_dir) / kTrainingLogFile).string();
}

// The header's or a row's comma-separated fields.
std::vector<std::string> fields_of(const std::string& row) {
  std::vector<std::string> fields;
  std::stringstream in(row);
  for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
  return fields;
}

constexpr size_t kFixedColumns = 9;  // the columns of kHeader; the named terms follow

}  // namespace

TrainingLog::TrainingLog(const std::string& model_dir, int resumed_epoch)
    : path_(log_path(model_dir)) {
  if (resumed_epoch <= 0) return;
  std::ifstream in(path_);
  std::string row;
  std::getline(in, row);  // the header
  while (std::getline(in, row))
    if (std::atoi(row.c_str()) >= 1 && std::atoi(row.c_str()) <= resumed_epoch)
      rows_.push_back(row);
}

void TrainingLog::add(const EpochReport& report) {
  char row[256];
  std::snprintf(row, sizeof row, "%d,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%d,%.3f", report.epoch,
                report.generator_loss, report.discriminator_loss, report.l1, report.bone,
                report.continuity, report.validation_afd, report.has_validation ? 1 : 0,
                report.seconds);
  std::string header = kHeader, line = row;
  for (const auto& [name, value] : report.terms) {
    std::snprintf(row, sizeof row, ",%.6g", value);
    header += "," + name;
    line += row;
  }
  rows_.push_back(line);
  std::string text = header + "\n";
  for (const std::string& each : rows_) text += each + "\n";
  write_file_atomically(path_, text);
}

std::vector<LoggedEpoch> read_training_log(const std::string& model_dir) {
  const std::string path = log_path(model_dir);
  std::ifstream in(path);
  std::vector<LoggedEpoch> epochs;
  std::string row;
  if (!std::getline(in, row)) return epochs;
  const std::vector<std::string> header = fields_of(row);
  for (long line = 2; std::getline(in, row); ++line) {
    LoggedEpoch e;
    int has_validation = 1;
    if (std::sscanf(row.c_str(), "%d,%lf,%lf,%lf,%lf,%lf,%lf,%d,%lf", &e.epoch, &e.generator_loss,
                    &e.discriminator_loss, &e.l1, &e.bone, &e.continuity, &e.validation_afd,
                    &has_validation, &e.seconds) != 9)
      throw InputError(at_place(path, line, "expected " + std::string(kHeader)));
    e.has_validation = has_validation != 0;
    const std::vector<std::string> fields = fields_of(row);
    for (size_t i = kFixedColumns; i < header.size() && i < fields.size(); ++i) {
      char* end = nullptr;
      const double value = std::strtod(fields[i].c_str(), &end);
      if (end == fields[i].c_str())
        throw InputError(at_place(path, line, header[i] + ": not a number ('" + fields[i] + "')"));
      e.terms.emplace_back(header[i], value);
    }
    epochs.push_back(e);
  }
  return epochs;
}

}  // namespace reactgan

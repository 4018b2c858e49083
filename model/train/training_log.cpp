#include "model/train/training_log.h"

#include <cstdio>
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
  rows_.push_back(row);
  std::string text = std::string(kHeader) + "\n";
  for (const std::string& each : rows_) text += each + "\n";
  write_file_atomically(path_, text);
}

std::vector<LoggedEpoch> read_training_log(const std::string& model_dir) {
  const std::string path = log_path(model_dir);
  std::ifstream in(path);
  std::vector<LoggedEpoch> epochs;
  std::string row;
  if (!std::getline(in, row)) return epochs;
  for (long line = 2; std::getline(in, row); ++line) {
    LoggedEpoch e;
    int has_validation = 1;
    if (std::sscanf(row.c_str(), "%d,%lf,%lf,%lf,%lf,%lf,%lf,%d,%lf", &e.epoch, &e.generator_loss,
                    &e.discriminator_loss, &e.l1, &e.bone, &e.continuity, &e.validation_afd,
                    &has_validation, &e.seconds) != 9)
      throw InputError(at_place(path, line, "expected " + std::string(kHeader)));
    e.has_validation = has_validation != 0;
    epochs.push_back(e);
  }
  return epochs;
}

}  // namespace reactgan

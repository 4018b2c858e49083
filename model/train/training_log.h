#pragma once
// MODEL/training_log.csv: one row per finished epoch (losses, validation AFD, seconds, then
// each adversarial and reaction term as it weighs in the generator's loss, named),
// rewritten atomically after each, so curves can be drawn from any run, interrupted or
// not. On resume the rows past the checkpoint's epoch (run after it, then lost) are dropped.
// No LibTorch here.
#include <string>
#include <utility>
#include <vector>

#include "model/train/trainer.h"

namespace reactgan {

inline constexpr const char* kTrainingLogFile = "training_log.csv";

class TrainingLog {
 public:
  // A fresh log for a new run, or the rows up to resumed_epoch of an existing one.
  TrainingLog(const std::string& model_dir, int resumed_epoch);
  void add(const EpochReport& report);  // and writes the file

 private:
  std::string path_;
  std::vector<std::string> rows_;
};

struct LoggedEpoch {
  int epoch = 0;
  double generator_loss = 0, discriminator_loss = 0, l1 = 0, bone = 0, continuity = 0;
  double validation_afd = 0;
  bool has_validation = true;
  double seconds = 0;
  // The columns after seconds: each adversarial and reaction term as it weighed in the
  // generator's loss (EpochReport::terms), by its column's name.
  std::vector<std::pair<std::string, double>> terms;
};

// The rows of MODEL/training_log.csv (empty when there is none). Throws InputError naming
// the file and line for a row that is not numbers.
std::vector<LoggedEpoch> read_training_log(const std::string& model_dir);

}  // namespace reactgan

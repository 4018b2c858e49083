#pragma once
// MODEL/training_log.csv: one row per finished epoch (losses, validation AFD, seconds),
// rewritten atomically after each, so curves can be drawn from any run, interrupted or
// not. On resume the rows past the checkpoint's epoch (run after it, then lost) are dropped.
// No LibTorch here.
#include <string>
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
};

// The rows of MODEL/training_log.csv (empty when there is none). Throws InputError naming
// the file and line for a row that is not numbers.
std::vector<LoggedEpoch> read_training_log(const std::string& model_dir);

}  // namespace reactgan

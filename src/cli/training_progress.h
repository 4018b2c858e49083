#pragma once
// The progress bar a training run shows (epoch, losses, validation AFD, ETA), and Ctrl-C
// as a request to checkpoint and stop, for train and crossval alike.
#include <atomic>
#include <memory>
#include <string>

#include "model/train/trainer.h"
#include "src/cli/progress.h"

namespace reactgan::cli {

// While on, Ctrl-C sets the flag (TrainRequest::stop) instead of killing the process.
void catch_interrupts(bool on);
std::atomic<bool>* interrupt_flag();

class TrainingProgress {
 public:
  explicit TrainingProgress(std::string label) : label_(std::move(label)) {}
  void operator()(const EpochReport& report);
  void finish() {
    if (bar_) bar_->finish();
  }

 private:
  std::string label_;
  std::unique_ptr<ProgressBar> bar_;
  int first_epoch_ = -1;  // the bar counts epochs of this call; report.epoch is absolute
};

}  // namespace reactgan::cli

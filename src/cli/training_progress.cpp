#include "src/cli/training_progress.h"

#include <csignal>
#include <cstdio>

namespace reactgan::cli {

namespace {
std::atomic<bool> interrupted{false};
extern "C" void on_training_interrupt(int) { interrupted = true; }
}  // namespace

void catch_interrupts(bool on) { std::signal(SIGINT, on ? on_training_interrupt : SIG_DFL); }
std::atomic<bool>* interrupt_flag() { return &interrupted; }

void TrainingProgress::operator()(const EpochReport& report) {
  if (first_epoch_ < 0) {
    first_epoch_ = report.epoch;
    bar_ = std::make_unique<ProgressBar>(label_, report.epochs - report.epoch + 1);
  }
  char detail[200];
  std::snprintf(detail, sizeof detail, "epoch %d/%d  G %.3f  D %.3f  L1 %.3f  %s %.4f%s",
                report.epoch, report.epochs, report.generator_loss, report.discriminator_loss,
                report.l1, report.has_validation ? "val AFD" : "(no validation set) L1",
                report.validation_afd, report.improved ? " *" : "");
  bar_->update(report.epoch - first_epoch_ + 1, detail);
}

}  // namespace reactgan::cli

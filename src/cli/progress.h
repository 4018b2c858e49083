#pragma once
// A one-line progress bar on stderr: "label [#####     ] 12/40  ETA 3s". On a terminal it
// redraws in place; in a log (not a tty) it prints a line every tenth of the way.
#include <chrono>
#include <string>

namespace reactgan::cli {

class ProgressBar {
 public:
  ProgressBar(std::string label, long total);
  // done: units finished so far; detail: extra text such as losses.
  void update(long done, const std::string& detail = "");
  void finish(const std::string& detail = "");

 private:
  std::string label_;
  long total_;
  bool tty_;
  long last_logged_step_ = -1;
  std::chrono::steady_clock::time_point start_;
};

std::string format_duration(double seconds);

}  // namespace reactgan::cli

#include "src/cli/progress.h"

#include <unistd.h>

#include <cstdio>

namespace reactgan::cli {

std::string format_duration(double seconds) {
  char buffer[32];
  if (seconds < 60)
    std::snprintf(buffer, sizeof buffer, "%.0fs", seconds);
  else if (seconds < 3600)
    std::snprintf(buffer, sizeof buffer, "%dm%02ds", int(seconds) / 60, int(seconds) % 60);
  else
    std::snprintf(buffer, sizeof buffer, "%dh%02dm", int(seconds) / 3600, (int(seconds) / 60) % 60);
  return buffer;
}

ProgressBar::ProgressBar(std::string label, long total)
    : label_(std::move(label)),
      total_(total > 0 ? total : 1),
      tty_(isatty(STDERR_FILENO)),
      start_(std::chrono::steady_clock::now()) {
  std::fflush(stdout);  // keep what the command printed before the bar above it
}

void ProgressBar::update(long done, const std::string& detail) {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double fraction = static_cast<double>(done) / total_;
  const long step = static_cast<long>(fraction * 10);
  if (!tty_ && step == last_logged_step_ && done != total_) return;
  last_logged_step_ = step;
  constexpr int width = 24;
  std::string bar(width, ' ');
  for (int i = 0; i < static_cast<int>(fraction * width) && i < width; ++i) bar[i] = '#';
  const std::string eta =
      done > 0 && done < total_ ? "  ETA " + format_duration(elapsed / done * (total_ - done)) : "";
  std::fprintf(stderr, "%s%s [%s] %ld/%ld%s%s%s", tty_ ? "\r\033[K" : "", label_.c_str(),
               bar.c_str(), done, total_, eta.c_str(), detail.empty() ? "" : "  ", detail.c_str());
  if (!tty_) std::fputc('\n', stderr);
  std::fflush(stderr);
}

void ProgressBar::finish(const std::string& detail) {
  if (tty_ || last_logged_step_ != 10) update(total_, detail);
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::fprintf(stderr, "%s  done in %s\n", tty_ ? "" : label_.c_str(),
               format_duration(elapsed).c_str());
}

}  // namespace reactgan::cli

#pragma once
#include <chrono>
#include <string>

namespace lf::app {

/// A one-line progress bar on stderr. On a terminal it redraws in place; otherwise (a log file,
/// CI) it prints a line at every tenth so logs stay short.
class ProgressBar {
 public:
  explicit ProgressBar(std::string title);
  void update(const std::string& phase, double fraction);
  void finish();

 private:
  std::string title_;
  bool tty_;
  int last_tenth_ = -1;
  std::string last_phase_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_{};
};

}  // namespace lf::app

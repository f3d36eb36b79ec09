#include "progress_bar.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace lf::app {

ProgressBar::ProgressBar(std::string title)
    : title_(std::move(title)), tty_(isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()) {}

void ProgressBar::update(const std::string& phase, double fraction) {
  fraction = std::clamp(fraction, 0.0, 1.0);
  const auto now = std::chrono::steady_clock::now();
  const double elapsed_s = std::chrono::duration<double>(now - start_).count();
  if (tty_) {
    if (now - last_draw_ < std::chrono::milliseconds(100) && phase == last_phase_) return;
    last_draw_ = now;
    last_phase_ = phase;
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(kWidth, '.');
    std::fprintf(stderr, "\r%s [%s] %3.0f%% %-9s %5.1f s", title_.c_str(), bar.c_str(),
                 fraction * 100, phase.c_str(), elapsed_s);
    std::fflush(stderr);
    return;
  }
  const int tenth = static_cast<int>(fraction * 10);
  if (tenth != last_tenth_ || phase != last_phase_) {
    last_tenth_ = tenth;
    last_phase_ = phase;
    std::fprintf(stderr, "%s: %s %3d%% (%.1f s)\n", title_.c_str(), phase.c_str(), tenth * 10,
                 elapsed_s);
  }
}

void ProgressBar::finish() {
  if (tty_) std::fprintf(stderr, "\n");
}

}  // namespace lf::app

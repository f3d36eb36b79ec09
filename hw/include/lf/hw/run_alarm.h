#pragma once
// Where the threads of a hardware run report what must stop it (a fault) and what the operator
// should know (a warning). The first fault wins: later ones are consequences of it (a stop sent
// to a stage that has gone quiet times out too).
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "lf/io/time.h"

namespace lf::hw {

/// One warning with the run time it was raised at.
struct RunWarning {
  Time t{};
  std::string text;
};

class RunAlarm {
 public:
  /// Called (from the raising thread) after the first fault, e.g. to wake the controller loop.
  void on_fault(std::function<void()> wake) { wake_ = std::move(wake); }
  void raise(const std::string& message);
  std::optional<std::string> fault() const;
  void warn(Time t, const std::string& text);
  std::vector<RunWarning> warnings() const;

 private:
  mutable std::mutex mutex_;
  std::optional<std::string> fault_;
  std::vector<RunWarning> warnings_;
  std::function<void()> wake_;
};

inline void RunAlarm::raise(const std::string& message) {
  {
    std::lock_guard lock(mutex_);
    if (fault_) return;
    fault_ = message;
  }
  if (wake_) wake_();
}
inline std::optional<std::string> RunAlarm::fault() const {
  std::lock_guard lock(mutex_);
  return fault_;
}
inline void RunAlarm::warn(Time t, const std::string& text) {
  std::lock_guard lock(mutex_);
  warnings_.push_back({t, text});
}
inline std::vector<RunWarning> RunAlarm::warnings() const {
  std::lock_guard lock(mutex_);
  return warnings_;
}

}  // namespace lf::hw

#pragma once
// The wall clock of hardware mode: std::chrono::steady_clock read as lf::Time since an epoch
// (the start of the run). This is the only clock the controller's inputs are stamped with in
// hw mode; nothing under controller/ reads it.
#include <chrono>

#include "lf/io/time.h"

namespace lf::hw {

/// Copyable; every copy with the same epoch gives the same time base (drivers, harness, and an
/// emulated world that stamps its ground truth).
class RealtimeClock {
 public:
  using WallClock = std::chrono::steady_clock;
  RealtimeClock() : epoch_(WallClock::now()) {}
  explicit RealtimeClock(WallClock::time_point epoch) : epoch_(epoch) {}

  Time now() const { return to_time(WallClock::now()); }
  Time to_time(WallClock::time_point t) const {
    return Time(std::chrono::duration_cast<Duration>(t - epoch_));
  }
  WallClock::time_point to_wall(Time t) const {
    return epoch_ + std::chrono::duration_cast<WallClock::duration>(t.time_since_epoch());
  }
  WallClock::time_point epoch() const { return epoch_; }

 private:
  WallClock::time_point epoch_;
};

}  // namespace lf::hw

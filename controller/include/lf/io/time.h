#pragma once
// Time as the controller sees it: integer nanoseconds on a tag clock. The controller never reads
// a clock; every input carries its time. Harnesses decide what the epoch is (sim: scenario start,
// hw: the wall clock at start, replay: the log).
#include <chrono>
#include <cmath>
#include <cstdint>

namespace lf {

/// Tag clock: never called, only gives Time its own type.
struct TagClock {
  using rep = std::int64_t;
  using period = std::nano;
  using duration = std::chrono::nanoseconds;
  using time_point = std::chrono::time_point<TagClock>;
  static constexpr bool is_steady = true;
};

using Duration = std::chrono::nanoseconds;
using Time = TagClock::time_point;

inline constexpr double to_seconds(Duration d) { return static_cast<double>(d.count()) * 1e-9; }
inline constexpr double to_seconds(Time t) { return to_seconds(t.time_since_epoch()); }

/// Rounds to the nearest nanosecond.
inline Duration duration_from_seconds(double s) {
  return Duration(static_cast<std::int64_t>(std::llround(s * 1e9)));
}
inline Time time_from_seconds(double s) { return Time(duration_from_seconds(s)); }

}  // namespace lf

#pragma once
// The positions one stage reported, each with its sample time, and the position between reports
// by linear interpolation: what tags a laser sample with where the stage was when the sensor
// measured it, rather than where it was when the sample was polled.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>

#include "lf/io/time.h"

namespace lf {

class PositionTrack {
 public:
  struct Report {
    Time t;
    std::int64_t counts;
  };

  /// Keeps the newest `capacity` reports; 0 keeps every report.
  explicit PositionTrack(std::size_t capacity = 0) : capacity_(capacity) {}

  /// Reports must arrive in time order; one older than the newest is ignored.
  void add(Time t, std::int64_t counts);
  void clear() { reports_.clear(); }
  bool empty() const { return reports_.empty(); }
  const std::deque<Report>& reports() const { return reports_; }

  /// Counts at t: linear between the two reports around t, the nearest report outside them
  /// (a stage is not extrapolated), nullopt when there is no report.
  std::optional<double> at(Time t) const;

 private:
  std::size_t capacity_;
  std::deque<Report> reports_;
};

}  // namespace lf

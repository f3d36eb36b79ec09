#include "lf/core/position_track.h"

#include <algorithm>

namespace lf {

void PositionTrack::add(Time t, std::int64_t counts) {
  if (!reports_.empty() && t < reports_.back().t) return;
  if (!reports_.empty() && t == reports_.back().t) {
    reports_.back().counts = counts;
    return;
  }
  reports_.push_back({t, counts});
  if (capacity_ > 0 && reports_.size() > capacity_) reports_.pop_front();
}

std::optional<double> PositionTrack::at(Time t) const {
  if (reports_.empty()) return std::nullopt;
  if (t <= reports_.front().t) return static_cast<double>(reports_.front().counts);
  if (t >= reports_.back().t) return static_cast<double>(reports_.back().counts);
  const auto after = std::upper_bound(reports_.begin(), reports_.end(), t,
                                      [](Time v, const Report& r) { return v < r.t; });
  const auto before = std::prev(after);
  const double span_s = to_seconds(after->t - before->t);
  const double f = to_seconds(t - before->t) / span_s;
  return static_cast<double>(before->counts) +
         f * static_cast<double>(after->counts - before->counts);
}

}  // namespace lf

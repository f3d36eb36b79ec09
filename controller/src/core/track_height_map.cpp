#include "lf/core/track_height_map.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace lf {
namespace {

// Hampel's rule: 3 robust standard deviations, 1.4826 MAD (the MAD of a normal distribution).
constexpr double kHampelSigmas = 3.0;
constexpr double kMadToSigma = 1.4826;

double median_of(std::vector<double>& v) {
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  const double upper = *mid;
  if (v.size() % 2 == 1) return upper;
  const double lower = *std::max_element(v.begin(), mid);
  return 0.5 * (lower + upper);
}

// The median over the window's length: each reading stands for the part of [lo_mm, hi_mm] nearer
// to it than to any other reading in the window (readings at one s share theirs). On a monotonic
// stretch this is the reading nearest the window's centre, however unevenly the readings lie.
// `readings` ascending in s.
double length_weighted_median(const std::vector<MapReading>& readings, double lo_mm, double hi_mm) {
  const std::size_t n = readings.size();
  std::vector<std::pair<double, double>> z_and_share(n);  // (z, share of the window)
  for (std::size_t a = 0; a < n;) {
    std::size_t b = a;  // readings a..b lie at one s
    while (b + 1 < n && readings[b + 1].s_mm == readings[a].s_mm) ++b;
    const double from = a == 0 ? lo_mm : 0.5 * (readings[a - 1].s_mm + readings[a].s_mm);
    const double to = b + 1 == n ? hi_mm : 0.5 * (readings[b].s_mm + readings[b + 1].s_mm);
    const double share = std::max(to - from, 0.0) / static_cast<double>(b - a + 1);
    for (std::size_t i = a; i <= b; ++i) z_and_share[i] = {readings[i].z_counts, share};
    a = b + 1;
  }
  std::sort(z_and_share.begin(), z_and_share.end());
  double total = 0.0;
  for (const auto& [z, share] : z_and_share) total += share;
  double below = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    below += z_and_share[k].second;
    if (below > 0.5 * total) return z_and_share[k].first;
    // Exactly half below: between this height and the next, as the plain median of an even count.
    if (below == 0.5 * total && k + 1 < n) {
      return 0.5 * (z_and_share[k].first + z_and_share[k + 1].first);
    }
  }
  return z_and_share.back().first;
}

}  // namespace

void TrackHeightMap::add_valid(double s_mm, double z_counts, bool x_stood) {
  const auto at = std::upper_bound(valid_.begin(), valid_.end(), s_mm,
                                   [](double s, const Reading& r) { return s < r.s_mm; });
  valid_.insert(at, Reading{s_mm, z_counts, x_stood});
  max_s_mm_ = any_ ? std::max(max_s_mm_, s_mm) : s_mm;
  any_ = true;
  end_line_ = fit_end_line();
}

void TrackHeightMap::add_invalid(double s_mm) {
  invalid_s_.insert(std::upper_bound(invalid_s_.begin(), invalid_s_.end(), s_mm), s_mm);
  max_s_mm_ = any_ ? std::max(max_s_mm_, s_mm) : s_mm;
  any_ = true;
  end_line_ = fit_end_line();
}

std::optional<double> TrackHeightMap::mapped_until_mm() const {
  if (valid_.empty()) return std::nullopt;
  return end_line_ ? max_s_mm_ : max_s_mm_ - params_.half_window_mm;
}

std::optional<CentredLine> TrackHeightMap::fit_end_line() const {
  std::vector<double> s, z;  // the last half window's readings
  for (auto it = first_from(max_s_mm_ - params_.half_window_mm); it != valid_.end(); ++it) {
    if (it->x_stood) continue;
    s.push_back(it->s_mm);
    z.push_back(it->z_counts);
  }
  if (static_cast<int>(s.size()) < params_.end_line_min_readings) return std::nullopt;
  // The last readings invalid (a specular patch, a shadow): no line is known to reach the end.
  if (max_s_mm_ - s.back() > 0.5 * params_.half_window_mm) return std::nullopt;
  const auto line = fit_line(s, z);
  if (!line) return std::nullopt;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (std::abs(z[i] - line->at(s[i])) > params_.end_line_tolerance_counts) return std::nullopt;
  }
  return line;
}

std::optional<double> TrackHeightMap::robust_median(double s_mm, double half_window_mm) const {
  const double lo_mm = s_mm - half_window_mm, hi_mm = s_mm + half_window_mm;
  std::vector<MapReading> moving, stood;
  for (auto it = first_from(lo_mm); it != valid_.end() && it->s_mm <= hi_mm; ++it) {
    (it->x_stood ? stood : moving).push_back(*it);
  }
  std::vector<MapReading>& window = moving.empty() ? stood : moving;
  if (window.empty()) return std::nullopt;
  std::vector<double> work(window.size());
  for (std::size_t i = 0; i < window.size(); ++i) work[i] = window[i].z_counts;
  const double m = median_of(work);
  std::vector<double> deviations(window.size());
  for (std::size_t i = 0; i < window.size(); ++i) deviations[i] = std::abs(window[i].z_counts - m);
  work = deviations;
  const double mad = median_of(work);
  const double limit = kHampelSigmas * std::max(kMadToSigma * mad, params_.min_deviation_counts);
  std::vector<MapReading> kept;
  kept.reserve(window.size());
  for (std::size_t i = 0; i < window.size(); ++i) {
    if (deviations[i] <= limit) kept.push_back(window[i]);
  }
  // Never empty: the median's own readings are within any limit.
  if (static_cast<int>(kept.size()) >= params_.length_weighted_min_readings) {
    return length_weighted_median(kept, lo_mm, hi_mm);
  }
  work.resize(kept.size());
  for (std::size_t i = 0; i < kept.size(); ++i) work[i] = kept[i].z_counts;
  return median_of(work);
}

std::pair<const TrackHeightMap::Reading*, const TrackHeightMap::Reading*>
TrackHeightMap::neighbours(double s_mm) const {
  const auto after = std::upper_bound(valid_.begin(), valid_.end(), s_mm,
                                      [](double s, const Reading& r) { return s < r.s_mm; });
  const Reading* left = after == valid_.begin() ? nullptr : &*(after - 1);
  const Reading* right = after == valid_.end() ? nullptr : &*after;
  return {left, right};
}

std::optional<double> TrackHeightMap::at(double s_mm, double half_window_mm) const {
  const auto until = mapped_until_mm();
  if (!until || s_mm > *until) return std::nullopt;
  if (end_line_ && s_mm > max_s_mm_ - params_.half_window_mm) {
    return end_line_->at(s_mm);
  }
  if (auto m = robust_median(s_mm, half_window_mm)) return m;
  const auto [left, right] = neighbours(s_mm);
  if (!left) return robust_median(right->s_mm, half_window_mm);  // before the first reading
  const double left_z = *robust_median(left->s_mm, half_window_mm);
  if (!right || right->s_mm - left->s_mm > params_.bridge_mm) return left_z;  // a gap: hold
  const double right_z = *robust_median(right->s_mm, half_window_mm);
  const auto first_invalid = std::upper_bound(invalid_s_.begin(), invalid_s_.end(), left->s_mm);
  if (first_invalid == invalid_s_.end() || *first_invalid >= right->s_mm) {
    // No reading at all fell here: the beam, leaning back towards the camera, passed over this
    // stretch because something higher ahead (a step up) hid it. What it hid lies below the
    // beam: the lower side's height (Z counts grow downwards), up to the higher side's edge.
    return std::max(left_z, right_z);
  }
  const double f = (s_mm - left->s_mm) / (right->s_mm - left->s_mm);
  return left_z + f * (right_z - left_z);
}

std::vector<TrackHeightMap::Reading>::const_iterator TrackHeightMap::first_from(double s_mm) const {
  return std::lower_bound(valid_.begin(), valid_.end(), s_mm,
                          [](const Reading& r, double s) { return r.s_mm < s; });
}

std::vector<MapReading> TrackHeightMap::readings_between(double from_mm, double to_mm) const {
  std::vector<MapReading> out;
  for (auto it = first_from(from_mm); it != valid_.end() && it->s_mm <= to_mm; ++it) {
    out.push_back(*it);
  }
  return out;
}

bool TrackHeightMap::in_gap(double s_mm) const {
  if (!any_ || s_mm > max_s_mm_ || robust_median(s_mm, params_.half_window_mm)) return false;
  const auto [left, right] = neighbours(s_mm);
  if (!left) return false;
  const double right_s = right ? right->s_mm : max_s_mm_;
  return right_s - left->s_mm > params_.bridge_mm;
}

std::vector<MapGap> TrackHeightMap::gaps() const {
  std::vector<MapGap> out;
  for (std::size_t i = 1; i < valid_.size(); ++i) {
    if (valid_[i].s_mm - valid_[i - 1].s_mm > params_.bridge_mm) {
      out.push_back({valid_[i - 1].s_mm, valid_[i].s_mm});
    }
  }
  if (!valid_.empty() && max_s_mm_ - valid_.back().s_mm > params_.bridge_mm) {
    out.push_back({valid_.back().s_mm, max_s_mm_});
  }
  return out;
}

}  // namespace lf

#include "lf/core/track_height_map.h"

#include <algorithm>
#include <cmath>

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
  const auto lo = first_from(s_mm - half_window_mm);
  std::vector<double> z, stood;
  for (auto it = lo; it != valid_.end() && it->s_mm <= s_mm + half_window_mm; ++it) {
    (it->x_stood ? stood : z).push_back(it->z_counts);
  }
  if (z.empty()) z = std::move(stood);
  if (z.empty()) return std::nullopt;
  std::vector<double> work = z;
  const double m = median_of(work);
  std::vector<double> deviations(z.size());
  for (std::size_t i = 0; i < z.size(); ++i) deviations[i] = std::abs(z[i] - m);
  work = deviations;
  const double mad = median_of(work);
  const double limit = kHampelSigmas * std::max(kMadToSigma * mad, params_.min_deviation_counts);
  std::vector<double> kept;
  kept.reserve(z.size());
  for (std::size_t i = 0; i < z.size(); ++i) {
    if (deviations[i] <= limit) kept.push_back(z[i]);
  }
  return median_of(kept);  // never empty: the median's own readings are within any limit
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

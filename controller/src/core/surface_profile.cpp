#include "lf/core/surface_profile.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <type_traits>

#include "lf/core/input_error.h"

namespace lf {
namespace {

struct TimedCounts {
  double t_s;
  double counts;
};

// Linear interpolation in a time-ordered track; nullopt outside it.
std::optional<double> counts_at(const std::vector<TimedCounts>& track, double t_s) {
  if (track.empty() || t_s < track.front().t_s || t_s > track.back().t_s) return std::nullopt;
  const auto it = std::upper_bound(track.begin(), track.end(), t_s,
                                   [](double t, const TimedCounts& p) { return t < p.t_s; });
  if (it == track.end()) return track.back().counts;
  const auto& hi = *it;
  const auto& lo = *(it - 1);
  if (hi.t_s <= lo.t_s) return hi.counts;
  const double f = (t_s - lo.t_s) / (hi.t_s - lo.t_s);
  return lo.counts + f * (hi.counts - lo.counts);
}

}  // namespace

RebuiltProfile rebuild_surface_profile(const std::vector<Input>& inputs,
                                       const ProfileGeometry& geometry) {
  std::vector<TimedCounts> x_track, z_track;
  struct Reading {
    double t_eff_s;
    double distance_mm;
  };
  std::vector<Reading> readings;
  std::optional<AxisState> x_now, z_now;
  DisplacementSample laser_now;
  bool started = false, x_left_start = false;
  RebuiltProfile out;
  std::vector<DistancePositionPair> pairs;

  for (const Input& input : inputs) {
    if (const auto* s = std::get_if<AxisState>(&input)) {
      auto& track = s->axis == AxisId::kX ? x_track : z_track;
      track.push_back({to_seconds(s->t_sample), static_cast<double>(s->position_counts)});
      (s->axis == AxisId::kX ? x_now : z_now) = *s;
      if (started && s->axis == AxisId::kX &&
          (s->moving || s->position_counts != out.x_initial_counts)) {
        x_left_start = true;
      }
    } else if (const auto* d = std::get_if<DisplacementSample>(&input)) {
      laser_now = *d;
      if (d->valid()) {
        readings.push_back(
            {to_seconds(d->t_sample) - 0.5 * geometry.laser_window_s, d->distance_mm});
      }
    } else if (const auto* r = std::get_if<OperatorRequest>(&input)) {
      if (r->kind == OperatorRequest::Kind::kStartScan && !started) {
        if (!x_now || !z_now) throw InputError("no stage position before the start request");
        started = true;
        out.x_initial_counts = x_now->position_counts;
        out.z_initial_counts = z_now->position_counts;
      }
    } else if (std::holds_alternative<TimerTick>(input)) {
      // The pre-run's Z calibration, as the controller observes it at its ticks.
      if (started && !x_left_start && z_now && z_now->moving && laser_now.valid()) {
        pairs.push_back({laser_now.distance_mm, z_now->position_counts});
      }
    }
  }
  if (!started) throw InputError("the log holds no start request: nothing was scanned");
  const auto fit = fit_counts_per_mm(pairs);
  if (!fit || !(std::abs(fit->slope) > 0)) {
    throw InputError("the pre-run Z calibration has too few valid laser readings (" +
                     std::to_string(pairs.size()) + ") to fit Z counts per mm");
  }
  out.z_calibration = *fit;
  const double counts_per_laser_mm = std::abs(fit->slope);
  const double tilt_rad = geometry.tilt_deg * std::numbers::pi / 180.0;
  const double cos_t = std::cos(tilt_rad), sin_t = std::sin(tilt_rad);

  for (const Reading& r : readings) {
    const auto x = counts_at(x_track, r.t_eff_s);
    const auto z = counts_at(z_track, r.t_eff_s);
    if (!x || !z) continue;
    const double beam_to_plane_mm = geometry.standoff_mm - r.distance_mm;
    ProfilePoint p;
    p.x_mm = (static_cast<double>(out.x_initial_counts) - *x) / geometry.x_counts_per_mm +
             geometry.laser_offset_mm + beam_to_plane_mm * sin_t;
    const double focal_plane_mm =
        -(*z - static_cast<double>(out.z_initial_counts)) * cos_t / counts_per_laser_mm;
    p.height_mm = focal_plane_mm + beam_to_plane_mm * cos_t;
    out.samples.push_back(p);
  }
  return out;
}

std::vector<ProfilePoint> binned_profile(std::vector<ProfilePoint> samples, double bin_mm) {
  std::vector<ProfilePoint> out;
  if (samples.empty() || !(bin_mm > 0)) return out;
  std::sort(samples.begin(), samples.end(),
            [](const ProfilePoint& a, const ProfilePoint& b) { return a.x_mm < b.x_mm; });
  std::size_t i = 0;
  while (i < samples.size()) {
    const double bin = std::floor(samples[i].x_mm / bin_mm);
    std::size_t j = i;
    double sum_x = 0;
    std::vector<double> heights;
    while (j < samples.size() && std::floor(samples[j].x_mm / bin_mm) == bin) {
      sum_x += samples[j].x_mm;
      heights.push_back(samples[j].height_mm);
      ++j;
    }
    std::sort(heights.begin(), heights.end());
    const std::size_t n = heights.size();
    const double median = n % 2 ? heights[n / 2] : 0.5 * (heights[n / 2 - 1] + heights[n / 2]);
    out.push_back({sum_x / static_cast<double>(n), median});
    i = j;
  }
  return out;
}

}  // namespace lf

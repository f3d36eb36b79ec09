#include "lf/sim/laser_model.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lf::sim {

namespace ild1302 {
double distance_from_raw(int raw) {
  return (static_cast<double>(raw) * (1.02 / 4096) - 0.01) * 200.0 + 60.0;
}
int raw_from_distance(double distance_mm) {
  // Inverse of the line above: raw = (d - 58) / (204 / 4096).
  return static_cast<int>(std::lround((distance_mm - 58.0) / (204.0 / 4096.0)));
}
}  // namespace ild1302

LaserModel::LaserModel(const Scene& scene, const LaserParams& params)
    : params_(params),
      sin_tilt_(std::sin(params.tilt_deg * std::numbers::pi / 180.0)),
      cos_tilt_(std::cos(params.tilt_deg * std::numbers::pi / 180.0)),
      period_s_(1.0 / params.raw_rate_hz),
      window_(static_cast<std::size_t>(std::max(params.average_count, 1)), 0.0) {
  const double x_lo = scene.height.x_min_mm(), x_hi = scene.height.x_max_mm();
  profile_x0_mm_ = x_lo;
  const auto n = static_cast<std::size_t>(std::ceil((x_hi - x_lo) / profile_step_mm_)) + 1;
  profile_mm_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    profile_mm_[i] = static_cast<float>(
        scene.height_mm(x_lo + static_cast<double>(i) * profile_step_mm_, scene.track_y_mm));
  }
  block_max_mm_.resize((n + kBlock - 1) / kBlock, -1e9f);
  for (std::size_t i = 0; i < n; ++i) {
    block_max_mm_[i / kBlock] = std::max(block_max_mm_[i / kBlock], profile_mm_[i]);
  }
  latest_.status = DistanceStatus::kNoTarget;
}

double LaserModel::profile_at(double x_mm) const {
  const double u = (x_mm - profile_x0_mm_) / profile_step_mm_;
  if (u <= 0) return profile_mm_.front();
  const auto i = static_cast<std::size_t>(u);
  if (i + 1 >= profile_mm_.size()) return profile_mm_.back();
  const double f = u - static_cast<double>(i);
  return profile_mm_[i] + f * (profile_mm_[i + 1] - profile_mm_[i]);
}

std::optional<LaserModel::Hit> LaserModel::cast(double x_fov_mm, double z_focal_mm) const {
  // Beam: origin O, unit direction u = (-sin a, -cos a) (down, leaning back towards the camera
  // line); it crosses the focal plane at x_fov + offset after standoff_mm.
  const double ox = x_fov_mm + params_.offset_mm + params_.standoff_mm * sin_tilt_;
  const double oz = z_focal_mm + params_.standoff_mm * cos_tilt_;
  const double t_min = params_.range_start_mm, t_max = params_.range_start_mm + params_.range_mm;
  // Height of the beam above the surface at parameter t; the first t where it turns <= 0 is the hit.
  auto gap = [&](double t) { return oz - t * cos_tilt_ - profile_at(ox - t * sin_tilt_); };
  // March in steps of one profile sample projected on the beam, skipping blocks the beam clears.
  const double dt = profile_step_mm_ / std::max(sin_tilt_, 1e-3);
  const double block_len_mm = kBlock * profile_step_mm_;
  double t = t_min;
  if (gap(t) <= 0) return std::nullopt;  // surface closer than the range start: no reading
  while (t < t_max) {
    const double x = ox - t * sin_tilt_;
    const double u = (x - profile_x0_mm_) / profile_step_mm_;
    const auto block = u <= 0 ? std::size_t{0}
                              : std::min(static_cast<std::size_t>(u) / kBlock,
                                         block_max_mm_.size() - 1);
    // Beam height at the far (lower-x) end of this block: the lowest the beam gets inside it.
    const double block_start_x = profile_x0_mm_ + static_cast<double>(block) * block_len_mm;
    const double t_block_end = (ox - block_start_x) / std::max(sin_tilt_, 1e-9);
    const double z_low = oz - std::min(t_block_end, t_max) * cos_tilt_;
    if (u > 0 && z_low > block_max_mm_[block] && t_block_end > t) {
      t = t_block_end + 1e-9;
      continue;
    }
    const double t_next = std::min(t + dt, t_max);
    if (gap(t_next) <= 0) {
      double lo = t, hi = t_next;
      for (int i = 0; i < 30; ++i) {
        const double mid = 0.5 * (lo + hi);
        (gap(mid) > 0 ? lo : hi) = mid;
      }
      return Hit{hi, ox - hi * sin_tilt_};
    }
    t = t_next;
  }
  return std::nullopt;
}

std::optional<double> LaserModel::true_distance_mm(double x_fov_mm, double z_focal_mm) const {
  const auto hit = cast(x_fov_mm, z_focal_mm);
  if (!hit) return std::nullopt;
  return hit->t_mm;
}

std::optional<double> LaserModel::spot_x_mm(double x_fov_mm, double z_focal_mm) const {
  const auto hit = cast(x_fov_mm, z_focal_mm);
  if (!hit) return std::nullopt;
  return hit->x_mm;
}

void LaserModel::advance_to(Time now, double x_fov_mm, double z_focal_mm, std::mt19937_64& rng) {
  const double now_s = to_seconds(now);
  const std::size_t n = window_.size();
  while (static_cast<double>(next_raw_index_) * period_s_ <= now_s) {
    const double t_raw_s = static_cast<double>(next_raw_index_) * period_s_;
    ++next_raw_index_;
    const auto d = true_distance_mm(x_fov_mm, z_focal_mm);
    const double raw = d ? *d + params_.noise_mm * noise_(rng) : std::nan("");
    // Moving average over the last n raw samples; any missing return in the window makes the
    // output an error, as the sensor reports "no target" rather than averaging a partial window.
    if (window_fill_ == n) {
      const double old = window_[window_pos_];
      if (std::isnan(old)) {
        --window_invalid_;
      } else {
        window_sum_ -= old;
      }
    } else {
      ++window_fill_;
    }
    window_[window_pos_] = raw;
    if (std::isnan(raw)) {
      ++window_invalid_;
    } else {
      window_sum_ += raw;
    }
    window_pos_ = (window_pos_ + 1) % n;

    DisplacementSample s;
    s.t_sample = time_from_seconds(t_raw_s);
    s.t_arrival = time_from_seconds(t_raw_s + params_.latency_s);
    if (window_invalid_ > 0 || window_fill_ < n) {
      s.status = DistanceStatus::kNoTarget;
    } else {
      const int count = ild1302::raw_from_distance(window_sum_ / static_cast<double>(n));
      if (count < ild1302::kRawMin || count > ild1302::kRawMax) {
        s.status = DistanceStatus::kNoTarget;
      } else {
        s.status = DistanceStatus::kValid;
        s.distance_mm = ild1302::distance_from_raw(count);
      }
    }
    latest_ = s;
  }
}

}  // namespace lf::sim

#include "lf/sim/laser_model.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lf::sim {

namespace {
constexpr double kDegToRad = std::numbers::pi / 180.0;
// Sub-ray offsets in units of the spot's 1/e^2 radius: 9 along the scan plane (the direction
// that shifts the triangulation centroid) and 3 across it.
constexpr double kAlong[] = {-1.0, -0.75, -0.5, -0.25, 0.0, 0.25, 0.5, 0.75, 1.0};
constexpr double kAcross[] = {-0.6, 0.0, 0.6};
}  // namespace

LaserModel::LaserModel(const Scene& scene, const LaserParams& params)
    : params_(params),
      sin_tilt_(std::sin(params.tilt_deg * kDegToRad)),
      cos_tilt_(std::cos(params.tilt_deg * kDegToRad)),
      across_offsets_(std::begin(kAcross), std::end(kAcross)),
      along_offsets_(std::begin(kAlong), std::end(kAlong)),
      raw_period_s_(1.0 / params.raw_rate_hz),
      footprint_period_s_(1.0 / params.footprint_rate_hz),
      window_(static_cast<std::size_t>(std::max(params.average_count, 1)), 0.0) {
  const double x_lo = scene.height.x_min_mm(), x_hi = scene.height.x_max_mm();
  x0_mm_ = x_lo;
  const auto n = static_cast<std::size_t>(std::ceil((x_hi - x_lo) / kStepMm)) + 1;
  const double radius_mm = 0.25 * (params.spot_diameter_start_mm + params.spot_diameter_end_mm);
  for (double v : across_offsets_) {
    const double y = scene.track_y_mm + v * radius_mm;
    Row row;
    row.height_mm.resize(n);
    row.reflectance.resize(n);
    row.specular.resize(n);
    row.lamp.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double x = x_lo + static_cast<double>(i) * kStepMm;
      row.height_mm[i] = static_cast<float>(scene.height_mm(x, y));
      row.reflectance[i] = static_cast<float>(scene.laser_reflectance(x, y));
      row.specular[i] = static_cast<float>(scene.specular_at(x, y));
      row.lamp[i] = static_cast<float>(scene.lamp_irradiance_at(x, y));
    }
    row.block_max_mm.assign((n + kBlock - 1) / kBlock, -1e9f);
    for (std::size_t i = 0; i < n; ++i) {
      row.block_max_mm[i / kBlock] = std::max(row.block_max_mm[i / kBlock], row.height_mm[i]);
    }
    row.max_height_mm = *std::max_element(row.height_mm.begin(), row.height_mm.end());
    rows_.push_back(std::move(row));
  }
  latest_.status = DistanceStatus::kNoTarget;
}

double LaserModel::sample(const std::vector<float>& v, double x_mm) const {
  const double u = (x_mm - x0_mm_) / kStepMm;
  if (u <= 0) return v.front();
  const auto i = static_cast<std::size_t>(u);
  if (i + 1 >= v.size()) return v.back();
  const double f = u - static_cast<double>(i);
  return v[i] + f * (v[i + 1] - v[i]);
}

double LaserModel::max_height_near(const Row& row, double x_mm) const {
  // The ray reaches x_mm from higher x, passing x_mm + 12 mm some 45 mm higher (12 / tan 15 deg):
  // heights in [x - 3, x + 12] bound what it can meet first unless something elsewhere in the
  // row is taller by more than that, in which case the whole row's maximum is used.
  const double lookahead_mm = 12.0;
  const double clearance_mm = lookahead_mm / std::max(std::tan(std::asin(sin_tilt_)), 1e-6);
  const auto n_blocks = static_cast<std::int64_t>(row.block_max_mm.size());
  const auto b0 = std::clamp<std::int64_t>(
      static_cast<std::int64_t>(std::floor((x_mm - 3.0 - x0_mm_) / (kStepMm * kBlock))), 0, n_blocks - 1);
  const auto b1 = std::clamp<std::int64_t>(
      static_cast<std::int64_t>(std::floor((x_mm + lookahead_mm - x0_mm_) / (kStepMm * kBlock))), 0,
      n_blocks - 1);
  double local = -1e9;
  for (std::int64_t b = b0; b <= b1; ++b) local = std::max(local, static_cast<double>(row.block_max_mm[b]));
  return row.max_height_mm > local + clearance_mm ? row.max_height_mm : local;
}

std::optional<LaserModel::Hit> LaserModel::cast(const Row& row, double ox, double oz, double t_min,
                                                double t_max, double start_height_mm) const {
  // Along the ray (ox - t sin, oz - t cos) find the first t where it meets the surface, stepping
  // one profile sample at a time and skipping whole blocks the ray passes above.
  auto gap = [&](double t) { return oz - t * cos_tilt_ - sample(row.height_mm, ox - t * sin_tilt_); };
  const double s = std::max(sin_tilt_, 1e-6);
  const double dt = kStepMm / s;
  const double block_mm = kBlock * kStepMm;
  double t = t_min;
  if (gap(t) <= 0) return std::nullopt;  // surface nearer than the start of the range
  // Nothing can be hit above start_height_mm: start where the ray gets down to it.
  t = std::max(t, (oz - start_height_mm) / cos_tilt_ - dt);
  while (t < t_max) {
    const double x = ox - t * sin_tilt_;
    const double u = (x - x0_mm_) / kStepMm;
    if (u > 0 && sin_tilt_ > 1e-6) {
      const auto block = std::min(static_cast<std::size_t>(u) / kBlock, row.block_max_mm.size() - 1);
      const double block_start_x = x0_mm_ + static_cast<double>(block) * block_mm;
      const double t_exit = (ox - block_start_x) / s;  // the ray is lowest where it leaves the block
      if (oz - std::min(t_exit, t_max) * cos_tilt_ > row.block_max_mm[block] && t_exit > t) {
        t = t_exit + 1e-9;
        continue;
      }
    }
    const double t_next = std::min(t + dt, t_max);
    if (gap(t_next) <= 0) {
      // The profile is linear between samples, so false position converges in a step or two.
      double lo = t, hi = t_next, g_lo = gap(lo), g_hi = gap(hi);
      for (int i = 0; i < 4 && g_lo - g_hi > 1e-12; ++i) {
        const double mid = lo + (hi - lo) * g_lo / (g_lo - g_hi);
        const double g_mid = gap(mid);
        if (std::abs(g_mid) < 1e-9) {
          hi = mid;
          break;
        }
        if (g_mid > 0) {
          lo = mid;
          g_lo = g_mid;
        } else {
          hi = mid;
          g_hi = g_mid;
        }
      }
      return Hit{hi, ox - hi * sin_tilt_, oz - hi * cos_tilt_};
    }
    t = t_next;
  }
  return std::nullopt;
}

bool LaserModel::visible(const Row& row, double x, double z, double rx, double rz) const {
  // March over profile samples from the spot towards the receiver; blocked if the surface rises
  // above the line of sight anywhere in between. Integer sample indices, so block skips always
  // advance. The line rises towards the receiver, so inside a block it is lowest at the first
  // sample the march meets there.
  if (rx == x) return true;
  const double slope = (rz - z) / (rx - x);
  const auto n = static_cast<std::int64_t>(row.height_mm.size());
  const std::int64_t dir = rx > x ? 1 : -1;
  const auto i_spot = static_cast<std::int64_t>(std::floor((x - x0_mm_) / kStepMm));
  const auto i_rx = static_cast<std::int64_t>(std::floor((rx - x0_mm_) / kStepMm));
  std::int64_t i = i_spot + 2 * dir;
  while ((dir > 0 ? i < i_rx : i > i_rx) && i >= 0 && i < n) {
    const double xi = x0_mm_ + static_cast<double>(i) * kStepMm;
    const double line_z = z + slope * (xi - x);
    const std::int64_t block = i / kBlock;
    if (line_z > row.block_max_mm[static_cast<std::size_t>(block)]) {
      i = dir > 0 ? (block + 1) * kBlock : block * kBlock - 1;
      continue;
    }
    if (row.height_mm[static_cast<std::size_t>(i)] > line_z + 1e-6) return false;
    i += dir;
  }
  return true;
}

std::optional<double> LaserModel::centre_distance_mm(double x_fov_mm, double z_focal_mm) const {
  const double ox = x_fov_mm + params_.offset_mm + params_.standoff_mm * sin_tilt_;
  const double oz = z_focal_mm + params_.standoff_mm * cos_tilt_;
  const Row& row = rows_[rows_.size() / 2];
  const auto hit = cast(row, ox, oz, params_.range_start_mm,
                        params_.range_start_mm + params_.range_mm, row.max_height_mm);
  if (!hit) return std::nullopt;
  return hit->t_mm;
}

double LaserModel::linearity_error_mm(double distance_mm) const {
  // A smooth fixed error, one period over the measuring range.
  return params_.linearity_mm *
         std::sin(2 * std::numbers::pi * (distance_mm - params_.range_start_mm) / params_.range_mm);
}

SpotReading LaserModel::read_spot(double x_fov_mm, double z_focal_mm) const {
  SpotReading out;
  const double ox = x_fov_mm + params_.offset_mm + params_.standoff_mm * sin_tilt_;
  const double oz = z_focal_mm + params_.standoff_mm * cos_tilt_;
  const double t_min = params_.range_start_mm, t_max = params_.range_start_mm + params_.range_mm;
  const Row& centre_row = rows_[rows_.size() / 2];
  const auto centre = cast(centre_row, ox, oz, t_min, t_max, centre_row.max_height_mm);
  if (!centre) return out;
  out.spot_x_mm = centre->x_mm;
  const double frac = std::clamp((centre->t_mm - t_min) / params_.range_mm, 0.0, 1.0);
  const double radius_mm = 0.5 * (params_.spot_diameter_start_mm +
                                  frac * (params_.spot_diameter_end_mm - params_.spot_diameter_start_mm));
  // Across the beam in the scan plane: p = (cos, -sin). The receiver sits on the camera's side of
  // the emitter (-p): the thesis's pre-run read the table in front of the lego structure, which a
  // receiver on the far side would not have seen past the bricks.
  const double px = cos_tilt_, pz = -sin_tilt_;
  const double baseline_mm = params_.standoff_mm * std::tan(params_.triangulation_deg * kDegToRad);
  const double rx = ox - baseline_mm * px, rz = oz - baseline_mm * pz;

  double spot_weight = 0, returned = 0, centroid = 0, specular = 0;
  // Occlusion is decided on the centre row for each along-beam offset and shared with the rows
  // beside it: the receiver's line of sight runs along x, and the rows are only +-0.7 mm apart.
  bool seen[std::size(kAlong)];
  for (std::size_t i = 0; i < along_offsets_.size(); ++i) {
    const double off = along_offsets_[i] * radius_mm;
    const auto hit = cast(centre_row, ox + off * px, oz + off * pz, t_min, t_max,
                          max_height_near(centre_row, centre->x_mm));
    seen[i] = hit && visible(centre_row, hit->x_mm, hit->z_mm, rx, rz);
  }
  double start_height[std::size(kAcross)];
  for (std::size_t j = 0; j < rows_.size(); ++j) start_height[j] = max_height_near(rows_[j], centre->x_mm);
  for (std::size_t j = 0; j < rows_.size(); ++j) {
    const Row& row = rows_[j];
    for (std::size_t i = 0; i < along_offsets_.size(); ++i) {
      const double u = along_offsets_[i];
      const double g = std::exp(-2.0 * (u * u + across_offsets_[j] * across_offsets_[j]));
      spot_weight += g;
      const double off = u * radius_mm;
      const auto hit = cast(row, ox + off * px, oz + off * pz, t_min, t_max, start_height[j]);
      if (!hit) continue;
      specular += g * sample(row.specular, hit->x_mm);
      if (!seen[i]) continue;
      const double w = g * sample(row.reflectance, hit->x_mm);
      returned += w;
      // Triangulation: the receiver sees the hit along the line R -> P and the sensor reads the
      // distance at which that line crosses the beam axis O + t u, as if P lay on the axis.
      const double ax = hit->x_mm - rx, az = hit->z_mm - rz;
      const double cross_o = ax * (oz - rz) - az * (ox - rx);
      const double cross_u = ax * (-cos_tilt_) - az * (-sin_tilt_);
      centroid += w * (std::abs(cross_u) > 1e-12 ? -cross_o / cross_u : hit->t_mm);
    }
  }
  const double light = params_.specular_gain * specular / spot_weight +
                       sample(centre_row.lamp, centre->x_mm);
  if (light > params_.saturation) {
    out.status = DistanceStatus::kSaturated;
    return out;
  }
  if (returned / spot_weight < params_.min_return) return out;
  out.status = DistanceStatus::kValid;
  out.distance_mm = centroid / returned;
  return out;
}

void LaserModel::advance_to(Time now, double x_fov_mm, double z_focal_mm, std::mt19937_64& rng) {
  const double now_s = to_seconds(now);
  if (next_eval_s_ < 0 || now_s - next_eval_s_ >= footprint_period_s_) {
    prev_eval_s_ = next_eval_s_;
    prev_spot_ = next_spot_;
    next_eval_s_ = now_s;
    next_spot_ = read_spot(x_fov_mm, z_focal_mm);
  }
  const std::size_t n = window_.size();
  const double phi = std::exp(-raw_period_s_ / params_.correlated_noise_time_s);
  const double innovation = params_.correlated_noise_mm * std::sqrt(1 - phi * phi);
  while (static_cast<double>(next_raw_index_) * raw_period_s_ <= now_s) {
    const double t_raw_s = static_cast<double>(next_raw_index_) * raw_period_s_;
    ++next_raw_index_;
    // The spot between two evaluations: interpolated when both read, else the newer one.
    SpotReading spot = next_spot_;
    if (prev_eval_s_ >= 0 && t_raw_s < next_eval_s_ && prev_spot_.status == DistanceStatus::kValid &&
        next_spot_.status == DistanceStatus::kValid) {
      const double f = (t_raw_s - prev_eval_s_) / (next_eval_s_ - prev_eval_s_);
      spot.distance_mm = prev_spot_.distance_mm + f * (next_spot_.distance_mm - prev_spot_.distance_mm);
    }
    correlated_noise_mm_ = phi * correlated_noise_mm_ + innovation * noise_(rng);
    const double white = params_.noise_mm * noise_(rng);
    const double raw = spot.status == DistanceStatus::kValid
                           ? spot.distance_mm + linearity_error_mm(spot.distance_mm) + white +
                                 correlated_noise_mm_
                           : std::nan("");
    // Moving average over the last n raw samples; a missing return anywhere in the window makes
    // the output an error rather than a partial average.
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
      window_failure_ = spot.status;
    } else {
      window_sum_ += raw;
    }
    window_pos_ = (window_pos_ + 1) % n;

    DisplacementSample s;
    s.t_sample = time_from_seconds(t_raw_s);
    s.t_arrival = time_from_seconds(t_raw_s + params_.latency_s);
    if (window_invalid_ > 0 || window_fill_ < n) {
      s.status = window_invalid_ > 0 ? window_failure_ : DistanceStatus::kNoTarget;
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

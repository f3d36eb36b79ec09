#include "lf/core/z_motion_model.h"

#include <cmath>

namespace lf {
namespace {

double interpolate(const std::vector<std::pair<double, double>>& table, double setting) {
  if (table.empty()) return 0.0;
  if (table.size() == 1) return table.front().second * setting / table.front().first;
  std::size_t i = 1;
  while (i + 1 < table.size() && table[i].first < setting) ++i;
  const auto& [s0, v0] = table[i - 1];
  const auto& [s1, v1] = table[i];
  return v0 + (v1 - v0) * (setting - s0) / (s1 - s0);
}

}  // namespace

double ZMotionModel::counts_per_s(std::int64_t setting) const {
  const bool micro = setting <= microstep_max_setting;
  const auto& own = micro ? microstep : fullstep;
  const auto& table = own.empty() ? (micro ? fullstep : microstep) : own;
  return interpolate(table, static_cast<double>(setting));
}

double ZMotionModel::profile_s(double counts, std::int64_t setting) const {
  const double d = std::abs(counts);
  const double v = counts_per_s(setting);
  if (!(v > 0)) return INFINITY;
  // k = 1/a + 1/d: a trapezoid takes d / v + v k / 2, a triangle sqrt(2 d k); only k matters.
  const double k = (accel_counts_per_s2 > 0 ? 1.0 / accel_counts_per_s2 : 0.0) +
                   (decel_counts_per_s2 > 0 ? 1.0 / decel_counts_per_s2 : 0.0);
  if (d >= 0.5 * v * v * k) return d / v + 0.5 * v * k;
  return std::sqrt(2.0 * d * k);
}

double ZMotionModel::arrival_s(double counts, std::int64_t setting, bool stage_moving) const {
  return latency_s + (stage_moving ? pause_s : 0.0) + profile_s(counts, setting);
}

std::int64_t ZMotionModel::setting_for_move(double counts, double time_s, bool stage_moving,
                                            std::int64_t min_setting,
                                            std::int64_t max_setting) const {
  // Speeds need not be monotonic across the step-mode switch, so every setting is tried.
  for (std::int64_t s = min_setting; s <= max_setting; ++s) {
    if (arrival_s(counts, s, stage_moving) <= time_s) return s;
  }
  return max_setting;
}

}  // namespace lf

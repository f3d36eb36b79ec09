#include "lf/core/velocity_law_fit.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace lf {
namespace {

// The target velocities tv with int(tv * 0.75) == printed, as [lo, hi]: 3 tv >= 4 V and
// 3 tv < 4 V + 4. (tv * 0.75 is exact in binary for any tv a log can hold.)
std::pair<std::int64_t, std::int64_t> target_velocity_range(std::int64_t printed) {
  const std::int64_t lo = (4 * printed + 2) / 3;
  const std::int64_t hi = (4 * printed + 6) / 3 - 1;
  return {lo, hi};
}

double adjustment_time_s(const ThesisCompatArithmetic& arithmetic, double x_counts_per_s) {
  // As thesis_compat_speed computes it.
  return std::abs(static_cast<double>(arithmetic.refocus_dist_mm * arithmetic.x_steps_per_mm) /
                  x_counts_per_s);
}

// (a + b * steps) / t_adj must lie in [tv_lo, tv_hi + 1); int() truncates towards zero, so for
// tv_lo = 0 the lower end is -1.
std::pair<double, double> quotient_range(std::int64_t printed) {
  const auto [lo, hi] = target_velocity_range(printed);
  return {lo == 0 ? -1.0 : static_cast<double>(lo), static_cast<double>(hi + 1)};
}

using Polygon = std::vector<std::pair<double, double>>;

// Keeps the part of a convex polygon where a + s * b - c has the sign `keep_above` asks for.
Polygon clip(const Polygon& poly, double s, double c, bool keep_above) {
  auto f = [&](const std::pair<double, double>& p) {
    const double v = p.first + s * p.second - c;
    return keep_above ? v : -v;
  };
  Polygon out;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const auto& p = poly[i];
    const auto& q = poly[(i + 1) % poly.size()];
    const double fp = f(p), fq = f(q);
    if (fp >= 0) out.push_back(p);
    if ((fp >= 0) != (fq >= 0)) {
      const double t = fp / (fp - fq);
      out.emplace_back(p.first + t * (q.first - p.first), p.second + t * (q.second - p.second));
    }
  }
  return out;
}

}  // namespace

int rows_reproduced(const std::vector<LoggedSpeed>& rows, const VelocityLaw& law,
                    const ThesisCompatArithmetic& arithmetic) {
  int n = 0;
  for (const auto& r : rows) {
    const auto speed = thesis_compat_speed(r.steps, law, arithmetic.refocus_dist_mm,
                                           arithmetic.x_steps_per_mm, r.x_counts_per_s);
    n += speed.printed == r.printed;
  }
  return n;
}

std::optional<SpeedInterval> implied_x_counts_per_s(const std::vector<LoggedSpeed>& rows,
                                                    const VelocityLaw& law,
                                                    const ThesisCompatArithmetic& arithmetic) {
  if (rows.empty()) return std::nullopt;
  const double counts = static_cast<double>(arithmetic.refocus_dist_mm * arithmetic.x_steps_per_mm);
  SpeedInterval iv{0.0, std::numeric_limits<double>::infinity()};
  for (const auto& r : rows) {
    const double q = law.a + law.b * static_cast<double>(std::llabs(r.steps));
    if (!(q > 0)) return std::nullopt;  // such a law cannot give a positive speed for this row
    // q / (counts / xsps) in [lo, hi)  <=>  xsps in [lo * counts / q, hi * counts / q).
    const auto [lo, hi] = quotient_range(r.printed);
    iv.lo_counts_per_s = std::max(iv.lo_counts_per_s, std::max(lo, 0.0) * counts / q);
    iv.hi_counts_per_s = std::min(iv.hi_counts_per_s, hi * counts / q);
  }
  if (!(iv.lo_counts_per_s < iv.hi_counts_per_s)) return std::nullopt;
  return iv;
}

LawRegion law_region(const std::vector<LoggedSpeed>& rows,
                     const ThesisCompatArithmetic& arithmetic) {
  // Start from every law a stage could use: |a| below 10^4 settings, 0 < b < 100 settings per
  // count/s; each row then cuts a strip L <= a + b * steps < H out of it.
  Polygon poly = {{-1e4, 0.0}, {1e4, 0.0}, {1e4, 100.0}, {-1e4, 100.0}};
  for (const auto& r : rows) {
    const double t_adj = adjustment_time_s(arithmetic, r.x_counts_per_s);
    const auto [lo, hi] = quotient_range(r.printed);
    const double s = static_cast<double>(std::llabs(r.steps));
    poly = clip(poly, s, lo * t_adj, true);
    poly = clip(poly, s, hi * t_adj, false);
    if (poly.size() < 3) return {};
  }
  LawRegion region;
  region.vertices = poly;
  region.a_min = region.b_min = std::numeric_limits<double>::infinity();
  region.a_max = region.b_max = -std::numeric_limits<double>::infinity();
  double area2 = 0, ca = 0, cb = 0, mean_a = 0, mean_b = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const auto& p = poly[i];
    const auto& q = poly[(i + 1) % poly.size()];
    region.a_min = std::min(region.a_min, p.first);
    region.a_max = std::max(region.a_max, p.first);
    region.b_min = std::min(region.b_min, p.second);
    region.b_max = std::max(region.b_max, p.second);
    const double cross = p.first * q.second - q.first * p.second;
    area2 += cross;
    ca += (p.first + q.first) * cross;
    cb += (p.second + q.second) * cross;
    mean_a += p.first;
    mean_b += p.second;
  }
  const double n = static_cast<double>(poly.size());
  // A sliver too thin for the shoelace formula still has its vertices' mean inside it.
  const bool thin = std::abs(area2) < 1e-300;
  region.centre =
      thin ? VelocityLaw{mean_a / n, mean_b / n} : VelocityLaw{ca / (3 * area2), cb / (3 * area2)};
  return region;
}

double tick_quantised_counts_per_s(std::int64_t blind_area_counts, int ticks,
                                   double tick_period_s) {
  // XAutoFocus: xsps = steps * 1000 / (mPreRunCounter * FOCUS_FRAMERATE), FOCUS_FRAMERATE in ms.
  const double time_spent_ms = ticks * std::round(tick_period_s * 1000);
  return static_cast<double>(blind_area_counts) * 1000 / time_spent_ms;
}

std::optional<LawFit> fit_law_at_tick_quantised_speed(std::vector<LoggedSpeed> rows,
                                                      std::int64_t blind_area_counts,
                                                      double tick_period_s,
                                                      const VelocityLaw& prior,
                                                      const ThesisCompatArithmetic& arithmetic,
                                                      int min_ticks, int max_ticks) {
  std::optional<LawFit> best;
  for (int ticks = std::max(min_ticks, 1); ticks <= max_ticks; ++ticks) {
    const double xsps = tick_quantised_counts_per_s(blind_area_counts, ticks, tick_period_s);
    for (auto& r : rows) r.x_counts_per_s = xsps;
    LawRegion region = law_region(rows, arithmetic);
    if (region.empty()) continue;
    if (!best || std::abs(region.centre.b - prior.b) < std::abs(best->region.centre.b - prior.b)) {
      best = LawFit{ticks, xsps, std::move(region)};
    }
  }
  return best;
}

}  // namespace lf

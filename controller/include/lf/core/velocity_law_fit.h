#pragma once
// What a log of printed refocus speeds says about the velocity law behind them, under the thesis
// code's arithmetic (thesis_compat_speed): V = int(int((a + b * steps) / t_adj) * 0.75) with
// t_adj = refocus_dist_mm * x_steps_per_mm / x_counts_per_s. Each printed V confines
// a + b * steps to an interval, so the logs determine a/b and b * x_counts_per_s only: with the
// X speed fixed, the laws reproducing every row form a convex region of (a, b).
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "lf/core/velocity_law.h"

namespace lf {

/// One logged refocus: the adjustment in whole Z steps and the printed speed value.
struct LoggedSpeed {
  std::int64_t steps = 0;
  std::int64_t printed = 0;
  double x_counts_per_s = 0.0;  ///< the X speed the program held (for the (a, b) region only)
};

/// The thesis code's fixed-point constants (FOCUS_REFOCUS_DIST, FOCUS_XSTEPS_PER_MM).
struct ThesisCompatArithmetic {
  int refocus_dist_mm = 3;
  int x_steps_per_mm = 631;
};

/// Rows whose printed value the law reproduces exactly.
int rows_reproduced(const std::vector<LoggedSpeed>& rows, const VelocityLaw& law,
                    const ThesisCompatArithmetic& arithmetic);

/// [lo, hi) of X counts/s for which `law` reproduces every row; nullopt when no speed does.
struct SpeedInterval {
  double lo_counts_per_s = 0.0;
  double hi_counts_per_s = 0.0;
};
std::optional<SpeedInterval> implied_x_counts_per_s(const std::vector<LoggedSpeed>& rows,
                                                    const VelocityLaw& law,
                                                    const ThesisCompatArithmetic& arithmetic);

/// The (a, b) laws reproducing every row, each row at its own x_counts_per_s.
struct LawRegion {
  std::vector<std::pair<double, double>> vertices;  ///< (a, b), convex polygon; empty: no law
  double a_min = 0.0, a_max = 0.0, b_min = 0.0, b_max = 0.0;
  VelocityLaw centre;  ///< the polygon's area centroid, strictly inside
  bool empty() const { return vertices.size() < 3; }
};
LawRegion law_region(const std::vector<LoggedSpeed>& rows,
                     const ThesisCompatArithmetic& arithmetic);

/// The thesis's tick-quantised pre-run X speed (docs/thesis-method.md defect 8): the blind-area
/// move of blind_area_counts took `ticks` timer ticks of tick_period_s.
double tick_quantised_counts_per_s(std::int64_t blind_area_counts, int ticks, double tick_period_s);

/// A law found from a log alone: X speed fixed at the tick-quantised value, (a, b) the region.
struct LawFit {
  int ticks = 0;
  double x_counts_per_s = 0.0;
  LawRegion region;
};

/// Tries every tick count in [min_ticks, max_ticks]. Since the logs fix only a/b and b * speed,
/// every tick count has a region, scaled; the one chosen lies closest in b to `prior` (the
/// thesis's own velocity calibration), which sets the scale. nullopt when no region exists.
std::optional<LawFit> fit_law_at_tick_quantised_speed(std::vector<LoggedSpeed> rows,
                                                      std::int64_t blind_area_counts,
                                                      double tick_period_s,
                                                      const VelocityLaw& prior,
                                                      const ThesisCompatArithmetic& arithmetic,
                                                      int min_ticks = 5, int max_ticks = 500);

}  // namespace lf

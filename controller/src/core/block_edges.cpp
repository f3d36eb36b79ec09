#include "lf/core/block_edges.h"

#include <algorithm>
#include <cmath>

#include "lf/core/calibration_error.h"
#include "lf/core/line_fit.h"

namespace lf {
namespace {

// One step of the sensor's 12-bit output (RIG.md): a single reading is never better than this
// quantum / sqrt(12), whatever a short fit's residuals say.
constexpr double kReadingFloorMm = 0.0498 / 3.4641;
// A sample is on a plateau when within this fraction of the step from its level.
constexpr double kPlateauFraction = 0.03;
// Runs of fewer samples on one side of the half-step are noise, not a side of an edge.
constexpr std::size_t kMinRunSamples = 3;
// Samples per side used for the local plateau levels beside an edge.
constexpr std::size_t kLevelSamples = 15;

struct Point {
  double x, d, t;
};
struct Run {
  std::size_t begin, end;  ///< [begin, end) into the valid points
  bool near;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::vector<Run> runs_of(const std::vector<Point>& p, double mid_mm) {
  std::vector<Run> runs;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const bool near = p[i].d < mid_mm;
    if (runs.empty() || runs.back().near != near) {
      runs.push_back({i, i + 1, near});
    } else {
      runs.back().end = i + 1;
    }
  }
  // Absorb short runs (noise at a plateau, a stray reading) into their neighbours.
  bool merged = true;
  while (merged && runs.size() > 1) {
    merged = false;
    for (std::size_t k = 0; k < runs.size(); ++k) {
      if (runs[k].end - runs[k].begin >= kMinRunSamples) continue;
      if (k == 0) {
        runs[1].begin = runs[0].begin;
        runs.erase(runs.begin());
      } else if (k + 1 == runs.size()) {
        runs[k - 1].end = runs[k].end;
        runs.pop_back();
      } else {
        runs[k - 1].end = runs[k + 1].end;
        runs.erase(runs.begin() + static_cast<std::ptrdiff_t>(k), runs.begin() +
                                                                      static_cast<std::ptrdiff_t>(k + 2));
      }
      merged = true;
      break;
    }
  }
  return runs;
}

// The plateau level of a run beside an edge: the median of its samples between half and two and
// a half transition widths away from the transition, clear of the blurred corner.
double local_level(const std::vector<Point>& p, const Run& run, double edge_side_x,
                   double width_counts, double global_mm) {
  std::vector<double> d;
  for (std::size_t i = run.begin; i < run.end; ++i) {
    const double gap = std::abs(p[i].x - edge_side_x);
    if (gap >= 0.5 * width_counts && gap <= 2.5 * width_counts) d.push_back(p[i].d);
  }
  return d.size() < kMinRunSamples ? global_mm : median(d);
}

}  // namespace

std::optional<SweepLevels> sweep_levels(const Sweep& sweep, double min_step_mm) {
  std::vector<double> d;
  for (const auto& r : sweep) {
    if (r.valid) d.push_back(r.distance_mm);
  }
  if (d.size() < 2 * kMinRunSamples) return std::nullopt;
  const auto [mn, mx] = std::minmax_element(d.begin(), d.end());
  double lo = *mn, hi = *mx;
  for (int it = 0; it < 100; ++it) {
    const double mid = 0.5 * (lo + hi);
    double s_lo = 0, n_lo = 0, s_hi = 0, n_hi = 0;
    for (double v : d) {
      if (v < mid) {
        s_lo += v;
        n_lo += 1;
      } else {
        s_hi += v;
        n_hi += 1;
      }
    }
    if (n_lo == 0 || n_hi == 0) return std::nullopt;
    const double new_lo = s_lo / n_lo, new_hi = s_hi / n_hi;
    if (new_lo == lo && new_hi == hi) break;
    lo = new_lo;
    hi = new_hi;
  }
  if (hi - lo < min_step_mm) return std::nullopt;
  return SweepLevels{lo, hi};
}

std::vector<EdgeCrossing> locate_edges(const Sweep& sweep, double min_step_mm) {
  const auto levels = sweep_levels(sweep, min_step_mm);
  if (!levels) {
    throw CalibrationError("the laser saw no step of at least " + std::to_string(min_step_mm) +
                           " mm: is the block in the laser's path and within range?");
  }
  std::vector<Point> p;
  for (const auto& r : sweep) {
    if (r.valid) p.push_back({r.x_counts, r.distance_mm, r.t_s});
  }
  const double step_mm = levels->far_mm - levels->near_mm;
  const std::vector<Run> runs = runs_of(p, 0.5 * (levels->near_mm + levels->far_mm));

  std::vector<EdgeCrossing> edges;
  for (std::size_t k = 0; k + 1 < runs.size(); ++k) {
    const Run& a = runs[k];
    const Run& b = runs[k + 1];
    const Run& near_run = a.near ? a : b;
    const Run& far_run = a.near ? b : a;
    EdgeCrossing e;
    e.near_mm = levels->near_mm;
    e.far_mm = levels->far_mm;
    auto fraction = [&](std::size_t i) { return (p[i].d - e.near_mm) / (e.far_mm - e.near_mm); };
    auto in_transition = [&](std::size_t i) {
      const double f = fraction(i);
      return f > kPlateauFraction && f < 1 - kPlateauFraction;
    };
    // The transition: the samples off both plateaus around the boundary; found with the sweep's
    // levels, then again with the levels beside this edge.
    std::size_t first = 0, last = 0;
    auto find_transition = [&] {
      first = a.end - 1;
      last = b.begin;
      while (first > a.begin && in_transition(first - 1)) --first;
      while (last + 1 < b.end && in_transition(last + 1)) ++last;
    };
    find_transition();
    const double width_counts = std::max(std::abs(p[last].x - p[first].x),
                                         std::abs(p[b.begin].x - p[a.end - 1].x));
    const double near_side_x = a.near ? p[first].x : p[last].x;
    const double far_side_x = a.near ? p[last].x : p[first].x;
    e.near_mm = local_level(p, near_run, near_side_x, width_counts, levels->near_mm);
    e.far_mm = local_level(p, far_run, far_side_x, width_counts, levels->far_mm);
    find_transition();
    e.direction = p[b.begin].x >= p[a.end - 1].x ? 1.0 : -1.0;
    e.t_s = p[b.begin].t;
    // Counts from the edge towards the top: behind the sweep if the top came first.
    const double top_side = a.near ? -e.direction : e.direction;
    e.kind = top_side < 0 ? EdgeKind::kShadowed : EdgeKind::kLit;

    auto fit_between = [&](double f_lo, double f_hi) {
      std::vector<double> xs, ds;
      for (std::size_t i = first; i <= last; ++i) {
        const double f = fraction(i);
        if (f >= f_lo && f <= f_hi) {
          xs.push_back(p[i].x);
          ds.push_back(p[i].d);
        }
      }
      return fit_line(xs, ds);
    };
    std::optional<CentredLine> line;
    double level_mm = 0.0;
    if (e.kind == EdgeKind::kShadowed) {
      line = fit_between(0.2, 0.8);
      if (!line || line->n < 2) {
        line = fit_line({p[a.end - 1].x, p[b.begin].x}, {p[a.end - 1].d, p[b.begin].d});
      }
      level_mm = 0.5 * (e.near_mm + e.far_mm);
    } else {
      line = fit_between(0.3, 0.7);
      if (!line || line->n < 3) line = fit_between(0.1, 0.9);
      level_mm = e.near_mm;
      if (line) e.ramp_mm_per_count = line->slope;
    }
    if (!line || line->slope == 0.0) continue;
    e.x_counts.value = line->x_at(level_mm);
    e.x_counts.uncertainty = line->x_at_stderr(level_mm, kReadingFloorMm);
    edges.push_back(e);
  }
  return edges;
}

}  // namespace lf

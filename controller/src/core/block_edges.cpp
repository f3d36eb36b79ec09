#include "lf/core/block_edges.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "lf/core/calibration_error.h"
#include "lf/core/line_fit.h"
#include "lf/core/mixed_rise_fit.h"

namespace lf {
namespace {

// One step of the sensor's 12-bit output (docs/rig.md): a single reading is never better than this
// quantum / sqrt(12), whatever a short fit's residuals say.
constexpr double kReadingFloorMm = 0.0498 / 3.4641;
// A sample is on a plateau when within this fraction of the step from its level.
constexpr double kPlateauFraction = 0.03;
// Runs of fewer samples on one side of the half-step are noise, not a side of an edge.
constexpr std::size_t kMinRunSamples = 3;

// A hidden wall's edge: where the reading first leaves the top by this fraction of the step, and
// the uncertainty of the edge placed from it, as a fraction of its distance to the failure.
constexpr double kOnsetFraction = 0.025;
constexpr double kHiddenWallUncertainty = 0.1;
// A shadowed end's climb is fitted over the readings this many spot sigmas either side of it.
constexpr double kMixedFitSigmas = 4.0;
// Readings this long either side of a crossing give the speed the stage crossed it at.
constexpr double kSpeedWindowS = 0.3;

struct Point {
  double x, d, t;
  std::size_t index;  ///< into the sweep
};
struct Run {
  std::size_t begin, end;  ///< [begin, end) into the valid points
  bool near;
};

// Mean of the middle 60 %: robust to a stray reading, and finer than the output's quantum since
// the noise dithers it.
double trimmed_mean(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t cut = v.size() / 5;
  double sum = 0;
  for (std::size_t i = cut; i < v.size() - cut; ++i) sum += v[i];
  return sum / static_cast<double>(v.size() - 2 * cut);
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
        runs.erase(runs.begin() + static_cast<std::ptrdiff_t>(k),
                   runs.begin() + static_cast<std::ptrdiff_t>(k + 2));
      }
      merged = true;
      break;
    }
  }
  return runs;
}

// The plateau level of a run beside an edge: the trimmed mean of its samples between half and two
// and a half transition widths away from the transition, clear of the blurred corner.
double local_level(const std::vector<Point>& p, const Run& run, double edge_side_x,
                   double width_counts, double global_mm) {
  std::vector<double> d;
  for (std::size_t i = run.begin; i < run.end; ++i) {
    const double gap = std::abs(p[i].x - edge_side_x);
    if (gap >= 0.5 * width_counts && gap <= 2.5 * width_counts) d.push_back(p[i].d);
  }
  return d.size() < kMinRunSamples ? global_mm : trimmed_mean(d);
}

// A lit wall the receiver cannot see (tilt below the triangulation angle): the reading drifts off
// the top as the spot passes the corner, then the return fails. The edge is taken half-way
// between where the reading leaves the top (kOnsetFraction of the step) and where the readings
// fail, both on the top's side; the two lie about a spot radius either side of the corner.
std::optional<Estimate> hidden_wall_edge(const Sweep& sweep, const std::vector<Point>& p,
                                         const Run& a, const Run& b, EdgeCrossing& e) {
  const Run& top = a.near ? a : b;
  const auto f = [&](std::size_t i) { return (p[i].d - e.near_mm) / (e.far_mm - e.near_mm); };
  // Walk from the top's plateau towards the gap, in whichever order the sweep met them.
  const bool forward = a.near;
  std::optional<double> onset;
  const std::size_t n = top.end - top.begin;
  std::size_t prev = forward ? top.begin : top.end - 1;
  for (std::size_t k = 1; k < n; ++k) {
    const std::size_t i = forward ? top.begin + k : top.end - 1 - k;
    if (f(prev) < kOnsetFraction && f(i) >= kOnsetFraction) {
      const double w = (kOnsetFraction - f(prev)) / (f(i) - f(prev));
      if (!onset) onset = p[prev].x + w * (p[i].x - p[prev].x);
    }
    prev = i;
  }
  const std::size_t edge_valid = prev;  // the top's last valid reading before the gap
  std::optional<double> gap;
  const std::size_t j = p[edge_valid].index;
  if (forward) {
    if (j + 1 < sweep.size() && !sweep[j + 1].valid)
      gap = 0.5 * (p[edge_valid].x + sweep[j + 1].x_counts);
  } else if (j > 0 && !sweep[j - 1].valid) {
    gap = 0.5 * (p[edge_valid].x + sweep[j - 1].x_counts);
  }
  if (!onset || !gap) return std::nullopt;
  e.onset_counts = *onset;
  e.gap_counts = *gap;
  // Good to about a tenth of their distance (the spot's profile and the receiver's view of the
  // corner decide where exactly the corner lies between them): a systematic uncertainty.
  return Estimate{0.5 * (*onset + *gap), kHiddenWallUncertainty * std::abs(*gap - *onset)};
}

// A shadowed end whose top and table reflect the laser differently: the reading passes half the
// step off the edge, towards the darker side (mixed_rise_fit.h; wood on the grey table moves it
// some 0.16 mm, 0.3 % of a 50 mm block). The climb's shape tells the ratio and the edge, fitted
// over the readings within kMixedFitSigmas spot sigmas of half-way (the flats on both sides
// included), with u in counts (the fit's bounds are relative to the sigma guessed, so u's unit
// is free). Kept if the fit holds and the edge is within a sigma of half-way (the fit's largest
// ratio, 4, moves it 0.84 sigma); else half-way stands and e is left as it is.
void place_by_reflectance(const std::vector<Point>& p, double slope_mm_per_count, double top_side,
                          EdgeCrossing& e) {
  const double half_way = e.half_way_counts.value;
  const double step_mm = e.far_mm - e.near_mm;
  // A Gaussian spot's climb is 1 / (sigma sqrt(2 pi)) of the step per unit at half-way.
  const double sigma_counts =
      std::abs(step_mm / slope_mm_per_count) / std::sqrt(2.0 * std::numbers::pi);
  std::vector<double> u, height_mm;
  for (const Point& q : p) {
    const double from_half = (q.x - half_way) * top_side;  // towards the top
    if (std::abs(from_half) > kMixedFitSigmas * sigma_counts) continue;
    u.push_back(from_half);
    height_mm.push_back(-q.d);  // the top is the nearer reading
  }
  const auto fit =
      fit_mixed_rise(u, height_mm, {0.0, -e.far_mm, -e.near_mm, sigma_counts, kReadingFloorMm});
  if (!fit || std::abs(fit->edge_mm) > fit->sigma_mm) return;
  e.x_counts = {half_way + fit->edge_mm * top_side, fit->edge_stderr_mm};
  e.reflectance_fitted = true;
  e.reflectance_ratio = fit->reflectance_ratio;
}

std::vector<Point> valid_points(const Sweep& sweep) {
  std::vector<Point> p;
  for (std::size_t i = 0; i < sweep.size(); ++i) {
    const TaggedReading& r = sweep[i];
    if (r.valid) p.push_back({r.x_counts, r.distance_mm, r.t_s, i});
  }
  return p;
}

// Where a reading lies on the edge's step: 0 at the top's level, 1 at the table's.
double step_fraction(const Point& q, const EdgeCrossing& e) {
  return (q.d - e.near_mm) / (e.far_mm - e.near_mm);
}

struct Transition {
  std::size_t first, last;  ///< [first, last] into the valid points
};

// The samples off both plateaus (at e's levels) around the boundary between runs a and b.
Transition transition_between(const std::vector<Point>& p, const Run& a, const Run& b,
                              const EdgeCrossing& e) {
  auto in_transition = [&](std::size_t i) {
    const double f = step_fraction(p[i], e);
    return f > kPlateauFraction && f < 1 - kPlateauFraction;
  };
  Transition t{a.end - 1, b.begin};
  while (t.first > a.begin && in_transition(t.first - 1)) --t.first;
  while (t.last + 1 < b.end && in_transition(t.last + 1)) ++t.last;
  return t;
}

// The levels beside the edge between runs a and b, its direction and time, into e; returns its
// transition. The transition is found with the sweep's levels, then again with the levels beside
// this edge.
Transition measure_crossing(const std::vector<Point>& p, const Run& a, const Run& b,
                            const SweepLevels& levels, EdgeCrossing& e) {
  const Run& near_run = a.near ? a : b;
  const Run& far_run = a.near ? b : a;
  e.near_mm = levels.near_mm;
  e.far_mm = levels.far_mm;
  Transition t = transition_between(p, a, b, e);
  const double width_counts =
      std::max(std::abs(p[t.last].x - p[t.first].x), std::abs(p[b.begin].x - p[a.end - 1].x));
  const double near_side_x = a.near ? p[t.first].x : p[t.last].x;
  const double far_side_x = a.near ? p[t.last].x : p[t.first].x;
  e.near_mm = local_level(p, near_run, near_side_x, width_counts, levels.near_mm);
  e.far_mm = local_level(p, far_run, far_side_x, width_counts, levels.far_mm);
  t = transition_between(p, a, b, e);
  e.direction = p[b.begin].x >= p[a.end - 1].x ? 1.0 : -1.0;
  e.t_s = p[b.begin].t;
  return t;
}

// A line through the transition's samples between the fractions f_lo and f_hi of the step.
std::optional<CentredLine> fit_between(const std::vector<Point>& p, const Transition& t,
                                       const EdgeCrossing& e, double f_lo, double f_hi) {
  std::vector<double> xs, ds;
  for (std::size_t i = t.first; i <= t.last; ++i) {
    const double f = step_fraction(p[i], e);
    if (f >= f_lo && f <= f_hi) {
      xs.push_back(p[i].x);
      ds.push_back(p[i].d);
    }
  }
  return fit_line(xs, ds);
}

// A shadowed edge's climb: its middle, else the two readings either side of the boundary.
std::optional<CentredLine> shadowed_climb(const std::vector<Point>& p, const Run& a, const Run& b,
                                          const Transition& t, const EdgeCrossing& e) {
  auto line = fit_between(p, t, e, 0.2, 0.8);
  if (!line || line->n < 2) {
    line = fit_line({p[a.end - 1].x, p[b.begin].x}, {p[a.end - 1].d, p[b.begin].d});
  }
  return line;
}

// A lit edge's ramp: its straight middle, wider if that holds too few readings.
std::optional<CentredLine> lit_ramp(const std::vector<Point>& p, const Transition& t,
                                    const EdgeCrossing& e) {
  auto line = fit_between(p, t, e, 0.3, 0.7);
  if (!line || line->n < 3) line = fit_between(p, t, e, 0.1, 0.9);
  return line;
}

// Whether a reading failed between the transition's first and last samples.
bool readings_fail_within(const Sweep& sweep, const std::vector<Point>& p, const Transition& t) {
  bool hidden = false;
  for (std::size_t i = p[t.first].index; i <= p[t.last].index && !hidden; ++i) {
    hidden = !sweep[i].valid;
  }
  return hidden;
}

// The edge between runs a and b; nullopt where it cannot be placed.
std::optional<EdgeCrossing> locate_edge(const Sweep& sweep, const std::vector<Point>& p,
                                        const Run& a, const Run& b, const SweepLevels& levels,
                                        ShadowedEdge shadowed) {
  EdgeCrossing e;
  const Transition t = measure_crossing(p, a, b, levels, e);
  // Counts from the edge towards the top: behind the sweep if the top came first.
  const double top_side = a.near ? -e.direction : e.direction;
  e.kind = top_side < 0 ? EdgeKind::kShadowed : EdgeKind::kLit;
  if (e.kind == EdgeKind::kLit && readings_fail_within(sweep, p, t)) {
    const auto x = hidden_wall_edge(sweep, p, a, b, e);
    if (!x) return std::nullopt;
    e.wall_hidden = true;
    e.x_counts = *x;
    return e;
  }
  std::optional<CentredLine> line;
  double level_mm = 0.0;
  if (e.kind == EdgeKind::kShadowed) {
    line = shadowed_climb(p, a, b, t, e);
    level_mm = 0.5 * (e.near_mm + e.far_mm);
  } else {
    line = lit_ramp(p, t, e);
    level_mm = e.near_mm;
    if (line) e.ramp_mm_per_count = line->slope;
  }
  if (!line || line->slope == 0.0) return std::nullopt;
  e.x_counts.value = line->x_at(level_mm);
  e.x_counts.uncertainty = line->x_at_stderr(level_mm, kReadingFloorMm);
  if (e.kind == EdgeKind::kShadowed) {
    e.half_way_counts = e.x_counts;
    if (shadowed == ShadowedEdge::kReflectanceFitted) {
      place_by_reflectance(p, line->slope, top_side, e);
    }
  }
  return e;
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

std::vector<EdgeCrossing> locate_edges(const Sweep& sweep, double min_step_mm,
                                       ShadowedEdge shadowed) {
  const auto levels = sweep_levels(sweep, min_step_mm);
  if (!levels) {
    throw CalibrationError("the laser saw no step of at least " + std::to_string(min_step_mm) +
                           " mm: is the block in the laser's path and within range?");
  }
  const std::vector<Point> p = valid_points(sweep);
  const std::vector<Run> runs = runs_of(p, 0.5 * (levels->near_mm + levels->far_mm));
  std::vector<EdgeCrossing> edges;
  for (std::size_t k = 0; k + 1 < runs.size(); ++k) {
    if (auto e = locate_edge(sweep, p, runs[k], runs[k + 1], *levels, shadowed)) {
      edges.push_back(*e);
    }
  }
  return edges;
}

double sweep_speed_counts_per_s(const Sweep& sweep, double t_s) {
  std::vector<double> ts, xs;
  for (const auto& r : sweep) {
    if (std::abs(r.t_s - t_s) <= kSpeedWindowS) {
      ts.push_back(r.t_s);
      xs.push_back(r.x_counts);
    }
  }
  const auto line = fit_line(ts, xs);
  if (!line) throw CalibrationError("too few readings around an edge to measure the X speed");
  return line->slope;
}

DelayFreeEdge delay_free_edge(const EdgeCrossing& a, double speed_a_counts_per_s,
                              const EdgeCrossing& b, double speed_b_counts_per_s) {
  const double ua = speed_a_counts_per_s, ub = speed_b_counts_per_s;
  if (!(ua * ub < 0)) {
    throw CalibrationError("the stage did not cross the edge in opposite directions");
  }
  // x = edge + u * delay for each crossing's signed speed u.
  const double wa = -ub / (ua - ub), wb = ua / (ua - ub);
  DelayFreeEdge out;
  out.x_counts.value = wa * a.x_counts.value + wb * b.x_counts.value;
  out.x_counts.uncertainty = std::hypot(wa * a.x_counts.uncertainty, wb * b.x_counts.uncertainty);
  out.delay_s.value = (a.x_counts.value - b.x_counts.value) / (ua - ub);
  out.delay_s.uncertainty =
      std::hypot(a.x_counts.uncertainty, b.x_counts.uncertainty) / std::abs(ua - ub);
  return out;
}

}  // namespace lf

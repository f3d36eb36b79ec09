#include "lf/core/z_trajectory_planner.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "lf/core/move_profile.h"

namespace lf {
namespace {

// Miss counts at or above this are unreachable states, compared as counts.
constexpr std::int64_t kMaxMisses = std::numeric_limits<std::int64_t>::max() / 8;

// Misses first, then the sum of squares; or, with a cost per miss, their weighted sum.
struct Cost {
  std::int64_t misses = 0;
  double sq_mm2 = 0.0;
  Cost& operator+=(const Cost& o) {
    misses += o.misses;
    sq_mm2 += o.sq_mm2;
    return *this;
  }
};
Cost operator+(Cost a, const Cost& b) { return a += b; }
bool better(const Cost& a, const Cost& b, double miss_cost_mm2) {
  if (miss_cost_mm2 > 0.0 && a.misses != b.misses && a.misses < kMaxMisses &&
      b.misses < kMaxMisses) {
    return static_cast<double>(a.misses - b.misses) * miss_cost_mm2 < b.sq_mm2 - a.sq_mm2;
  }
  return a.misses < b.misses || (a.misses == b.misses && a.sq_mm2 < b.sq_mm2);
}
constexpr Cost kUnreachable{std::numeric_limits<std::int64_t>::max() / 4, 0.0};
bool reachable(const Cost& c) { return c.misses < kUnreachable.misses; }

// Arrival offsets from the surface, in units of the DOF.
constexpr std::array<double, 9> kOffsetsDof{0.0, 0.25, -0.25, 0.5, -0.5, 0.75, -0.75, 0.95, -0.95};
// Surface heights within this time of a knot bound the rest heights searched there.
constexpr double kWindowHalfS = 1.0;
constexpr double kWindowPadMm = 0.5;

// Move durations always tried, in knots; the other durations only as the earliest arrival.
bool tried_duration(int knots) {
  if (knots <= 8) return true;
  if (knots <= 16) return knots % 2 == 0;
  if (knots <= 32) return knots % 4 == 0;
  return knots % 8 == 0;
}

struct Choice {
  int next_knot = -1;  ///< -1: end of the plan
  int next_j = 0;
  std::int64_t setting = 0;  ///< 0 for a hold
};

class Planner {
 public:
  Planner(std::span<const PlanLine> lines, const PlanStage& stage, const PlanParams& params)
      : lines_(lines), stage_(stage), p_(params) {}

  ZPlan run();

 private:
  double z_of(int j) const { return stage_.z0_mm + j * p_.z_step_mm; }
  double knot_s(int k) const { return p_.first_move_s + k * p_.knot_period_s; }
  Cost line_cost(std::size_t i, double z_mm) const {
    const double d = std::abs(z_mm - lines_[i].surface_mm);
    return {d <= p_.dof_mm ? 0 : 1, d * d};
  }
  Cost hold_cost(std::size_t from, std::size_t to, double z_mm) const {
    Cost c;
    for (std::size_t i = from; i < to; ++i) c += line_cost(i, z_mm);
    return c;
  }
  bool in_window(int k, int j) const { return j >= lo_[k] && j <= hi_[k]; }
  Cost& value(int k, int j) { return value_[k][static_cast<std::size_t>(j - lo_[k])]; }
  Choice& choice(int k, int j) { return choice_[k][static_cast<std::size_t>(j - lo_[k])]; }
  /// Index into stage_.speed_mm_s of the slowest setting that covers distance_mm in time_s using
  /// settings up to max_index; -1 if none does.
  int slowest_in_time(double distance_mm, double time_s, int max_index) const;
  /// The same from the table: a move of `steps` z steps in `knots` knot periods.
  int slowest(int steps, int knots) const {
    return slowest_[static_cast<std::size_t>(steps) * static_cast<std::size_t>(max_knots_ + 1) +
                    static_cast<std::size_t>(knots)];
  }
  void setup();
  void tabulate_settings();
  void solve_knot(int k);

  std::span<const PlanLine> lines_;
  const PlanStage& stage_;
  PlanParams p_;
  int knots_ = 0;
  std::vector<std::size_t> begin_;  ///< first line at or after each knot; begin_[knots_] = size
  std::vector<double> surface_at_knot_mm_;
  std::vector<int> lo_, hi_;
  std::vector<std::vector<Cost>> value_;
  std::vector<std::vector<Choice>> choice_;
  int full_index_ = 0;        ///< fastest setting allowed
  int vibration_index_ = 0;   ///< fastest setting allowed for long moves
  int max_knots_ = 0;         ///< longest move, in knot periods
  std::vector<int> slowest_;  ///< [steps][knots]: slowest_in_time for every move the search tries
  std::vector<int> arrived_scratch_;
};

int Planner::slowest_in_time(double distance_mm, double time_s, int max_index) const {
  const auto& v = stage_.speed_mm_s;
  auto fits = [&](int i) {
    return MoveProfile::duration_s(distance_mm, v[static_cast<std::size_t>(i)], stage_.accel_mm_s2,
                                   stage_.decel_mm_s2) <= time_s;
  };
  if (max_index < 0 || !fits(max_index)) return -1;
  int lo = 0, hi = max_index;  // fits(hi) holds
  while (lo < hi) {
    const int mid = lo + (hi - lo) / 2;
    if (fits(mid)) {
      hi = mid;
    } else {
      lo = mid + 1;
    }
  }
  return hi;
}

void Planner::setup() {
  const double last_s = lines_.back().t_s;
  knots_ = std::max(1, static_cast<int>(std::ceil((last_s - p_.first_move_s) / p_.knot_period_s)));
  begin_.assign(static_cast<std::size_t>(knots_) + 2, lines_.size());
  std::size_t i = 0;
  for (int k = 0; k <= knots_; ++k) {
    while (i < lines_.size() && lines_[i].t_s < knot_s(k)) ++i;
    begin_[static_cast<std::size_t>(k)] = i;
  }
  surface_at_knot_mm_.resize(static_cast<std::size_t>(knots_) + 1);
  lo_.resize(surface_at_knot_mm_.size());
  hi_.resize(surface_at_knot_mm_.size());
  std::size_t a = 0, b = 0;
  for (int k = 0; k <= knots_; ++k) {
    const auto ku = static_cast<std::size_t>(k);
    surface_at_knot_mm_[ku] = lines_[std::min(begin_[ku], lines_.size() - 1)].surface_mm;
    while (a < lines_.size() && lines_[a].t_s < knot_s(k) - kWindowHalfS) ++a;
    while (b < lines_.size() && lines_[b].t_s <= knot_s(k) + kWindowHalfS) ++b;
    double low = surface_at_knot_mm_[ku], high = low;
    for (std::size_t n = a; n < b; ++n) {
      low = std::min(low, lines_[n].surface_mm);
      high = std::max(high, lines_[n].surface_mm);
    }
    const double z_lo = std::max(stage_.z_min_mm, low - p_.dof_mm - kWindowPadMm);
    const double z_hi = std::min(stage_.z_max_mm, high + p_.dof_mm + kWindowPadMm);
    lo_[ku] = static_cast<int>(std::ceil((z_lo - stage_.z0_mm) / p_.z_step_mm));
    hi_[ku] = static_cast<int>(std::floor((z_hi - stage_.z0_mm) / p_.z_step_mm));
    if (k == 0 || p_.start_height_always_allowed) {  // the stage starts where it is
      lo_[ku] = std::min(lo_[ku], 0);
      hi_[ku] = std::max(hi_[ku], 0);
    }
    if (hi_[ku] < lo_[ku]) hi_[ku] = lo_[ku] - 1;  // empty
    value_.emplace_back(static_cast<std::size_t>(hi_[ku] - lo_[ku] + 1), kUnreachable);
    choice_.emplace_back(static_cast<std::size_t>(hi_[ku] - lo_[ku] + 1));
  }
  const int settings = static_cast<int>(stage_.speed_mm_s.size());
  full_index_ = settings - 1;
  vibration_index_ = full_index_;
  if (p_.no_vibration_artifacts) {
    vibration_index_ = std::min<int>(
        full_index_, static_cast<int>(p_.vibration_above_setting - stage_.setting_min));
  }
}

void Planner::tabulate_settings() {
  max_knots_ = std::max(1, static_cast<int>(p_.max_move_s / p_.knot_period_s + 1e-9));
  int max_steps = 0;
  for (std::size_t k = 0; k < lo_.size(); ++k) {
    max_steps = std::max({max_steps, hi_[k] - lo_[k], std::abs(hi_[k]), std::abs(lo_[k])});
  }
  // Any two rest heights are at most the span of all windows apart.
  const int span =
      *std::max_element(hi_.begin(), hi_.end()) - *std::min_element(lo_.begin(), lo_.end());
  max_steps = std::max(max_steps, span);
  slowest_.assign(
      static_cast<std::size_t>(max_steps + 1) * static_cast<std::size_t>(max_knots_ + 1), -1);
  for (int d = 1; d <= max_steps; ++d) {
    const double distance = d * p_.z_step_mm;
    const int fastest = distance > p_.vibration_free_move_mm ? vibration_index_ : full_index_;
    for (int m = 1; m <= max_knots_; ++m) {
      const int idx = slowest_in_time(distance, m * p_.knot_period_s - p_.settle_margin_s, fastest);
      slowest_[static_cast<std::size_t>(d) * static_cast<std::size_t>(max_knots_ + 1) +
               static_cast<std::size_t>(m)] = idx;
    }
  }
}

void Planner::solve_knot(int k) {
  const auto ku = static_cast<std::size_t>(k);
  const std::size_t from = begin_[ku];
  const int max_knots = std::min(knots_ - k, max_knots_);
  for (int j = lo_[ku]; j <= hi_[ku]; ++j) {
    const double z = z_of(j);
    Cost best = kUnreachable;
    Choice pick;
    if (k == knots_) {
      best = hold_cost(from, lines_.size(), z);
    } else if (in_window(k + 1, j) && reachable(value(k + 1, j))) {
      best = hold_cost(from, begin_[ku + 1], z) + value(k + 1, j);
      pick = {k + 1, j, 0};
    } else {
      // A height the search leaves behind here: staying at it to the end, which beats heading
      // for a surface the stage cannot reach before the scan ends (a drop near its end).
      best = hold_cost(from, lines_.size(), z);
    }
    // Or heading for the last surface at the fastest setting allowed and being cut off by the
    // end: the stretch that no move can reach in time is then at least nearer to focus.
    for (const double offset : kOffsetsDof) {
      const double target_mm =
          surface_at_knot_mm_[static_cast<std::size_t>(knots_)] + offset * p_.dof_mm;
      const int jb = static_cast<int>(std::lround((target_mm - stage_.z0_mm) / p_.z_step_mm));
      if (jb == j || z_of(jb) < stage_.z_min_mm || z_of(jb) > stage_.z_max_mm) continue;
      const double distance = std::abs(jb - j) * p_.z_step_mm;
      const int idx = distance > p_.vibration_free_move_mm ? vibration_index_ : full_index_;
      if (idx < 0) continue;
      const MoveProfile move(distance, stage_.speed_mm_s[static_cast<std::size_t>(idx)],
                             stage_.accel_mm_s2, stage_.decel_mm_s2);
      if (knot_s(k) + move.duration_s() <= lines_.back().t_s) continue;  // a complete move
      const double sign = jb > j ? 1.0 : -1.0;
      Cost c;
      c.sq_mm2 = p_.move_cost_mm2;
      for (std::size_t i = from; i < lines_.size() && better(c, best, p_.miss_cost_mm2); ++i) {
        c += line_cost(i, z + sign * move.position_mm(lines_[i].t_s - knot_s(k)));
      }
      if (better(c, best, p_.miss_cost_mm2)) {
        best = c;
        pick = {-1, jb, stage_.setting_min + idx};
      }
    }
    // Targets already reached by some shorter move: a duration outside the tried set is only
    // worth trying as the earliest arrival at a target.
    std::vector<int>& arrived = arrived_scratch_;
    arrived.clear();
    for (int m = 1; m <= max_knots; ++m) {
      const int kk = k + m;
      const auto kku = static_cast<std::size_t>(kk);
      std::array<int, kOffsetsDof.size()> tried{};
      std::size_t n_tried = 0;
      for (std::size_t o = 0; o < kOffsetsDof.size(); ++o) {
        const double target = surface_at_knot_mm_[kku] + kOffsetsDof[o] * p_.dof_mm;
        const int jb = static_cast<int>(std::lround((target - stage_.z0_mm) / p_.z_step_mm));
        if (jb == j || !in_window(kk, jb) || !reachable(value(kk, jb))) continue;
        if (std::find(tried.begin(), tried.begin() + n_tried, jb) != tried.begin() + n_tried) {
          continue;
        }
        const int idx = slowest(std::abs(jb - j), m);
        if (idx < 0) continue;
        const double distance = std::abs(jb - j) * p_.z_step_mm;
        const bool seen = std::find(arrived.begin(), arrived.end(), jb) != arrived.end();
        if (!tried_duration(m) && seen) continue;
        if (!seen) arrived.push_back(jb);
        tried[n_tried++] = jb;
        const MoveProfile move(distance, stage_.speed_mm_s[static_cast<std::size_t>(idx)],
                               stage_.accel_mm_s2, stage_.decel_mm_s2);
        const double sign = jb > j ? 1.0 : -1.0;
        const double start_s = knot_s(k);
        Cost c = value(kk, jb);
        c.sq_mm2 += p_.move_cost_mm2;
        for (std::size_t i = from; i < begin_[kku] && better(c, best, p_.miss_cost_mm2); ++i) {
          c += line_cost(i, z + sign * move.position_mm(lines_[i].t_s - start_s));
        }
        if (better(c, best, p_.miss_cost_mm2)) {
          best = c;
          pick = {kk, jb, stage_.setting_min + idx};
        }
      }
    }
    value(k, j) = best;
    choice(k, j) = pick;
  }
}

ZPlan Planner::run() {
  setup();
  tabulate_settings();
  for (int k = knots_; k >= 0; --k) solve_knot(k);
  ZPlan plan;
  // Lines before the first knot are taken at the start height whatever the plan.
  const Cost before = hold_cost(0, begin_[0], stage_.z0_mm);
  const Cost total = before + value(0, 0);
  plan.out_of_dof_lines = total.misses;
  plan.sum_sq_defocus_mm2 = total.sq_mm2;
  int k = 0, j = 0;
  while (k < knots_) {
    const Choice c = choice(k, j);
    if (c.setting != 0) plan.moves.push_back({knot_s(k), c.setting, z_of(c.next_j)});
    if (c.next_knot < 0) break;
    k = c.next_knot;
    j = c.next_j;
  }
  return plan;
}

}  // namespace

ZPlan plan_z_trajectory(std::span<const PlanLine> lines, const PlanStage& stage,
                        const PlanParams& params) {
  if (stage.speed_mm_s.empty()) throw std::invalid_argument("plan_z_trajectory: no speed settings");
  if (!(params.knot_period_s > 0) || !(params.z_step_mm > 0) || !(params.dof_mm > 0) ||
      !(params.max_move_s >= params.knot_period_s) || !(stage.accel_mm_s2 > 0) ||
      !(stage.decel_mm_s2 > 0)) {
    throw std::invalid_argument("plan_z_trajectory: knot period, z step, dof, rates must be > 0");
  }
  if (!(params.miss_cost_mm2 >= 0)) {
    throw std::invalid_argument("plan_z_trajectory: the cost per missed line must be >= 0");
  }
  if (lines.empty()) return {};
  return Planner(lines, stage, params).run();
}

double planned_focal_mm(const ZPlan& plan, const PlanStage& stage, double t_s) {
  double z = stage.z0_mm;
  for (const auto& m : plan.moves) {
    if (t_s <= m.start_s) return z;
    const auto idx = static_cast<std::size_t>(m.setting - stage.setting_min);
    const MoveProfile move(std::abs(m.target_mm - z), stage.speed_mm_s.at(idx), stage.accel_mm_s2,
                           stage.decel_mm_s2);
    if (t_s < m.start_s + move.duration_s()) {
      return z + (m.target_mm > z ? 1.0 : -1.0) * move.position_mm(t_s - m.start_s);
    }
    z = m.target_mm;
  }
  return z;
}

}  // namespace lf

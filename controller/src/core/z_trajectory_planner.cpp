#include "lf/core/z_trajectory_planner.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "lf/core/move_profile.h"
#include "lf/core/z_move_table.h"
#include "z_plan_cost.h"

namespace lf {
namespace {

using z_plan::better;
using z_plan::Cost;
using z_plan::kMaxMisses;
using z_plan::kUnreachable;
using z_plan::reachable;
using z_plan::recheck_sq_mm2;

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
  Planner(std::span<const PlanLine> lines, const PlanStage& stage, const PlanParams& params,
          ZMoveTables& tables)
      : lines_(lines), stage_(stage), p_(params), tables_(tables) {}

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
  /// The rest height offset o puts a move arriving at knot k on.
  int target_j(int k, std::size_t o) const {
    const double target_mm =
        surface_at_knot_mm_[static_cast<std::size_t>(k)] + kOffsetsDof[o] * p_.dof_mm;
    return static_cast<int>(std::lround((target_mm - stage_.z0_mm) / p_.z_step_mm));
  }
  /// Marks the heights of each window the stage can be at: its start and the targets of moves
  /// arriving at that knot or before. The others are never reached by any chain and not solved.
  void mark_reachable();
  bool may_rest_at(int k, int j) const {
    return reach_[static_cast<std::size_t>(k)][static_cast<std::size_t>(j - lo_[k])] != 0;
  }
  Cost& value(int k, int j) { return value_[k][static_cast<std::size_t>(j - lo_[k])]; }
  const Cost& value_at(int k, int j) const {
    return value_[static_cast<std::size_t>(k)][static_cast<std::size_t>(j - lo_[k])];
  }
  Choice& choice(int k, int j) { return choice_[k][static_cast<std::size_t>(j - lo_[k])]; }
  /// Adds to c the lines [from, until) along move, started at the knot being solved from z_mm
  /// (sign: its direction), and tells whether the sum is better than best. The sum is cut short
  /// once it is not, as lines only add to it.
  bool scores_better(Cost& c, const Cost& best, std::size_t from, std::size_t until, double z_mm,
                     double sign, const MoveProfile& move) const;
  void setup();
  /// The move table, the targets' storage and the ending towards the last surface.
  void tabulate();
  /// The distinct rest heights at knot k that a move may end on, once k is solved.
  void collect_targets(int k);
  /// The best way on from rest at height j at knot k: holding to the next knot (or to the end),
  /// then better ones among the moves cut off by the end and the complete moves.
  struct Best {
    Cost cost = kUnreachable;
    Choice pick;
  };
  Best best_hold(int k, int j) const;
  void try_end_moves(int k, int j, Best& best) const;
  void try_moves(int k, int j, Best& best);
  void solve_knot(int k);

  std::span<const PlanLine> lines_;
  const PlanStage& stage_;
  PlanParams p_;
  ZMoveTables& tables_;
  /// The moves tried (slowest setting in time) and towards the last surface (fastest allowed).
  const ZMoveTable* moves_ = nullptr;
  int max_knots_ = 0;  ///< longest move, in knot periods
  int knots_ = 0;
  std::vector<std::size_t> begin_;  ///< first line at or after each knot; begin_[knots_] = size
  std::vector<double> surface_at_knot_mm_;
  std::vector<int> lo_, hi_;
  std::vector<std::vector<Cost>> value_;
  std::vector<std::vector<Choice>> choice_;
  std::vector<std::vector<std::uint8_t>> reach_;  ///< per knot and window height: may_rest_at
  /// The rest heights towards the last surface (one per offset), and whether the travel has them.
  std::array<int, kOffsetsDof.size()> end_j_{};
  std::array<bool, kOffsetsDof.size()> end_j_allowed_{};
  /// Per knot, the targets a move ending there tries: the offsets' heights in the window and
  /// reachable, each once, in the offsets' order, with their values. They depend on the knot only,
  /// not on where a move starts.
  struct Target {
    int j = 0;
    Cost value;
  };
  std::vector<std::array<Target, kOffsetsDof.size()>> targets_;
  std::vector<std::uint8_t> n_targets_;
  /// The knot being solved: each line's time after it (from its first line on).
  std::vector<double> since_knot_s_;
  /// Targets already reached by a shorter move from the rest height being solved: marked with
  /// that height's stamp, indexed from the lowest rest height of all windows.
  std::vector<std::uint32_t> arrived_stamp_;
  std::uint32_t stamp_ = 0;
  int lowest_j_ = 0;
};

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
}

void Planner::tabulate() {
  int max_steps = 0;
  for (std::size_t k = 0; k < lo_.size(); ++k) {
    max_steps = std::max({max_steps, hi_[k] - lo_[k], std::abs(hi_[k]), std::abs(lo_[k])});
  }
  // Any two rest heights are at most the span of all windows apart.
  const int span =
      *std::max_element(hi_.begin(), hi_.end()) - *std::min_element(lo_.begin(), lo_.end());
  lowest_j_ = *std::min_element(lo_.begin(), lo_.end());
  const int highest_j = *std::max_element(hi_.begin(), hi_.end());
  // Where the last surface lies is known before the search: its targets are the same from every
  // rest height and knot, and the table covers the moves to them from every window too.
  for (std::size_t o = 0; o < kOffsetsDof.size(); ++o) {
    end_j_[o] = target_j(knots_, o);
    end_j_allowed_[o] = z_of(end_j_[o]) >= stage_.z_min_mm && z_of(end_j_[o]) <= stage_.z_max_mm;
    if (!end_j_allowed_[o]) continue;
    max_steps = std::max({max_steps, std::abs(end_j_[o] - lowest_j_),
                          std::abs(end_j_[o] - highest_j)});
  }
  max_knots_ = std::max(1, static_cast<int>(p_.max_move_s / p_.knot_period_s + 1e-9));
  moves_ = &tables_.table(stage_, p_, std::max(max_steps, span), max_knots_);
  arrived_stamp_.assign(static_cast<std::size_t>(highest_j - lowest_j_ + 1), 0);
  stamp_ = 0;
  targets_.assign(static_cast<std::size_t>(knots_) + 1, {});
  n_targets_.assign(static_cast<std::size_t>(knots_) + 1, 0);
}

bool Planner::scores_better(Cost& c, const Cost& best, std::size_t from, std::size_t until,
                            double z_mm, double sign, const MoveProfile& move) const {
  const double miss_cost_mm2 = p_.miss_cost_mm2;
  const double dof_mm = p_.dof_mm;
  // With a price per miss, each miss lowers the threshold by that price.
  const bool priced = miss_cost_mm2 > 0.0 && c.misses < kMaxMisses && best.misses < kMaxMisses;
  double recheck_sq = recheck_sq_mm2(c, best, miss_cost_mm2);
  if (c.sq_mm2 >= recheck_sq && !better(c, best, miss_cost_mm2)) return false;
  // The running sum in locals: written through c, it would be stored and loaded again per line
  // (it may alias the lines' doubles).
  double sq_mm2 = c.sq_mm2;
  std::int64_t misses = c.misses;
  const std::span<const double> since_s(since_knot_s_.data(), until - from);
  const PlanLine* line = lines_.data() + from;
  const bool whole = move.for_each_position(since_s, [&](std::size_t n, double position_mm) {
    // As line_cost, summed in the same order.
    const double d = std::abs(z_mm + sign * position_mm - line[n].surface_mm);
    sq_mm2 += d * d;
    if (!(d <= dof_mm)) {
      ++misses;
      recheck_sq = priced ? recheck_sq - miss_cost_mm2
                          : recheck_sq_mm2({misses, sq_mm2}, best, miss_cost_mm2);
    }
    return !(sq_mm2 >= recheck_sq && !better({misses, sq_mm2}, best, miss_cost_mm2));
  });
  c = {misses, sq_mm2};
  return whole && better(c, best, miss_cost_mm2);
}

void Planner::mark_reachable() {
  const int lowest = *std::min_element(lo_.begin(), lo_.end());
  const int highest = *std::max_element(hi_.begin(), hi_.end());
  if (highest < lowest) return;
  // Heights reached by knot k, over the span of all windows: the start and every target so far.
  std::vector<std::uint8_t> reached(static_cast<std::size_t>(highest - lowest + 1), 0);
  auto mark = [&](int j) {
    if (j >= lowest && j <= highest) reached[static_cast<std::size_t>(j - lowest)] = 1;
  };
  mark(0);
  reach_.resize(lo_.size());
  for (int k = 0; k <= knots_; ++k) {
    for (std::size_t o = 0; o < kOffsetsDof.size(); ++o) mark(target_j(k, o));
    const auto ku = static_cast<std::size_t>(k);
    reach_[ku].assign(value_[ku].size(), 0);
    for (int j = lo_[ku]; j <= hi_[ku]; ++j) {
      reach_[ku][static_cast<std::size_t>(j - lo_[ku])] =
          reached[static_cast<std::size_t>(j - lowest)];
    }
  }
}

void Planner::collect_targets(int k) {
  const auto ku = static_cast<std::size_t>(k);
  auto& targets = targets_[ku];
  std::size_t n = 0;
  for (std::size_t o = 0; o < kOffsetsDof.size(); ++o) {
    const int jb = target_j(k, o);
    if (!in_window(k, jb) || !reachable(value(k, jb))) continue;
    // Two offsets on one height: the search tries it once.
    if (std::any_of(targets.begin(), targets.begin() + static_cast<std::ptrdiff_t>(n),
                    [jb](const Target& t) { return t.j == jb; })) {
      continue;
    }
    targets[n++] = {jb, value(k, jb)};
  }
  n_targets_[ku] = static_cast<std::uint8_t>(n);
}

Planner::Best Planner::best_hold(int k, int j) const {
  const auto ku = static_cast<std::size_t>(k);
  const std::size_t from = begin_[ku];
  const double z = z_of(j);
  if (k < knots_ && in_window(k + 1, j) && reachable(value_at(k + 1, j))) {
    return {hold_cost(from, begin_[ku + 1], z) + value_at(k + 1, j), {k + 1, j, 0}};
  }
  // At the last knot, or a height the search leaves behind here: staying at it to the end, which
  // beats heading for a surface the stage cannot reach before the scan ends (a drop near its end).
  return {hold_cost(from, lines_.size(), z), {}};
}

void Planner::try_end_moves(int k, int j, Best& best) const {
  // Heading for the last surface at the fastest setting allowed and being cut off by the end: the
  // stretch that no move can reach in time is then at least nearer to focus.
  const std::size_t from = begin_[static_cast<std::size_t>(k)];
  const double start_s = knot_s(k);
  for (std::size_t o = 0; o < kOffsetsDof.size(); ++o) {
    const int jb = end_j_[o];
    if (jb == j || !end_j_allowed_[o]) continue;
    const int steps = std::abs(jb - j);
    const int idx = moves_->fastest(steps);
    if (idx < 0) continue;
    const MoveProfile& move = moves_->fastest_move(steps);
    if (start_s + move.duration_s() <= lines_.back().t_s) continue;  // a complete move
    const double sign = jb > j ? 1.0 : -1.0;
    Cost c;
    c.sq_mm2 = p_.move_cost_mm2;
    if (scores_better(c, best.cost, from, lines_.size(), z_of(j), sign, move)) {
      best = {c, {-1, jb, stage_.setting_min + idx}};
    }
  }
}

void Planner::try_moves(int k, int j, Best& best) {
  const std::size_t from = begin_[static_cast<std::size_t>(k)];
  const int max_knots = std::min(knots_ - k, max_knots_);
  const double z = z_of(j);
  // Targets already reached by some shorter move: a duration outside the tried set is only
  // worth trying as the earliest arrival at a target.
  ++stamp_;
  for (int m = 1; m <= max_knots; ++m) {
    const int kk = k + m;
    const auto kku = static_cast<std::size_t>(kk);
    const bool always_tried = tried_duration(m);
    const std::size_t until = begin_[kku];
    for (std::size_t o = 0; o < n_targets_[kku]; ++o) {
      const Target& target = targets_[kku][o];
      const int jb = target.j;
      if (jb == j) continue;
      std::uint32_t& arrived = arrived_stamp_[static_cast<std::size_t>(jb - lowest_j_)];
      // Seen is skipped here whether or not the move fits, and a skipped target is not marked.
      if (!always_tried && arrived == stamp_) continue;
      const int steps = std::abs(jb - j);
      const int idx = moves_->slowest(steps, m);
      if (idx < 0) continue;
      arrived = stamp_;
      Cost c = target.value;
      c.sq_mm2 += p_.move_cost_mm2;
      // Already no better before its lines are added (most candidates): not scored at all, as
      // scores_better would return at once.
      if (c.sq_mm2 >= recheck_sq_mm2(c, best.cost, p_.miss_cost_mm2) &&
          !better(c, best.cost, p_.miss_cost_mm2)) {
        continue;
      }
      const MoveProfile& move = moves_->move(steps, m);
      const double sign = jb > j ? 1.0 : -1.0;
      if (scores_better(c, best.cost, from, until, z, sign, move)) {
        best = {c, {kk, jb, stage_.setting_min + idx}};
      }
    }
  }
}

void Planner::solve_knot(int k) {
  const auto ku = static_cast<std::size_t>(k);
  const std::size_t from = begin_[ku];
  const double start_s = knot_s(k);
  since_knot_s_.resize(lines_.size() - from);
  for (std::size_t i = from; i < lines_.size(); ++i) {
    since_knot_s_[i - from] = lines_[i].t_s - start_s;
  }
  for (int j = lo_[ku]; j <= hi_[ku]; ++j) {
    if (!may_rest_at(k, j)) continue;  // stays unreachable
    Best best = best_hold(k, j);
    try_end_moves(k, j, best);
    try_moves(k, j, best);
    value(k, j) = best.cost;
    choice(k, j) = best.pick;
  }
  collect_targets(k);
}

ZPlan Planner::run() {
  setup();
  tabulate();
  mark_reachable();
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
                        const PlanParams& params, ZMoveTables* tables) {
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
  if (tables) return Planner(lines, stage, params, *tables).run();
  ZMoveTables own;
  return Planner(lines, stage, params, own).run();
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

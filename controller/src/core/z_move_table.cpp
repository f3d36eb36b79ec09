#include "lf/core/z_move_table.h"

#include <algorithm>
#include <utility>

#include "lf/core/z_trajectory_planner.h"

namespace lf {

ZMoveTableKey move_table_key(const PlanStage& stage, const PlanParams& params) {
  ZMoveTableKey key;
  key.accel_mm_s2 = stage.accel_mm_s2;
  key.decel_mm_s2 = stage.decel_mm_s2;
  key.speed_mm_s = stage.speed_mm_s;
  key.z_step_mm = params.z_step_mm;
  key.knot_period_s = params.knot_period_s;
  key.settle_margin_s = params.settle_margin_s;
  key.vibration_free_move_mm = params.vibration_free_move_mm;
  key.full_index = static_cast<int>(stage.speed_mm_s.size()) - 1;
  key.vibration_index = key.full_index;
  if (params.no_vibration_artifacts) {
    key.vibration_index = std::min<int>(
        key.full_index, static_cast<int>(params.vibration_above_setting - stage.setting_min));
  }
  return key;
}

ZMoveTable::ZMoveTable(ZMoveTableKey key, int max_knots)
    : key_(std::move(key)),
      max_knots_(max_knots),
      slowest_(static_cast<std::size_t>(max_knots + 1), -1),
      moves_(static_cast<std::size_t>(max_knots + 1),
             MoveProfile(0.0, 1.0, key_.accel_mm_s2, key_.decel_mm_s2)),
      fastest_moves_(1, MoveProfile(0.0, 1.0, key_.accel_mm_s2, key_.decel_mm_s2)) {}

MoveProfile ZMoveTable::profile(double distance_mm, int speed_index) const {
  return MoveProfile(distance_mm, key_.speed_mm_s[static_cast<std::size_t>(speed_index)],
                     key_.accel_mm_s2, key_.decel_mm_s2);
}

int ZMoveTable::fastest(int steps) const {
  return steps * key_.z_step_mm > key_.vibration_free_move_mm ? key_.vibration_index
                                                               : key_.full_index;
}

int ZMoveTable::slowest_in_time(double distance_mm, double time_s, int max_index) const {
  auto fits = [&](int i) {
    return MoveProfile::duration_s(distance_mm, key_.speed_mm_s[static_cast<std::size_t>(i)],
                                   key_.accel_mm_s2, key_.decel_mm_s2) <= time_s;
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

void ZMoveTable::cover(int max_steps) {
  if (max_steps <= covered_steps_) return;
  const int from = covered_steps_ + 1;
  const std::size_t rows = static_cast<std::size_t>(max_steps + 1);
  const std::size_t row = static_cast<std::size_t>(max_knots_ + 1);
  const MoveProfile none(0.0, 1.0, key_.accel_mm_s2, key_.decel_mm_s2);
  slowest_.resize(rows * row, -1);
  moves_.resize(rows * row, none);
  fastest_moves_.resize(rows, none);
  for (int d = from; d <= max_steps; ++d) {
    const double distance = d * key_.z_step_mm;
    const int allowed = fastest(d);
    for (int m = 1; m <= max_knots_; ++m) {
      const int idx =
          slowest_in_time(distance, m * key_.knot_period_s - key_.settle_margin_s, allowed);
      slowest_[index(d, m)] = idx;
      if (idx >= 0) moves_[index(d, m)] = profile(distance, idx);
    }
    if (allowed >= 0) fastest_moves_[static_cast<std::size_t>(d)] = profile(distance, allowed);
  }
  covered_steps_ = max_steps;
}

const ZMoveTable& ZMoveTables::table(const PlanStage& stage, const PlanParams& params,
                                     int max_steps, int max_knots) {
  ZMoveTableKey key = move_table_key(stage, params);
  auto found = std::find_if(tables_.begin(), tables_.end(),
                            [&](const ZMoveTable& t) { return t.key() == key; });
  if (found == tables_.end()) {
    tables_.reserve(kKept);  // a table handed out stays where it is while others are added
    if (tables_.size() < kKept) {
      tables_.emplace_back(std::move(key), max_knots);
      found = tables_.end() - 1;
    } else {
      found = tables_.begin() + static_cast<std::ptrdiff_t>(next_replaced_);
      *found = ZMoveTable(std::move(key), max_knots);
      next_replaced_ = (next_replaced_ + 1) % kKept;
    }
  } else if (found->max_knots() < max_knots) {
    // Longer moves than it holds: made again, as long as those (the rows are that long).
    const int steps = found->covered_steps();
    *found = ZMoveTable(std::move(key), max_knots);
    found->cover(steps);
  }
  found->cover(max_steps);
  return *found;
}

}  // namespace lf

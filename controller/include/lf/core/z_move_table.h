#pragma once
// The moves the Z trajectory planner tries, tabulated once per stage and grid instead of once per
// plan. For a move of a whole number of z steps that must be over within a whole number of knot
// periods, the planner takes the slowest speed setting that makes it in time (the trapezoid
// closest to a straight line between the two rest states). Finding it is a search over the speed
// table with a move profile built per probe: about 75 000 profiles for one plan over lego's
// steps, the same for every plan of a scan, since the stage and the grid do not change between
// them. A planned policy keeps the tables in a ZMoveTables and hands it to every plan.
#include <cstdint>
#include <vector>

#include "lf/core/move_profile.h"

namespace lf {

struct PlanStage;
struct PlanParams;

/// What a table depends on: the stage's rates and speeds, the grid and the vibration rule.
struct ZMoveTableKey {
  double accel_mm_s2 = 0.0;
  double decel_mm_s2 = 0.0;
  std::vector<double> speed_mm_s;
  double z_step_mm = 0.0;
  double knot_period_s = 0.0;
  double settle_margin_s = 0.0;
  double vibration_free_move_mm = 0.0;
  int full_index = 0;       ///< fastest setting allowed, as an index into speed_mm_s
  int vibration_index = 0;  ///< fastest setting allowed for moves past vibration_free_move_mm
  bool operator==(const ZMoveTableKey&) const = default;
};

/// The key of the table a plan with this stage and these params uses.
ZMoveTableKey move_table_key(const PlanStage& stage, const PlanParams& params);

class ZMoveTable {
 public:
  ZMoveTable(ZMoveTableKey key, int max_knots);
  const ZMoveTableKey& key() const { return key_; }
  /// Makes the table cover moves of up to max_steps z steps.
  void cover(int max_steps);
  /// Index into the speeds of the slowest setting that moves `steps` z steps within `knots` knot
  /// periods less the settle margin; -1 if no allowed setting does. steps >= 1, within cover().
  int slowest(int steps, int knots) const { return slowest_[index(steps, knots)]; }
  /// The move at that setting, where slowest >= 0.
  const MoveProfile& move(int steps, int knots) const { return moves_[index(steps, knots)]; }
  /// The fastest setting allowed for a move of `steps` z steps (-1: none), and that move.
  int fastest(int steps) const;
  const MoveProfile& fastest_move(int steps) const {
    return fastest_moves_[static_cast<std::size_t>(steps)];
  }
  int covered_steps() const { return covered_steps_; }
  int max_knots() const { return max_knots_; }  ///< longest move tabulated, in knot periods

 private:
  std::size_t index(int steps, int knots) const {
    return static_cast<std::size_t>(steps) * static_cast<std::size_t>(max_knots_ + 1) +
           static_cast<std::size_t>(knots);
  }
  MoveProfile profile(double distance_mm, int speed_index) const;
  int slowest_in_time(double distance_mm, double time_s, int max_index) const;

  ZMoveTableKey key_;
  int max_knots_ = 0;
  int covered_steps_ = 0;
  std::vector<int> slowest_;                 ///< [steps][knots]
  std::vector<MoveProfile> moves_;           ///< [steps][knots]
  std::vector<MoveProfile> fastest_moves_;   ///< [steps]
};

/// The tables of the last few grids a policy planned on (a plan kept under the vibration limit is
/// made again on a coarser grid). Deterministic: what it returns depends only on the key.
class ZMoveTables {
 public:
  /// The table for this stage and params, covering moves of up to max_steps z steps and
  /// max_knots knot periods.
  const ZMoveTable& table(const PlanStage& stage, const PlanParams& params, int max_steps,
                          int max_knots);

 private:
  static constexpr std::size_t kKept = 4;
  std::vector<ZMoveTable> tables_;
  std::size_t next_replaced_ = 0;
};

}  // namespace lf

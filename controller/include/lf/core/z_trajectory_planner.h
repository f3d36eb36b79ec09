#pragma once
// The best Z trajectory for a known surface under the stage's limits. Pure: the caller gives it the
// camera lines (time, surface height on the track) and the Z stage's kinematics; the oracles give
// it the true surface, the planned policies what the laser has mapped. Objective: most lines in
// the depth of field, then the least sum of squared defocus. Method: dynamic programming over rest
// states on a grid of knots and rest heights, a trajectory being a chain of complete rest-to-rest
// moves (docs/planner.md explains the family searched and how close it comes to the true limit).
#include <cstdint>
#include <span>
#include <vector>

namespace lf {

/// One camera line: when it is taken (s from the start of planning) and the surface height under
/// its track pixel.
struct PlanLine {
  double t_s = 0.0;
  double surface_mm = 0.0;
};

/// The Z stage as the planner sees it, in focal-plane heights (world z, up).
struct PlanStage {
  double z0_mm = 0.0;  ///< focal plane at t = 0, stage at rest
  double accel_mm_s2 = 5.0;
  double decel_mm_s2 = 10.0;
  std::int64_t setting_min = 50;
  /// Cruise speed of settings setting_min, setting_min + 1, ...: non-decreasing.
  std::vector<double> speed_mm_s;
  double z_min_mm = -1e9;  ///< focal heights the stage's travel allows
  double z_max_mm = 1e9;
};

struct PlanParams {
  double dof_mm = 2.5;
  double knot_period_s = 0.1;
  double z_step_mm = 0.05;
  double first_move_s = 0.0;      ///< no move starts before this (the command latency)
  double settle_margin_s = 0.01;  ///< a move ends this long before the next may start
  double max_move_s = 8.0;
  /// Keep vibration below the visible threshold: no move longer than vibration_free_move_mm at a
  /// setting above vibration_above_setting (full-step mode). Thesis 5.6.6: adjustments over
  /// 5.4-7.1 mm at settings above 600 gave visible artifacts, smaller or slower ones did not.
  bool no_vibration_artifacts = false;
  std::int64_t vibration_above_setting = 600;
  double vibration_free_move_mm = 5.0;
  /// Let the stage rest at its start height at every knot, however far the surface is. A plan
  /// over a horizon that ends while a surface beyond the stage's reach is in view (a step seen
  /// just before the horizon's end) needs it to stay where it is; over a whole scan it is never
  /// the better choice, so the oracle leaves it off.
  bool start_height_always_allowed = false;
  /// Added to the sum of squares for every move (and included in ZPlan::sum_sq_defocus_mm2): a
  /// move must gain at least this much to be made. Each start and stop kicks the lightly damped
  /// camera mode, and kicks a few tenths of a second apart add up to visible shake; the oracle,
  /// whose plan is checked against the vibration model itself, leaves it at 0.
  double move_cost_mm2 = 0.0;
  /// 0: a plan with fewer lines out of the depth of field is always better, whatever its sum of
  /// squares. Above 0: a line out costs this much sum of squares, so a plan may leave one more
  /// line out where that saves more defocus on the others than this.
  double miss_cost_mm2 = 0.0;
};

/// A complete move: it starts from rest at start_s and ends at rest on target_mm.
struct PlannedMove {
  double start_s = 0.0;
  std::int64_t setting = 0;
  double target_mm = 0.0;
};

struct ZPlan {
  std::vector<PlannedMove> moves;     ///< in time order, each over before the next starts
  std::int64_t out_of_dof_lines = 0;  ///< on the lines planned for
  double sum_sq_defocus_mm2 = 0.0;
};

class ZMoveTables;

/// Lines must be in time order. Throws std::invalid_argument on an empty speed table or bad
/// params. tables: where the moves tried are tabulated, kept from plan to plan by a caller that
/// plans many times on one stage (z_move_table.h); without it, for this plan only.
ZPlan plan_z_trajectory(std::span<const PlanLine> lines, const PlanStage& stage,
                        const PlanParams& params, ZMoveTables* tables = nullptr);

/// Focal height at t_s under a plan, from the same closed-form moves the planner scores.
double planned_focal_mm(const ZPlan& plan, const PlanStage& stage, double t_s);

}  // namespace lf

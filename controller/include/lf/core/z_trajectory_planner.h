#pragma once
// The best Z trajectory for a known surface under the stage's limits. Pure: the caller gives it the
// camera lines (time, surface height on the track) and the Z stage's kinematics. The oracle
// (sim/oracle_driver.h) gives it the true surface and stage over the whole scan, which makes it the
// physical limit of refocusing; the `planned` policy (planned_refocus.h) gives it what the laser
// has mapped ahead and the calibrated stage, and re-plans as the map grows.
//
// Objective, in this order: most lines with the track pixel inside the depth of field, then the
// least sum of squared track defocus (the lowest RMS).
//
// Method: dynamic programming over rest states. The Z stage (StageModel, the 8SMC1) can only run
// rest-to-rest trapezoids: a command during a move stops the motor and pauses, and a speed change
// needs a new command. A trajectory is therefore a chain of complete moves, each starting from rest
// at the speed of one integer setting. The planner puts move starts on knots every knot_period_s
// and rest heights on a z_step_mm grid, and searches backwards from the end of the scan for the
// best chain of:
// - hold: stay at rest until the next knot;
// - move: start at a knot and be at rest, at a later knot, on the surface height there plus one
//   of nine offsets (0, +-1/4, +-1/2, +-3/4, +-0.95 dof), at the slowest setting that arrives in
//   time (the trapezoid closest to a straight line between the two rest states). Durations tried:
//   1-8 knots, then every 2nd knot to 16, every 4th to 32, every 8th to max_move_s, and for each
//   target the earliest knot the fastest allowed setting reaches.
// Only the rest heights a chain can reach are solved: the start height and the targets of moves
// arriving at that knot or before (on flat ground about a sixth of the window's grid).
// A hold followed by the fastest move places a step anywhere on the knot grid, which is what the
// step problem needs: the out-of-focus stretch of an unavoidable miss is as short as the fastest
// move allows and, through the RMS term, centred on the step. Two endings besides: holding to the
// end of the plan at a height the search leaves behind, and a move towards the last surface cut
// off by the end. A drop shortly before the end of a scan that no move can reach in time is best
// not chased at all: the upper side stays in focus to the end, and what is lost anyway is only
// approached.
//
// How close to the true limit: the result is exactly optimal within that family, scored on the
// real camera line times with the closed-form moves (move_profile.h, tested against StageModel).
// Outside it: interrupting a running move (in the stage model an instant stop, an artefact a
// physical limit must not exploit); resting further than dof + 0.5 mm from every surface height
// within 1 s except to the end (time at rest there is time out of focus); move starts between
// knots (a placement error up to about one knot period, 0.2 mm of scan at normal speed, that
// shows only in the RMS);
// rest heights off the targets (at most half a z step from the grid, far inside the 2.5 mm DOF);
// moves of untried durations between a long hold and an arrival (a slightly straighter path, again
// only RMS). On the hand-solved cases (ramps within and beyond the speed limit, steps up and down)
// it reaches the analytic in-DOF optimum to within the line and knot quantisation
// (tests/unit/test_z_trajectory_planner.cpp).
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

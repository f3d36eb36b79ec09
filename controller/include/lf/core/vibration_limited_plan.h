#pragma once
// A Z plan kept below the camera-shake limit by the vibration belief (vibration_forecast.h), for
// the planned policies (planned_refocus.h).
//
// The planner (z_trajectory_planner.h) knows the thesis's rule of thumb only: full-step moves up
// to vibration_free_move_mm are free of visible shake. Several of them close together, or one
// after a move whose swing has not died down, ring the lightly damped camera mode up further; the
// forecast sees that. While the forecast of the whole plan exceeds the limit, the plan is made
// again with stricter rules (as the oracle does with the twin's own model): no full-step move at
// all, then moves on a knot grid twice as coarse each time, since many small moves shake too.
//
// Every plan is held to this, also one whose first move is not due yet: a plan that waits on
// moves the limit will not allow when they come due leaves too late for what it waited for (on
// the stone's flank at normal speed: a slow move now and a run of full-step moves later, vetoed
// at their start and replaced by a slower descent that starts behind the surface).
#include <cstdint>
#include <span>
#include <vector>

#include "lf/core/vibration_forecast.h"
#include "lf/core/z_trajectory_planner.h"

namespace lf {

/// The plan's moves on the forecast's clock (t0_s: the plan's time 0); settings above
/// microstep_max_setting run in full steps.
std::vector<TimedMove> timed_moves(const ZPlan& plan, const PlanStage& stage, double t0_s,
                                   std::int64_t microstep_max_setting);

struct VibrationLimit {
  double max_px = 0.5;  ///< the largest line-of-sight offset a plan may cause
  std::int64_t microstep_max_setting = 600;
  int max_replans = 3;  ///< stricter plans tried at most
};

/// `plan` (made over `lines` with `params`) if the forecast shake from t0_s to its last line
/// stays within limit.max_px, else the first plan within it under stricter rules, or the
/// strictest tried. `params` is left at the rules of the plan returned.
ZPlan keep_within_vibration_limit(ZPlan plan, std::span<const PlanLine> lines,
                                  const PlanStage& stage, PlanParams& params,
                                  const VibrationForecast& forecast, double t0_s,
                                  const VibrationLimit& limit,
                                  ZMoveTables* tables = nullptr);

}  // namespace lf

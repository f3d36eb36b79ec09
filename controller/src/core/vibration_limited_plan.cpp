#include "lf/core/vibration_limited_plan.h"

#include <algorithm>
#include <cmath>

#include "lf/core/move_profile.h"

namespace lf {

std::vector<TimedMove> timed_moves(const ZPlan& plan, const PlanStage& stage, double t0_s,
                                   std::int64_t microstep_max_setting) {
  std::vector<TimedMove> out;
  double z = stage.z0_mm;
  for (const auto& m : plan.moves) {
    const double speed =
        stage.speed_mm_s.at(static_cast<std::size_t>(m.setting - stage.setting_min));
    out.push_back(
        {t0_s + m.start_s, m.target_mm > z ? 1.0 : -1.0,
         MoveProfile(std::abs(m.target_mm - z), speed, stage.accel_mm_s2, stage.decel_mm_s2),
         m.setting > microstep_max_setting});
    z = m.target_mm;
  }
  return out;
}

ZPlan keep_within_vibration_limit(ZPlan plan, std::span<const PlanLine> lines,
                                  const PlanStage& stage, PlanParams& params,
                                  const VibrationForecast& forecast, double t0_s,
                                  const VibrationLimit& limit,
                                  ZMoveTables* tables) {
  if (lines.empty()) return plan;
  // To the plan's last line, tail included: a move planned into the tail shakes the camera there.
  const double until_s = t0_s + lines.back().t_s;
  for (int tries = 0; tries < limit.max_replans; ++tries) {
    const auto moves = timed_moves(plan, stage, t0_s, limit.microstep_max_setting);
    if (forecast.peak_px(moves, t0_s, until_s) <= limit.max_px) break;
    if (params.vibration_free_move_mm > 0.0) {
      params.vibration_free_move_mm = 0.0;
    } else {
      params.knot_period_s *= 2.0;
      // A move lasts at least a knot on the coarser grid.
      params.max_move_s = std::max(params.max_move_s, params.knot_period_s);
    }
    plan = plan_z_trajectory(lines, stage, params, tables);
  }
  return plan;
}

}  // namespace lf

// A move under way cut short for a better plan, when that pays for the stop (docs/planner.md).
//
// Why: a plan is made on the map as it stands. A slow move of a few seconds (a gentle slope
// followed at a low setting) can start just before a step comes into view at the map's end; run
// to its end, it leaves the new plan too little time to meet the step. At high speed the laser
// sees only 2.2 s ahead, so this is where most of the plan's loss against the lookahead limit was.
#include <algorithm>
#include <cmath>
#include <vector>

#include "lf/core/planned_refocus.h"
#include "lf/core/vibration_limited_plan.h"
#include "planned_refocus_tuning.h"

namespace lf {

using namespace planned;

double PlannedRefocus::plan_cost_mm2(std::int64_t out_of_dof_lines, double sum_sq_mm2) {
  return static_cast<double>(out_of_dof_lines) * kMissCostMm2 + sum_sq_mm2;
}

PlannedRefocus::RunToEnd PlannedRefocus::run_to_end(const Horizon& h, double now_s) const {
  RunToEnd run;
  const double dt = config_.tick_period_s;
  run.rest_seen_s = std::ceil((move_->end_s() - now_s) / dt - 1e-9) * dt;
  for (const PlanLine& line : h.lines) {
    if (line.t_s >= run.rest_seen_s) {
      run.after.push_back({line.t_s - run.rest_seen_s, line.surface_mm});
    }
  }
  run.at_target = stage_from(move_->target_mm);
  if (run.after.size() < 2) return run;
  run.then = plan_from_rest(run.after, run.at_target, now_s + run.rest_seen_s);
  return run;
}

ZPlan PlannedRefocus::plan_from_rest(const std::vector<PlanLine>& lines, const PlanStage& at_rest,
                                     double at_s) const {
  PlanParams p = plan_params(lines.back().t_s, true);  // the vibration limit may make it stricter
  ZPlan plan = plan_z_trajectory(lines, at_rest, p, &move_tables_);
  if (config_.max_vibration_px < 1e9) {
    plan = keep_within_vibration_limit(std::move(plan), lines, at_rest, p, vibration_, at_s,
                                       vibration_limit(), &move_tables_);
  }
  return plan;
}

void PlannedRefocus::consider_retarget(const ScanObservation& obs, Output& out) {
  // Without a calibrated pause the new move's start is not known; up to a planned pause the plan
  // is pause-and-adjust's; and a stepper stopped at once from full-step speed may lose steps.
  if (!move_ || pause_at_mm_ || !(config_.calibration.z_pause_s > 0.0)) return;
  const bool microstep = move_->setting <= config_.calibration.z_microstep_max_setting;
  if (obs.t < next_retarget_t_) return;
  next_retarget_t_ = obs.t + duration_from_seconds(kReplanS - 0.5 * config_.tick_period_s);
  const double now_s = to_seconds(obs.t);
  const double latency_s = config_.calibration.z_latency_s;
  const double left_s = move_->end_s() - now_s;
  if (left_s < kMinRetargetLeftS) return;
  const Horizon h = horizon(obs, std::nullopt);
  if (h.lines.size() < 2) return;
  const bool limit_vibration = config_.max_vibration_px < 1e9;

  // Run to its end: the lines until the stage is seen at rest along the move, then the best
  // plan from its target, made at that tick as the policy will make it.
  const RunToEnd run = run_to_end(h, now_s);
  double continued = 0.0;
  for (const PlanLine& line : h.lines) {
    if (line.t_s >= run.rest_seen_s) break;
    const double d = move_->focal_at(now_s + line.t_s) - line.surface_mm;
    continued += plan_cost_mm2(std::abs(d) > config_.dof_mm ? 1 : 0, d * d);
  }
  if (run.after.size() >= 2) {
    continued += plan_cost_mm2(run.then.out_of_dof_lines, run.then.sum_sq_defocus_mm2);
  }
  // No plan costs less than nothing: on smooth ground, with every line in focus, there is nothing
  // to gain, and the plan from the stop is not made.
  if (continued < kRetargetGainMm2) return;

  const double stop_s = now_s + latency_s;
  const double stop_speed_mm_s = move_->profile.velocity_mm_s(stop_s - move_->start_s);
  // Stopped softly: the stage decelerates as at a move's end and rests, and the best plan from
  // there starts once the policy sees it at rest.
  double best = soft_stop_cost_mm2(h, now_s);
  if (microstep) {
    // Cut short at once: the stage stops where the command finds it and starts the new plan's
    // first move after the pause.
    const PlanStage stopped = stage_from(move_->focal_at(stop_s));
    PlanParams p = plan_params(h.lines.back().t_s, true);
    p.first_move_s = latency_s + config_.calibration.z_pause_s;
    ZPlan plan = plan_z_trajectory(h.lines, stopped, p, &move_tables_);
    VibrationForecast with_stop = vibration_;
    with_stop.add_stop(stop_s, stop_speed_mm_s);
    const bool shakes = limit_vibration && with_stop.swing_px(stop_s) > config_.max_vibration_px;
    if (!shakes && limit_vibration) {
      plan = keep_within_vibration_limit(std::move(plan), h.lines, stopped, p, with_stop, now_s,
                                         vibration_limit(), &move_tables_);
    }
    const double cut = plan_cost_mm2(plan.out_of_dof_lines, plan.sum_sq_defocus_mm2);
    if (!shakes && starts_now(plan, p) && cut < best) {
      if (cut + kRetargetGainMm2 > continued) return;
      out.diagnostics.push_back(make_diagnostic(
          "retarget", obs.t,
          {{"left_s", left_s}, {"gain_mm2", continued - cut}, {"old_target_mm", move_->target_mm}},
          "a better plan than running the move to its end: the move is cut short"));
      if (limit_vibration) vibration_.add_stop(stop_s, stop_speed_mm_s);
      send_move(obs, plan.moves.front().setting, plan.moves.front().target_mm, out, true);
      return;
    }
  }
  if (best + kRetargetGainMm2 > continued) return;
  out.diagnostics.push_back(make_diagnostic(
      "retarget", obs.t,
      {{"left_s", left_s}, {"gain_mm2", continued - best}, {"old_target_mm", move_->target_mm}},
      "a better plan than running the move to its end: the stage is stopped"));
  out.commands.push_back(stop_axis(AxisId::kZ));
  // The stop's ramp is the move's own end ramp, earlier: the swing it leaves was counted when the
  // move was made, from its later end (a bound).
  move_.reset();
  target_counts_ = obs.z_counts;
  seen_moving_ = true;
  next_plan_t_ = obs.t;
}

double PlannedRefocus::soft_stop_cost_mm2(const Horizon& h, double now_s) const {
  double cost_mm2 = 0.0;
  const double dt = config_.tick_period_s;
  const double stop_s = now_s + config_.calibration.z_latency_s;
  const double v = move_->profile.velocity_mm_s(stop_s - move_->start_s);
  const double sign = move_->target_mm > move_->from_mm ? 1.0 : -1.0;
  const double from_mm = move_->focal_at(stop_s);
  const double decel = stage_.decel_mm_s2;
  const double rest_mm = from_mm + sign * v * v / (2.0 * decel);
  // Seen at rest on the tick after it comes to rest; the next move leaves a latency later.
  const double rest_seen_s = std::ceil((stop_s + v / decel - now_s) / dt - 1e-9) * dt + dt;
  std::vector<PlanLine> after;
  for (const PlanLine& line : h.lines) {
    if (line.t_s >= rest_seen_s) {
      after.push_back({line.t_s - rest_seen_s, line.surface_mm});
      continue;
    }
    const double t = now_s + line.t_s;
    double z = move_->focal_at(t);
    if (t > stop_s) {
      const double u = std::min(t - stop_s, v / decel);
      z = from_mm + sign * (v * u - 0.5 * decel * u * u);
    }
    const double d = z - line.surface_mm;
    cost_mm2 += plan_cost_mm2(std::abs(d) > config_.dof_mm ? 1 : 0, d * d);
  }
  if (after.size() >= 2) {
    const ZPlan then = plan_from_rest(after, stage_from(rest_mm), now_s + rest_seen_s);
    cost_mm2 += plan_cost_mm2(then.out_of_dof_lines, then.sum_sq_defocus_mm2);
  }
  return cost_mm2;
}

}  // namespace lf

// pause-and-adjust: where the plan leaves lines out of focus at a step, or at a slope too steep to
// follow, find the edge (the step, or where the slope ends) in the map, stop X just before it,
// adjust Z for the other side, back X up for a run-up, resume (docs/planner.md).
#include "lf/core/planned_refocus.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "lf/core/map_edges.h"
#include "lf/core/spot_target.h"
#include "lf/core/step_sharpening.h"
#include "planned_refocus_tuning.h"

namespace lf {

using namespace planned;

std::optional<double> PlannedRefocus::edge_before(const Horizon& h,
                                                  const std::vector<double>& focal_mm) const {
  std::optional<double> first_miss_mm, last_miss_mm;
  for (std::size_t i = 0; i < h.mapped_lines; ++i) {
    if (std::abs(focal_mm[i] - h.lines[i].surface_mm) > config_.dof_mm) {
      if (!first_miss_mm) first_miss_mm = h.s_mm[i];
      last_miss_mm = h.s_mm[i];
    }
  }
  if (!first_miss_mm) return std::nullopt;
  // The lines a plan leaves out of focus at a step may lie well before it: where Z may climb only
  // slowly (the vibration limit) the plan leaves the lower side seconds early. The step to stop
  // before is the first one from just before the first miss on, and not further than just after
  // the last, other than the one X last stopped at; changes closer than the spot are one step.
  const double from_mm = std::max(h.s_mm.front(), *first_miss_mm - kEdgeSearchMm);
  const double to_mm = std::min(h.s_mm[h.mapped_lines - 1], *last_miss_mm + kEdgeSearchMm);
  const EdgeGrid g = edge_grid(from_mm, to_mm);
  const EdgeRules rules = edge_rules();
  if (const auto step = first_step(g, from_mm, rules)) return step;
  // No step: the end of a slope too steep to follow, if it is in view.
  return steep_slope_end(g, from_mm, to_mm, follow_slope(), rules);
}

EdgeRules PlannedRefocus::edge_rules() const {
  EdgeRules rules;
  rules.dof_mm = config_.dof_mm;
  rules.grid_mm = kEdgeGridMm;
  rules.spot_mm = kSpotDiameterMm;
  rules.level_after_mm = kAfterEdgeMm;
  rules.last_edge_mm = last_edge_mm_;
  rules.same_edge_mm = kEdgeSearchMm;
  return rules;
}

double PlannedRefocus::follow_slope() const {
  // A slope the camera cannot follow while scanning loses its far side too, for as long as Z
  // then takes to get there: the stone's 20 mm flank at high speed leaves the table below it out
  // of focus for 9 mm of scan. Stopping where the slope ends puts the far side in focus from the
  // start; the plan up to the stop keeps what it can of the slope itself. Z follows at most its
  // fastest microstep speed (the vibration limit keeps full-step moves short).
  const auto fastest = static_cast<std::size_t>(
      std::clamp<std::int64_t>(config_.calibration.z_microstep_max_setting - stage_.setting_min, 0,
                               static_cast<std::int64_t>(stage_.speed_mm_s.size()) - 1));
  return stage_.speed_mm_s[fastest] / x_speed_mm_s();
}

EdgeGrid PlannedRefocus::edge_grid(double from_mm, double to_mm) const {
  // The grid starts a ramp's width earlier, so that a ramp ending in the window is sharpened
  // whole.
  EdgeGrid g;
  for (double s = from_mm - kRampMm; s <= to_mm; s += kEdgeGridMm) {
    const auto z = map_.z_counts_at_edge(s);
    if (!z) {
      if (s < from_mm) continue;
      break;
    }
    g.height_mm.push_back(focal_mm(*z));
    g.at_mm.push_back(s);
  }
  if (!g.at_mm.empty()) sharpen(g.height_mm, g.at_mm.front(), SharpenRamps::kRisesAndFalls);
  return g;
}

std::optional<double> PlannedRefocus::locate_edge(double from_mm, double to_mm) const {
  return largest_step(edge_grid(from_mm, to_mm), from_mm, to_mm, edge_rules());
}

void PlannedRefocus::consider_pause_while_moving(const ScanObservation& obs, Output& out) {
  if (!pause_and_adjust_ || pause_at_mm_ || !move_ || obs.t < next_pause_check_t_) return;
  next_pause_check_t_ = obs.t + duration_from_seconds(kReplanS - 0.5 * config_.tick_period_s);
  const Horizon h = horizon(obs, std::nullopt);
  if (h.lines.size() < 2) return;
  const double now_s = to_seconds(obs.t);
  const RunToEnd run = run_to_end(h, now_s);
  if (run.after.size() < 2) return;
  std::vector<double> focal(h.mapped_lines);
  std::int64_t out_of_dof_lines = 0;
  for (std::size_t i = 0; i < h.mapped_lines; ++i) {
    const double t = h.lines[i].t_s;
    focal[i] = t < run.rest_seen_s ? move_->focal_at(now_s + t)
                                   : planned_focal_mm(run.then, run.at_target, t - run.rest_seen_s);
    out_of_dof_lines += std::abs(focal[i] - h.lines[i].surface_mm) > config_.dof_mm;
  }
  if (out_of_dof_lines > 0) plan_pause(obs, edge_before(h, focal), out_of_dof_lines, out);
}

void PlannedRefocus::plan_pause(const ScanObservation& obs, std::optional<double> edge,
                                std::int64_t out_of_dof_lines, Output& out) {
  if (!edge) return;
  edge_mm_ = edge;
  pause_at_mm_ = *edge - kPauseMarginMm;
  out.diagnostics.push_back(make_diagnostic(
      "pause_planned", obs.t,
      {{"edge_mm", *edge}, {"out_of_dof_lines", static_cast<double>(out_of_dof_lines)}},
      "a step or slope ahead changes faster than Z can follow while scanning: X will stop "
      "before it"));
}

void PlannedRefocus::check_pause(const ScanObservation& obs, Output& out) {
  if (!pause_at_mm_ || mode_ == Mode::kStopping || mode_ == Mode::kAdjusting) return;
  const double s =
      scan_position_mm(static_cast<double>(obs.x_counts), prerun_, config_.calibration);
  // The edge was first seen at the map's far end, where the spot-blurred ramp was not yet whole;
  // the laser has passed it since: place it again on the map as it is now.
  const auto mapped = map_.mapped_until_mm();
  if (mapped && *mapped > *edge_mm_ + kEdgeSearchMm) {
    if (const auto edge =
            locate_edge(std::max(s, *edge_mm_ - kEdgeSearchMm), *edge_mm_ + kEdgeSearchMm)) {
      edge_mm_ = edge;
      pause_at_mm_ = *edge - kPauseMarginMm;
    }
  }
  const double v = x_speed_mm_s();
  const double run_on_mm = 0.5 * v * v / config_.calibration.x_decel_mm_s2;
  const double lead_s = (*pause_at_mm_ - run_on_mm - s) / v - config_.calibration.z_latency_s;
  if (lead_s > 1e-3) {
    // Wake exactly when the stop must go out: ticks alone would leave up to one period of scan.
    if (lead_s < config_.tick_period_s) out.wake_at = obs.t + duration_from_seconds(lead_s);
    return;
  }
  out.commands.push_back(stop_axis(AxisId::kX));
  stop_sent_t_ = obs.t;
  out.diagnostics.push_back(
      make_diagnostic("pause_start", obs.t, {{"x_mm", s}, {"edge_mm", *edge_mm_}},
                      "X stopped before a step or a slope's end to adjust Z"));
  // A Z move still running finishes first (adjust_in_pause waits for it).
  if (mode_ == Mode::kMoving) seen_moving_ = seen_moving_ || obs.z_moving;
  mode_ = Mode::kStopping;
}

void PlannedRefocus::adjust_in_pause(const ScanObservation& obs, Output& out) {
  if (obs.x_moving || obs.z_moving) return;
  if (to_seconds(obs.t - stop_sent_t_) < config_.calibration.z_latency_s) return;
  // The map past the edge as the edge was found on it (the ramp before it sharpened whole).
  const EdgeGrid g = edge_grid(*edge_mm_, *edge_mm_ + kAfterEdgeMm);
  std::vector<double> after;
  for (std::size_t i = 0; i < g.at_mm.size(); ++i) {
    if (g.at_mm[i] > *edge_mm_ + 1e-9) after.push_back(g.height_mm[i]);
  }
  if (after.empty()) after.push_back(focal_mm(static_cast<double>(obs.z_counts)));
  std::nth_element(after.begin(), after.begin() + static_cast<std::ptrdiff_t>(after.size() / 2),
                   after.end());
  const double target = best_resume_height(obs, after[after.size() / 2]);
  const double distance_mm = std::abs(target - focal_mm(static_cast<double>(obs.z_counts)));
  // The lines taken while X stands are not part of the scan, but the camera keeps rocking after a
  // long full-step move: the vibration limit holds here too.
  const double free_mm = kThesisFreeMoveMm * config_.max_vibration_px / kVisibleArtifactPx;
  const std::int64_t setting =
      distance_mm > free_mm
          ? std::min(config_.speed_setting_max, config_.calibration.z_microstep_max_setting)
          : config_.speed_setting_max;
  send_move(obs, setting, target, out);
  if (mode_ != Mode::kAdjusting) {  // already there: resume at once
    mode_ = Mode::kAdjusting;
    target_counts_ = obs.z_counts;
    seen_moving_ = true;
  }
}

double PlannedRefocus::best_resume_height(const ScanObservation& obs, double after_edge_mm) const {
  // X stands at the stop and resumes from here at the scan speed: the horizon from here is the
  // lines after the pause. The height after the edge, as the map shows it there, is only a guess
  // where the edge was placed off (a rim the tilted beam meets late): of it, the height Z already
  // has and the surface's heights over the stretch after the edge, the one the best plan from
  // the resume keeps most in focus is taken.
  const Horizon h = horizon(obs, std::nullopt);
  if (h.lines.size() < 2) return after_edge_mm;
  std::vector<double> candidates{after_edge_mm, focal_mm(static_cast<double>(obs.z_counts))};
  for (std::size_t i = 0; i < h.mapped_lines; ++i) {
    if (h.s_mm[i] > *edge_mm_ + kAfterEdgeMm) break;
    if (h.s_mm[i] > *edge_mm_) candidates.push_back(h.lines[i].surface_mm);
  }
  const PlanParams p = plan_params(h.lines.back().t_s, true);
  double best_mm = after_edge_mm;
  double best_cost = std::numeric_limits<double>::infinity();
  double tried_mm = std::numeric_limits<double>::quiet_NaN();
  for (const double c : candidates) {
    if (std::abs(c - tried_mm) < kZStepMm) continue;  // the same rest height
    tried_mm = c;
    const ZPlan plan = plan_z_trajectory(h.lines, stage_from(c), p, &move_tables_);
    const double cost = plan_cost_mm2(plan.out_of_dof_lines, plan.sum_sq_defocus_mm2);
    if (cost < best_cost) {
      best_cost = cost;
      best_mm = c;
    }
  }
  return best_mm;
}

void PlannedRefocus::back_up_in_pause(const ScanObservation& obs, Output& out) {
  if (mode_ == Mode::kAdjusting) {
    // The camera still rocks from the move just made (a full-step move of a few mm leaves a
    // swing that takes seconds to decay): X resumes once the forecast swing is within the
    // vibration limit, or the lines after the pause would show it.
    if (vibration_.swing_px(to_seconds(obs.t)) > config_.max_vibration_px) return;
    // X reaches the scan speed v within v^2 / 2a of a start; backing up twice that leaves room
    // for the stage's pause on a new command and an acceleration a little below the belief.
    const double v = x_speed_mm_s();
    const double run_up_mm = kRunUpFactor * 0.5 * v * v / config_.calibration.x_decel_mm_s2;
    // X counts fall along the scan: backing up raises them.
    back_up_to_counts_ =
        obs.x_counts + std::llround(run_up_mm * config_.calibration.x_counts_per_mm);
    backing_seen_ = false;
    out.commands.push_back(set_speed(AxisId::kX, config_.scan_speed_setting));
    out.commands.push_back(move_absolute(AxisId::kX, back_up_to_counts_));
    mode_ = Mode::kBackingUp;
    return;
  }
  // Back once X, having moved (or being where it was sent: a short move can fall between two
  // samples), stands again; until the command takes effect it still stands where it stopped.
  backing_seen_ = backing_seen_ || obs.x_moving || obs.x_counts >= back_up_to_counts_ - 1;
  if (backing_seen_ && !obs.x_moving) resume_after_pause(obs, out);
}

void PlannedRefocus::resume_after_pause(const ScanObservation& obs, Output& out) {
  out.commands.push_back(set_speed(AxisId::kX, config_.scan_speed_setting));
  out.commands.push_back(move_absolute(AxisId::kX, prerun_.x_scan_target_counts));
  out.diagnostics.push_back(make_pause(
      PauseEvent{to_seconds(obs.t),
                 scan_position_mm(static_cast<double>(obs.x_counts), prerun_, config_.calibration),
                 *edge_mm_, to_seconds(obs.t - stop_sent_t_)},
      "X resumed after adjusting Z"));
  last_edge_mm_ = *edge_mm_;
  edge_mm_.reset();
  pause_at_mm_.reset();
  mode_ = Mode::kFollowing;
}

}  // namespace lf

// pause-and-adjust: where the plan leaves lines out of focus at a step, find the edge in the map,
// stop X just before it, adjust Z for the other side, back X up for a run-up, resume
// (planned_refocus.h).
#include "lf/core/planned_refocus.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "lf/core/spot_target.h"
#include "lf/core/step_sharpening.h"
#include "planned_refocus_tuning.h"

namespace lf {

using namespace planned;

std::optional<double> PlannedRefocus::edge_before(const Horizon& h, const ZPlan& plan,
                                                  double z0_mm) const {
  // The plan's focal height, from the same closed-form moves the planner scored.
  const PlanStage st = stage_from(z0_mm);
  std::optional<double> first_miss_mm, last_miss_mm;
  for (std::size_t i = 0; i < h.mapped_lines; ++i) {
    const double f = planned_focal_mm(plan, st, h.lines[i].t_s);
    if (std::abs(f - h.lines[i].surface_mm) > config_.dof_mm) {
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
  double next_mm = from_mm;
  for (std::size_t i = 0; i + 1 < g.height_mm.size(); ++i) {
    if (g.at_mm[i] < next_mm - 1e-9 ||
        std::abs(g.height_mm[i + 1] - g.height_mm[i]) < config_.dof_mm) {
      continue;
    }
    const auto edge = largest_step(g, g.at_mm[i], g.at_mm[i] + kSpotDiameterMm);
    if (edge && std::abs(*edge - last_edge_mm_) >= kEdgeSearchMm) return edge;
    next_mm = g.at_mm[i] + kSpotDiameterMm;
  }
  return std::nullopt;
}

PlannedRefocus::EdgeGrid PlannedRefocus::edge_grid(double from_mm, double to_mm) const {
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

std::optional<double> PlannedRefocus::largest_step(const EdgeGrid& g, double from_mm,
                                                   double to_mm) const {
  // The edge is the largest single change: a step the sharpening left as two cells is placed at
  // its larger part.
  double best_jump = 0.0, best_s = from_mm;
  for (std::size_t i = 0; i + 1 < g.height_mm.size(); ++i) {
    const double jump = std::abs(g.height_mm[i + 1] - g.height_mm[i]);
    if (g.at_mm[i] >= from_mm - 1e-9 && g.at_mm[i] <= to_mm + 1e-9 && jump > best_jump) {
      best_jump = jump;
      best_s = g.at_mm[i];
    }
  }
  // Only a step is worth a stop: on a slope too steep to follow, stopping gains nothing.
  if (best_jump < config_.dof_mm) return std::nullopt;
  return best_s;
}

std::optional<double> PlannedRefocus::locate_edge(double from_mm, double to_mm) const {
  return largest_step(edge_grid(from_mm, to_mm), from_mm, to_mm);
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
  out.diagnostics.push_back(make_diagnostic("pause_start", obs.t,
                                            {{"x_mm", s}, {"edge_mm", *edge_mm_}},
                                            "X stopped before a step to adjust Z"));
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
  const double target = after[after.size() / 2];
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

void PlannedRefocus::back_up_in_pause(const ScanObservation& obs, Output& out) {
  if (mode_ == Mode::kAdjusting) {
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
  out.diagnostics.push_back(make_diagnostic(
      "pause", obs.t,
      {{"x_mm", scan_position_mm(static_cast<double>(obs.x_counts), prerun_, config_.calibration)},
       {"edge_mm", *edge_mm_},
       {"duration_s", to_seconds(obs.t - stop_sent_t_)}},
      "X resumed after adjusting Z at a step"));
  last_edge_mm_ = *edge_mm_;
  edge_mm_.reset();
  pause_at_mm_.reset();
  mode_ = Mode::kFollowing;
}

}  // namespace lf

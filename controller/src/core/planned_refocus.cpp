#include "lf/core/planned_refocus.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "lf/core/move_profile.h"
#include "lf/core/spot_target.h"
#include "lf/core/step_sharpening.h"
#include "lf/core/velocity_law.h"
#include "lf/core/vibration_limited_plan.h"
#include "planned_refocus_tuning.h"

namespace lf {

using namespace planned;

PlannedRefocus::PlannedRefocus(const ControllerConfig& config, const PreRunResult& prerun,
                               bool pause_and_adjust)
    : RefocusPolicy(prerun),
      config_(config),
      pause_and_adjust_(pause_and_adjust),
      sin_tilt_(std::sin(config.calibration.laser_tilt_deg * std::numbers::pi / 180.0)),
      map_(TrackMapParams{}),
      vibration_(config.vibration, config.camera_gsd_mm),
      travel_(config) {
  // The calibrated Z stage in focal-plane mm (the pre-run's counts per mm are final by now).
  const CalibrationBelief& cal = config.calibration;
  const double cpm = counts_per_mm();
  stage_.accel_mm_s2 =
      cal.z_accel_counts_per_s2 > 0 ? cal.z_accel_counts_per_s2 / cpm : kFactoryAccelMmS2;
  stage_.decel_mm_s2 =
      cal.z_decel_counts_per_s2 > 0 ? cal.z_decel_counts_per_s2 / cpm : kFactoryDecelMmS2;
  stage_.setting_min = config.speed_setting_min;
  const ZMotionModel motion = cal.z_motion();
  const VelocityLaw law{cal.z_velocity_a, cal.z_velocity_b};
  double fastest = 0.0;
  for (std::int64_t s = config.speed_setting_min; s <= config.speed_setting_max; ++s) {
    // Without a calibrated motion model the thesis's velocity law (setting = a + b v) gives it.
    const double v =
        motion.empty() ? (static_cast<double>(s) - law.a) / law.b : motion.counts_per_s(s);
    // The planner needs speeds that do not fall with the setting: a slower setting above a faster
    // one is never the better choice, so it is planned as the faster one's speed.
    fastest = std::max(fastest, v);
    stage_.speed_mm_s.push_back(fastest / cpm);
  }
  // Counts grow downwards: the high end of the travel is the lowest focal plane.
  stage_.z_min_mm = focal_mm(static_cast<double>(config.z_high_counts));
  stage_.z_max_mm = focal_mm(static_cast<double>(config.z_low_counts));
}

double PlannedRefocus::counts_per_mm() const {
  // The pre-run measures Z counts per mm of laser reading; the beam is tilted, so one mm of
  // height is 1 / cos(tilt) mm of reading.
  const double cos_tilt = std::sqrt(1.0 - sin_tilt_ * sin_tilt_);
  return prerun_.z_counts_per_laser_mm / cos_tilt;
}

double PlannedRefocus::focal_mm(double z_counts) const {
  return (static_cast<double>(prerun_.z_initial_counts) - z_counts) / counts_per_mm();
}

std::optional<ZTarget> PlannedRefocus::z_target(double focal) const {
  return travel_.target(static_cast<double>(prerun_.z_initial_counts) - focal * counts_per_mm());
}

void PlannedRefocus::sharpen(std::vector<double>& f, double from_mm, SharpenRamps which) const {
  if (f.empty()) return;
  MapCells cells{std::move(f), from_mm, kEdgeGridMm, {}};
  const double to_mm = cells.s_mm(cells.height_mm.size());
  // Readings taken while X stood (in a pause, Z moving the tilted beam) or backed up swept no edge
  // along the scan's way, and averaged over a moving Z their mix of heights is no guide to where
  // it is.
  for (const MapReading& r : map_.readings_between(from_mm - kRampMm, to_mm + kRampMm)) {
    if (!r.x_stood) cells.readings.push_back({r.s_mm, focal_mm(r.z_counts)});
  }
  sharpen_steps(cells, which);
  place_rises(cells, sin_tilt_ / std::sqrt(1.0 - sin_tilt_ * sin_tilt_));
  sharpen_vertical_falls(cells, map_.params().half_window_mm);
  f = std::move(cells.height_mm);
}

double PlannedRefocus::x_speed_mm_s() const {
  return prerun_.x_counts_per_s / config_.calibration.x_counts_per_mm;
}

void PlannedRefocus::add_sample(const ScanObservation& obs) {
  if (obs.laser.valid()) {
    const SpotTarget t = spot_target(obs, prerun_, config_.calibration, sin_tilt_);
    // Backing up, the spot goes back over the map, its moving average mixing positions.
    map_.add_valid(t.s_mm, t.z_counts, !obs.x_moving || mode_ == Mode::kBackingUp);
  } else {
    map_.add_invalid(nominal_spot_mm(obs, prerun_, config_.calibration));
  }
}

PlannedRefocus::Horizon PlannedRefocus::horizon(const ScanObservation& obs,
                                                std::optional<double> until_mm) const {
  Horizon h;
  const auto mapped = map_.mapped_until_mm();
  if (!mapped) return h;
  const double end_mm = until_mm ? std::min(*mapped, *until_mm) : *mapped;
  const double v = x_speed_mm_s();
  const double s0 =
      scan_position_mm(static_cast<double>(obs.x_counts), prerun_, config_.calibration);
  const double dt = config_.tick_period_s;
  // The map on a fine grid with its steps sharpened (step_sharpening.h), from a ramp's width
  // behind the camera line to a ramp's width past a planned pause, so that no ramp is cut.
  const double grid_from_mm = s0 - kRampMm;
  const double grid_to_mm = until_mm ? std::min(*mapped, *until_mm + kRampMm) : *mapped;
  std::vector<double> grid;
  // Up to a planned pause a step is assumed at its edge: the map there is read as edges are
  // located (narrow window, falls sharpened too), or the plan would leave the upper side early.
  // Elsewhere the wide median, except where the narrow one differs from it by a step's height:
  // there the wide one blurs a real edge (print finer than the spot never moves it that far).
  for (double s = grid_from_mm; s <= grid_to_mm; s += kEdgeGridMm) {
    const auto narrow = map_.z_counts_at_edge(s);
    auto z = until_mm ? narrow : map_.z_counts_at(s);
    if (z && narrow && std::abs(focal_mm(*z) - focal_mm(*narrow)) > kEdgeDisagreementMm) z = narrow;
    grid.push_back(z ? focal_mm(*z) : std::nan(""));
  }
  // Before the first reading (the scan's start) there is nothing to sharpen.
  const auto first_known = static_cast<std::size_t>(
      std::find_if(grid.begin(), grid.end(), [](double f) { return !std::isnan(f); }) -
      grid.begin());
  std::vector<double> known(grid.begin() + static_cast<std::ptrdiff_t>(first_known), grid.end());
  sharpen(known, grid_from_mm + static_cast<double>(first_known) * kEdgeGridMm,
          until_mm ? SharpenRamps::kRisesAndFalls : SharpenRamps::kRises);
  std::copy(known.begin(), known.end(), grid.begin() + static_cast<std::ptrdiff_t>(first_known));
  for (int i = 0;; ++i) {
    const double t = i * dt;
    const double s = s0 + v * t;
    if (s > end_mm || t > kMaxHorizonS) break;
    const auto k = static_cast<std::size_t>(std::lround((s - grid_from_mm) / kEdgeGridMm));
    if (k >= grid.size() || std::isnan(grid[k])) break;
    h.lines.push_back({t, grid[k]});
    h.s_mm.push_back(s);
  }
  h.mapped_lines = h.lines.size();
  // Beyond the map the surface is taken to stay at its last height for a while (kTailS, and
  // kPauseTailS for pause-and-adjust, which stops where the plan loses lines): a move
  // longer than the lead (a big step at high speed, or under the vibration limit) is then started
  // towards it, and given up by a soft stop if the map shows the surface elsewhere once the move
  // runs. Not up to a planned pause: X stands there.
  if (!h.lines.empty() && !until_mm) {
    const double last_mm = h.lines.back().surface_mm;
    const double t_end = h.lines.back().t_s;
    const double tail_s = pause_and_adjust_ ? kPauseTailS : kTailS;
    for (int i = 1; i * dt <= tail_s; ++i) {
      h.lines.push_back({t_end + i * dt, last_mm});
      h.s_mm.push_back(h.s_mm.back() + v * dt);
    }
  }
  return h;
}

VibrationLimit PlannedRefocus::vibration_limit() const {
  return {config_.max_vibration_px, config_.calibration.z_microstep_max_setting,
          kMaxVibrationReplans};
}

PlanStage PlannedRefocus::stage_from(double z0_mm) const {
  PlanStage st = stage_;
  st.z0_mm = z0_mm;
  return st;
}

PlanParams PlannedRefocus::plan_params(double horizon_s, bool vibration_limit) const {
  PlanParams p;
  p.dof_mm = config_.dof_mm;
  p.knot_period_s = kKnotTicks * config_.tick_period_s;
  p.z_step_mm = kZStepMm;
  p.first_move_s = config_.calibration.z_latency_s;
  p.max_move_s = std::clamp(horizon_s, p.knot_period_s, kMaxMoveS);
  p.no_vibration_artifacts = vibration_limit;
  p.vibration_above_setting = config_.calibration.z_microstep_max_setting;
  p.vibration_free_move_mm = kThesisFreeMoveMm * config_.max_vibration_px / kVisibleArtifactPx;
  p.start_height_always_allowed = true;
  p.move_cost_mm2 = kMoveCostMm2;
  p.miss_cost_mm2 = kMissCostMm2;
  return p;
}

void PlannedRefocus::refocus(const ScanObservation& obs, Output& out) {
  warn_travel(obs, out);
  if (obs.z_at_limit && !warned_limit_) {
    warned_limit_ = true;
    out.diagnostics.push_back(
        make_warning(obs.t, {{"z_counts", static_cast<double>(obs.z_counts)}},
                     "Z stage is at a travel end: focus cannot follow the surface further"));
  }
  if (!(prerun_.x_counts_per_s > 0)) return;
  switch (mode_) {
    case Mode::kMoving:
      check_pause(obs, out);
      if (mode_ != Mode::kMoving) return;
      if (!move_done(obs)) {
        consider_pause_while_moving(obs, out);
        if (!pause_at_mm_) consider_retarget(obs, out);
        return;
      }
      mode_ = Mode::kFollowing;
      [[fallthrough]];
    case Mode::kFollowing:
      check_pause(obs, out);
      if (mode_ == Mode::kFollowing) follow(obs, out);
      return;
    case Mode::kStopping:
      adjust_in_pause(obs, out);
      return;
    case Mode::kAdjusting:
      if (!move_done(obs)) return;
      back_up_in_pause(obs, out);
      return;
    case Mode::kBackingUp:
      back_up_in_pause(obs, out);
      return;
  }
}

void PlannedRefocus::follow(const ScanObservation& obs, Output& out) {
  if (obs.t < next_plan_t_) return;
  Horizon h = horizon(obs, pause_at_mm_);
  if (h.lines.size() < 2) return;
  const PlanStage st = stage_from(focal_mm(static_cast<double>(obs.z_counts)));
  PlanParams params = plan_params(h.lines.back().t_s, true);
  ZPlan plan = plan_z_trajectory(h.lines, st, params, &move_tables_);
  if (pause_and_adjust_ && !pause_at_mm_ && plan.out_of_dof_lines > 0) {
    std::vector<double> focal(h.mapped_lines);
    for (std::size_t i = 0; i < h.mapped_lines; ++i) {
      focal[i] = planned_focal_mm(plan, st, h.lines[i].t_s);
    }
    plan_pause(obs, edge_before(h, focal), plan.out_of_dof_lines, out);
    if (pause_at_mm_) {
      h = horizon(obs, pause_at_mm_);
      if (h.lines.size() < 2) return;
      params = plan_params(h.lines.back().t_s, true);
      plan = plan_z_trajectory(h.lines, st, params, &move_tables_);
    }
  }
  // Every plan, also one that waits, within the vibration limit by the forecast: waiting on moves
  // the limit will not allow when they come due would leave too late (vibration_limited_plan.h).
  if (config_.max_vibration_px < 1e9) {
    plan = keep_within_vibration_limit(std::move(plan), h.lines, st, params, vibration_,
                                       to_seconds(obs.t), vibration_limit());
  }
  if (plan.out_of_dof_lines > 0 && config_.max_vibration_px < 1e9 &&
      h.s_mm.front() > vibration_warned_until_mm_) {
    const ZPlan free =
        plan_z_trajectory(h.lines, st, plan_params(h.lines.back().t_s, false), &move_tables_);
    if (free.out_of_dof_lines < plan.out_of_dof_lines) {
      const double to_mm = h.s_mm[h.mapped_lines - 1];
      vibration_warned_until_mm_ = to_mm;
      out.diagnostics.push_back(make_warning(
          obs.t,
          {{"x_from_mm", h.s_mm.front()},
           {"x_to_mm", to_mm},
           {"lines", static_cast<double>(plan.out_of_dof_lines - free.out_of_dof_lines)}},
          format("the vibration limit (%.2f px) keeps Z too slow for the surface at x = %.1f-%.1f "
                 "mm: more of it out of focus than without",
                 config_.max_vibration_px, h.s_mm.front(), to_mm)));
    }
  }
  // Plan again when the first move is due, and meanwhile often enough to see new steps early.
  const double until_move_s =
      plan.moves.empty() ? kReplanS : plan.moves.front().start_s - params.first_move_s;
  if (!starts_now(plan, params)) {
    next_plan_t_ = obs.t + duration_from_seconds(std::min(kReplanS, until_move_s) -
                                                 0.5 * config_.tick_period_s);
    return;
  }
  send_move(obs, plan.moves.front().setting, plan.moves.front().target_mm, out);
}

bool PlannedRefocus::starts_now(const ZPlan& plan, const PlanParams& params) {
  return !plan.moves.empty() && plan.moves.front().start_s <= params.first_move_s + 1e-9;
}

void PlannedRefocus::send_move(const ScanObservation& obs, std::int64_t setting,
                               double target_focal_mm, Output& out, bool cut_short) {
  const std::optional<ZTarget> z = z_target(target_focal_mm);
  if (!z || z->counts == obs.z_counts) return;
  const std::int64_t target = z->counts;
  const double move_counts = static_cast<double>(target - obs.z_counts);
  out.commands.push_back(set_speed(AxisId::kZ, setting));
  push_z_move(*z, travel_, obs.t,
              pause_and_adjust_ ? "pause-and-adjust refocus" : "planned refocus", out);
  target_counts_ = target;
  sent_t_ = obs.t;
  seen_moving_ = false;
  const MoveProfile profile(
      std::abs(move_counts) / counts_per_mm(),
      stage_.speed_mm_s[static_cast<std::size_t>(setting - config_.speed_setting_min)],
      stage_.accel_mm_s2, stage_.decel_mm_s2);
  const double pause_s = cut_short ? config_.calibration.z_pause_s : 0.0;
  const double start_s = to_seconds(obs.t) + config_.calibration.z_latency_s + pause_s;
  expected_move_s_ = pause_s + profile.duration_s();
  move_ = RunningMove{start_s, focal_mm(static_cast<double>(obs.z_counts)),
                      focal_mm(static_cast<double>(target)), setting, profile};
  next_retarget_t_ = obs.t + duration_from_seconds(kReplanS - 0.5 * config_.tick_period_s);
  // Counts grow downwards: fewer counts raise the focal plane.
  vibration_.add_move({start_s, move_counts < 0 ? 1.0 : -1.0, profile,
                       setting > config_.calibration.z_microstep_max_setting});
  mode_ = mode_ == Mode::kStopping ? Mode::kAdjusting : Mode::kMoving;
  out.diagnostics.push_back(make_refocus(RefocusEvent{
      to_seconds(obs.t),
      scan_position_mm(static_cast<double>(obs.x_counts), prerun_, config_.calibration),
      -move_counts / prerun_.z_counts_per_laser_mm, setting, target, std::nullopt}));
}

bool PlannedRefocus::move_done(const ScanObservation& obs) {
  if (obs.z_moving) {
    seen_moving_ = true;
    return false;
  }
  if (seen_moving_ || std::llabs(obs.z_counts - target_counts_) <= kArrivedCounts) return true;
  // Never seen moving and not there: the stage ignored the command. Give up waiting after the
  // move's own time and a margin, and plan again from where it is.
  return to_seconds(obs.t - sent_t_) >
         config_.calibration.z_latency_s + expected_move_s_ + 5 * config_.tick_period_s;
}

void PlannedRefocus::warn_travel(const ScanObservation& obs, Output& out) {
  const auto mapped = map_.mapped_until_mm();
  if (!mapped) return;
  const double lo = focal_mm(static_cast<double>(config_.z_high_counts)) - config_.dof_mm;
  const double hi = focal_mm(static_cast<double>(config_.z_low_counts)) + config_.dof_mm;
  const double s_now =
      scan_position_mm(static_cast<double>(obs.x_counts), prerun_, config_.calibration);
  double s = std::max(travel_checked_until_mm_ + kTravelCheckMm, s_now);
  for (; s <= *mapped; s += kTravelCheckMm) {
    const auto z = map_.z_counts_at(s);
    if (!z) break;
    const double f = focal_mm(*z);
    const bool beyond = f < lo || f > hi;
    if (beyond && !beyond_travel_) {
      const double by_mm = f < lo ? lo - f : f - hi;
      out.diagnostics.push_back(make_warning(
          obs.t, {{"x_mm", s}, {"beyond_mm", by_mm}},
          format("the surface at x = %.1f mm is %.1f mm beyond the Z travel: focus is given up "
                 "there (the camera reaches it in %.1f s)",
                 s, by_mm, (s - s_now) / x_speed_mm_s())));
      out.diagnostics.push_back(make_diagnostic("focus_given_up", obs.t, {{"x_from_mm", s}}));
    } else if (!beyond && beyond_travel_) {
      out.diagnostics.push_back(make_diagnostic("focus_regained", obs.t, {{"x_mm", s}}));
    }
    beyond_travel_ = beyond;
    travel_checked_until_mm_ = s;
  }
}

}  // namespace lf

#include "lf/sim/oracle_driver.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>
#include <numbers>
#include <optional>
#include <utility>

#include "lf/core/move_profile.h"
#include "lf/core/vibration_model.h"
#include "lf/sim/line_defocus.h"

namespace lf::sim {
namespace {

// Lines are planned until this long after the camera line passes the scan length: the controller
// stops the scan at its next tick after that, plus the command latency.
constexpr double kPlanPastEndS = 0.5;
// The planner keeps targets this far inside the Z travel.
constexpr double kTravelMarginMm = 1.0;
// The longest full-step move allowed, from the loosest rule to the strictest (--no-vibration-
// artifacts); 1e9: no limit.
constexpr std::array<double, 7> kFullStepMoveLimitsMm{1e9, 12.0, 9.0, 7.0, 5.0, 3.0, 0.0};
// When no rung is free of artifacts: the knot period doubled up to this many times.
constexpr int kKnotDoublings = 4;
// Step ripple phases a plan's replay is checked at (replay()).
constexpr int kRipplePhases = 8;
// The lookahead oracle holds the last height in view this long past it, and tries moves up to
// this long: the planned policies' tail and longest move (planned_refocus_tuning.h).
constexpr double kLookaheadTailS = 1.0;
constexpr double kLookaheadMaxMoveS = 6.0;
// Where its beam meets the surface, to this along the beam's height.
constexpr double kBeamStepMm = 0.02;

}  // namespace

OracleOptions lookahead_oracle_options(double lookahead_mm, double tilt_deg) {
  OracleOptions o;
  o.lookahead_mm = lookahead_mm;
  o.lookahead_tilt_deg = tilt_deg;
  o.knot_period_s = 0.2;
  o.z_step_mm = 0.1;
  return o;
}

OracleDriver::OracleDriver(const Scene& scene, const RigConfig& rig, const SimParams& sim,
                           double scan_length_mm, const OracleOptions& options)
    : scene_(scene), rig_(rig), sim_(sim), scan_length_mm_(scan_length_mm), options_(options) {}

std::int64_t OracleDriver::step_of(double t_s) const { return std::llround(t_s / sim_.dt_s); }

double OracleDriver::scan_x_at(std::int64_t step) const {
  const auto it = std::upper_bound(line_steps_.begin(), line_steps_.end(), step);
  if (it == line_steps_.begin()) return line_x_mm_.empty() ? 0.0 : line_x_mm_.front();
  return line_x_mm_[static_cast<std::size_t>(it - line_steps_.begin()) - 1];
}

Time OracleDriver::step_time(std::int64_t step) const {
  return time_from_seconds(static_cast<double>(step) * sim_.dt_s);
}

std::int64_t OracleDriver::command_latency_steps(std::int64_t n0) const {
  const Duration latency = duration_from_seconds(rig_.timing.command_latency_s);
  std::int64_t steps = 1;
  while (step_time(n0 + steps) < step_time(n0) + latency) ++steps;
  return steps;
}

void OracleDriver::predict_lines(std::int64_t n0, const StageModel& x_now) {
  // As the harness takes them: X advances, then the lines due.
  lines_.clear();
  line_steps_.clear();
  line_x_mm_.clear();
  StageModel x = x_now;
  const double t0_s = to_seconds(step_time(n0));
  double end_s = std::numeric_limits<double>::infinity();
  std::int64_t frame = 0;
  for (std::int64_t n = n0;; ++n) {
    x.advance(sim_.dt_s);
    const double now_s = to_seconds(step_time(n));
    const double scan_x_mm = -x.travel_mm();
    while (t0_s + static_cast<double>(frame) * rig_.camera.frame_period_s <= now_s) {
      const double x_world_mm = scene_.scan_start_x_mm + scan_x_mm;
      lines_.push_back({now_s - t0_s, scene_.height_mm(x_world_mm, scene_.track_y_mm)});
      line_steps_.push_back(n);
      line_x_mm_.push_back(scan_x_mm);
      ++frame;
    }
    if (scan_x_mm >= scan_length_mm_ && end_s > now_s) end_s = now_s;
    if (now_s >= end_s + kPlanPastEndS || now_s - t0_s > sim_.max_time_s) break;
  }
}

PlanStage OracleDriver::plan_stage(const StageModel& z_now, double z_focal_mm) const {
  const double cpm = rig_.z.counts_per_mm;
  PlanStage stage;
  stage.z0_mm = z_focal_mm;
  stage.accel_mm_s2 = rig_.z.accel_mm_s2;
  stage.decel_mm_s2 = rig_.z.decel_mm_s2;
  stage.setting_min = options_.setting_min;
  for (std::int64_t s = options_.setting_min; s <= options_.setting_max; ++s) {
    stage.speed_mm_s.push_back(z_now.speed_counts_per_s(s) / cpm);
  }
  // Higher counts move the camera down: z_focal = z0 - (counts - counts0) / cpm.
  const double counts0 = z_now.position_counts();
  stage.z_min_mm = z_focal_mm - (static_cast<double>(rig_.z.limit_high_counts) - counts0) / cpm +
                   kTravelMarginMm;
  stage.z_max_mm =
      z_focal_mm - (static_cast<double>(rig_.z.limit_low_counts) - counts0) / cpm - kTravelMarginMm;
  return stage;
}

PlanParams OracleDriver::plan_params() const {
  PlanParams params;
  params.dof_mm = rig_.camera.dof_mm;
  params.knot_period_s = options_.knot_period_s;
  params.z_step_mm = options_.z_step_mm;
  params.first_move_s = static_cast<double>(latency_steps_) * sim_.dt_s;
  params.no_vibration_artifacts = options_.no_vibration_artifacts;
  return params;
}

bool OracleDriver::plan_and_replay(const PlanStage& stage, const PlanParams& params,
                                   const StageModel& z_now, double z_focal_mm) {
  plan_ = options_.lookahead_mm ? receding_plan(stage, params)
                                : plan_z_trajectory(lines_, stage, params);
  make_commands(start_step_, z_now.position_counts(), z_focal_mm);
  replayed_ = replay(z_now, z_focal_mm);
  return replayed_.jitter_lines == 0;
}

void OracleDriver::plan_under_loosest_rule(const PlanStage& stage, PlanParams params,
                                           const StageModel& z_now, double z_focal_mm) {
  // Without vibration artifacts: the loosest rule whose plan, replayed through the twin's
  // vibration model at every step ripple phase (replay()), shows no line off by more than the
  // visible threshold, so that the limit costs no focus it need not. The rules, loosest first: no
  // limit, full-step moves no longer than 12 ... 3 mm (the thesis saw artifacts from 5.4 mm on),
  // no full-step move at all, then moves further apart (the rocking mode is so lightly damped
  // that many small moves ring it up too).
  // Artifacts lessen as the rule tightens, though not strictly (each rung has its own best plan),
  // so the rungs are searched by bisection, which can miss a looser artifact-free rung lying
  // between two that are not. Without any artifact-free plan the strictest one is kept.
  int plans = 0;
  bool kept = false;
  ZPlan kept_plan;
  std::vector<StepCommand> kept_commands;
  Replay kept_replay;
  auto attempt = [&](double full_step_limit_mm, double knot_period_s) {
    params.vibration_free_move_mm = full_step_limit_mm;
    params.knot_period_s = knot_period_s;
    const bool still = plan_and_replay(stage, params, z_now, z_focal_mm);
    ++plans;
    if (still) {
      kept = true;
      kept_plan = plan_;
      kept_commands = commands_;
      kept_replay = replayed_;
    }
    return still;
  };
  const double knot_s = params.knot_period_s;
  if (!attempt(kFullStepMoveLimitsMm.front(), knot_s) && options_.no_vibration_artifacts) {
    int lo = 1, hi = static_cast<int>(kFullStepMoveLimitsMm.size()) - 1;
    while (lo <= hi) {  // the loosest rung in [lo, hi] without artifacts, if any
      const int mid = lo + (hi - lo) / 2;
      if (attempt(kFullStepMoveLimitsMm[static_cast<std::size_t>(mid)], knot_s)) {
        hi = mid - 1;
      } else {
        lo = mid + 1;
      }
    }
    for (int k = 1; !kept && k <= kKnotDoublings; ++k) {
      attempt(0.0, knot_s * std::pow(2.0, k));
    }
    if (kept) {
      plan_ = kept_plan;
      commands_ = kept_commands;
      replayed_ = kept_replay;
    }
  }
  replans_ = plans - 1;
}

Diagnostic OracleDriver::plan_diagnostic(double t_s) const {
  Diagnostic d;
  d.name = "oracle_plan";
  d.values = {
      {"t_s", t_s},
      {"lines", static_cast<double>(lines_.size())},
      {"moves", static_cast<double>(plan_.moves.size())},
      {"planned_out_of_dof_lines", static_cast<double>(plan_.out_of_dof_lines)},
      {"replayed_out_of_dof_lines", static_cast<double>(replayed_.out_of_dof_lines)},
      {"replayed_jitter_lines", static_cast<double>(replayed_.jitter_lines)},
      {"replayed_max_jitter_px", replayed_.max_jitter_px},
      {"vibration_replans", static_cast<double>(replans_)},
      {"planned_rms_defocus_mm",
       lines_.empty() ? 0.0
                      : std::sqrt(plan_.sum_sq_defocus_mm2 / static_cast<double>(lines_.size()))}};
  d.text = "oracle: Z trajectory planned from the exact surface";
  return d;
}

void OracleDriver::start(double t_s, const StageModel& x_now, const StageModel& z_now,
                         double z_focal_mm) {
  start_step_ = step_of(t_s);
  latency_steps_ = command_latency_steps(start_step_);
  predict_lines(start_step_, x_now);
  plan_under_loosest_rule(plan_stage(z_now, z_focal_mm), plan_params(), z_now, z_focal_mm);
  plan_diagnostic_ = plan_diagnostic(t_s);
  plan_reported_ = false;
}

std::optional<double> OracleDriver::beam_hit_mm(double camera_mm, double focal_mm) const {
  const double ahead_mm = camera_mm + *options_.lookahead_mm;
  const double tan_tilt = std::tan(options_.lookahead_tilt_deg * std::numbers::pi / 180.0);
  if (tan_tilt == 0.0) return ahead_mm;
  // Down the beam from the top of the sensor's range to its end; the first point at or under the
  // surface is where the spot is.
  const double top_mm = rig_.laser.standoff_mm - rig_.laser.range_start_mm;
  const double bottom_mm = rig_.laser.range_start_mm + rig_.laser.range_mm - rig_.laser.standoff_mm;
  for (double up_mm = top_mm; up_mm >= -bottom_mm; up_mm -= kBeamStepMm) {
    const double x_mm = ahead_mm + up_mm * tan_tilt;
    const double z_mm = focal_mm + up_mm;
    if (scene_.height_mm(scene_.scan_start_x_mm + x_mm, scene_.track_y_mm) >= z_mm) return x_mm;
  }
  return std::nullopt;
}

ZPlan OracleDriver::receding_plan(const PlanStage& stage, const PlanParams& params) const {
  PlanParams p = params;
  // A height left behind stays available, as in the planned policies: over a horizon that ends
  // on a step beyond reach, staying where it is can be the best plan.
  p.start_height_always_allowed = true;
  PlanStage st = stage;
  std::vector<PlanLine> horizon;
  double t_s = 0.0;  // when the next decision is made
  std::size_t from = 0;
  double seen_until_mm = -std::numeric_limits<double>::infinity();
  ZPlan out;
  while (true) {
    while (from < lines_.size() && lines_[from].t_s < t_s) ++from;
    if (from >= lines_.size()) break;
    // The camera line is at the last line taken by t_s (the first one before the camera starts).
    const double camera_mm = line_x_mm_[from > 0 ? from - 1 : 0];
    if (const auto hit = beam_hit_mm(camera_mm, planned_focal_mm(out, stage, t_s))) {
      seen_until_mm = std::max(seen_until_mm, *hit);
    }
    // Two lines scored per knot at most, as the planned policies score one per control tick with
    // knots two ticks apart: the search is as fast as theirs, hundreds of times over a scan.
    horizon.clear();
    auto take = [&](std::size_t i, double surface_mm) {
      const double t = lines_[i].t_s - t_s;
      if (horizon.empty() || t >= horizon.back().t_s + 0.5 * p.knot_period_s - 1e-9) {
        horizon.push_back({t, surface_mm});
      }
    };
    std::size_t i = from;
    for (; i < lines_.size() && line_x_mm_[i] <= seen_until_mm; ++i) take(i, lines_[i].surface_mm);
    if (horizon.empty()) take(from, lines_[from].surface_mm);
    const double seen_s = horizon.back().t_s;
    const double last_mm = horizon.back().surface_mm;
    for (; i < lines_.size() && lines_[i].t_s - t_s <= seen_s + kLookaheadTailS; ++i) {
      take(i, last_mm);
    }
    p.max_move_s = std::clamp(horizon.back().t_s, p.knot_period_s, kLookaheadMaxMoveS);
    const ZPlan plan = plan_z_trajectory(horizon, st, p);
    if (plan.moves.empty() || plan.moves.front().start_s > p.first_move_s + 1e-9) {
      t_s += p.knot_period_s;  // the next knot, with a knot's travel more in view
      continue;
    }
    PlannedMove m = plan.moves.front();
    const auto idx = static_cast<std::size_t>(m.setting - st.setting_min);
    const MoveProfile move(std::abs(m.target_mm - st.z0_mm), st.speed_mm_s.at(idx), st.accel_mm_s2,
                           st.decel_mm_s2);
    m.start_s += t_s;
    out.moves.push_back(m);
    st.z0_mm = m.target_mm;
    // The next decision, as early as lets its move start once this one is over.
    t_s = std::max(t_s + p.knot_period_s,
                   m.start_s + move.duration_s() + p.settle_margin_s - p.first_move_s);
  }
  for (const auto& line : lines_) {
    const double d = std::abs(planned_focal_mm(out, stage, line.t_s) - line.surface_mm);
    out.out_of_dof_lines += d > params.dof_mm ? 1 : 0;
    out.sum_sq_defocus_mm2 += d * d;
  }
  return out;
}

void OracleDriver::make_commands(std::int64_t n0, double counts0, double z_focal_mm) {
  // A command applied at step m moves the stage in that step's advance, so a move meant to start
  // at start_s is applied one step after it and issued the latency before that.
  const double cpm = rig_.z.counts_per_mm;
  commands_.clear();
  next_ = 0;
  double previous_mm = z_focal_mm;
  for (const auto& m : plan_.moves) {
    StepCommand c;
    c.issue_step = n0 + std::llround(m.start_s / sim_.dt_s) + 1 - latency_steps_;
    c.setting = m.setting;
    c.target_counts = std::llround(counts0 + (z_focal_mm - m.target_mm) * cpm);
    c.adjust_mm = m.target_mm - previous_mm;
    previous_mm = m.target_mm;
    commands_.push_back(c);
  }
}

OracleDriver::Replay OracleDriver::replay(StageModel z, double z_focal_mm) const {
  Replay out;
  if (line_steps_.empty()) return out;
  // The camera's rocking as the harness drives it; it starts at rest (what the pre-run left is
  // not known here, and has decayed to well under the threshold by the time the scan starts).
  // The step ripple's phase against the rocking is a property of the fitted model, not something
  // even a clairvoyant controller could set (it is where the step rate sweeps through the
  // resonance): the plan must keep the camera still at every phase, as the planned policies'
  // forecast assumes (vibration_forecast.h).
  std::vector<VibrationModel> vibration(kRipplePhases, VibrationModel(rig_.vibration));
  for (int p = 0; p < kRipplePhases; ++p) {
    vibration[static_cast<std::size_t>(p)].shift_ripple_clock(
        p / (kRipplePhases * rig_.vibration.frequency_hz));
  }
  std::vector<std::int64_t> jitter_lines(kRipplePhases, 0);
  const double travel0_mm = z.travel_mm();
  std::deque<std::pair<std::int64_t, AxisCommand>> pending;
  std::size_t next = 0, line = 0;
  for (std::int64_t n = start_step_; line < line_steps_.size(); ++n) {
    const Time now = time_from_seconds(static_cast<double>(n) * sim_.dt_s);
    while (!pending.empty() && pending.front().first <= n) {
      z.command(pending.front().second, now);
      pending.pop_front();
    }
    while (next < commands_.size() && commands_[next].issue_step <= n) {
      pending.emplace_back(n + latency_steps_, set_speed(AxisId::kZ, commands_[next].setting));
      pending.emplace_back(n + latency_steps_,
                           move_absolute(AxisId::kZ, commands_[next].target_counts));
      ++next;
    }
    z.advance(sim_.dt_s);
    for (auto& v : vibration) {
      v.advance(sim_.dt_s, z.acceleration_mm_s2(), z.velocity_mm_s(),
                z.moving() && z.full_step_mode());
    }
    while (line < line_steps_.size() && line_steps_[line] == n) {
      const double focal_mm = z_focal_mm - (z.travel_mm() - travel0_mm);
      out.out_of_dof_lines +=
          std::abs(focal_mm - lines_[line].surface_mm) > rig_.camera.dof_mm ? 1 : 0;
      for (std::size_t p = 0; p < vibration.size(); ++p) {
        const double jitter_px = std::abs(vibration[p].offset_mm()) / rig_.camera.gsd_mm;
        jitter_lines[p] += jitter_px > kVisibleJitterPx ? 1 : 0;
        out.max_jitter_px = std::max(out.max_jitter_px, jitter_px);
      }
      ++line;
    }
  }
  out.jitter_lines = *std::max_element(jitter_lines.begin(), jitter_lines.end());
  return out;
}

void OracleDriver::step(double t_s, Output& out) {
  if (!plan_reported_) {
    out.diagnostics.push_back(plan_diagnostic_);
    plan_reported_ = true;
  }
  const std::int64_t n = step_of(t_s);
  while (next_ < commands_.size() && commands_[next_].issue_step <= n) {
    const StepCommand& c = commands_[next_++];
    out.commands.push_back(set_speed(AxisId::kZ, c.setting));
    out.commands.push_back(move_absolute(AxisId::kZ, c.target_counts));
    out.diagnostics.push_back(make_refocus(
        RefocusEvent{t_s, scan_x_at(n), c.adjust_mm, c.setting, c.target_counts, std::nullopt},
        "oracle"));
  }
}

}  // namespace lf::sim

#include "lf/core/scan_controller.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <type_traits>

#include "lf/core/planned_refocus.h"
#include "lf/core/spot_target.h"
#include "lf/core/thesis_compat_refocus.h"
#include "lf/core/thesis_refocus.h"

namespace lf {
namespace {

// The thesis starts the scan with startBackward: a move 400000 counts away (7.8.4), 630 mm,
// beyond either end of its X travel.
constexpr std::int64_t kScanMoveCounts = 400000;
// The other policies move X this far past the scan's end: the scan ends at the first tick past
// its length, at most 0.7 mm further at high speed, with X still at full speed (it decelerates
// in the last 0.4 mm before its target). A rig's safe range then clamps, and warns about, only a
// scan longer than its X travel.
constexpr double kScanOverrunMm = 5.0;
// A valid reference distance is waited for this many ticks before the pre-run gives up.
constexpr int kReferenceWaitTicks = 20;
// X has reached a pre-run target when it reports this close to it at rest.
constexpr std::int64_t kArrivedCounts = 3;

// X speed from the timestamps of the positions reported while X moved forward: a least-squares
// slope over the middle 80 % of the move, which leaves out the acceleration and deceleration.
std::optional<double> fitted_speed_counts_per_s(const std::vector<std::pair<double, double>>& tx) {
  if (tx.size() < 4) return std::nullopt;
  const double t0 = tx.front().first, t1 = tx.back().first;
  const double lo = t0 + 0.1 * (t1 - t0), hi = t1 - 0.1 * (t1 - t0);
  double n = 0, st = 0, sx = 0;
  for (const auto& [t, x] : tx) {
    if (t < lo || t > hi) continue;
    n += 1;
    st += t;
    sx += x;
  }
  if (n < 3) return std::nullopt;
  const double mt = st / n, mx = sx / n;
  double stt = 0, stx = 0;
  for (const auto& [t, x] : tx) {
    if (t < lo || t > hi) continue;
    stt += (t - mt) * (t - mt);
    stx += (t - mt) * (x - mx);
  }
  if (stt <= 0) return std::nullopt;
  return std::abs(stx / stt);
}

}  // namespace

ScanController::ScanController(const ControllerConfig& config)
    : config_(config), z_travel_(config) {}
ScanController::~ScanController() = default;

ControllerState ScanController::state() const {
  switch (phase_) {
    case Phase::kIdle: return ControllerState::kIdle;
    case Phase::kScanning: return ControllerState::kScanning;
    case Phase::kDone: return ControllerState::kDone;
    case Phase::kFault: return ControllerState::kFault;
    default: return ControllerState::kPreRun;
  }
}

Output ScanController::handle(const Input& input) {
  Output out;
  std::visit(
      [&](const auto& in) {
        using T = std::decay_t<decltype(in)>;
        if constexpr (std::is_same_v<T, AxisState>) {
          on_axis(in);
        } else if constexpr (std::is_same_v<T, DisplacementSample>) {
          laser_ = screened(in, out);
        } else if constexpr (std::is_same_v<T, ZRequest>) {
          on_z_request(in, out);
        } else if constexpr (std::is_same_v<T, TimerTick>) {
          on_tick(in.t, out);
        } else if constexpr (std::is_same_v<T, OperatorRequest>) {
          if (in.kind == OperatorRequest::Kind::kStartScan) {
            start(in.t, out);
          } else if (phase_ != Phase::kDone && phase_ != Phase::kFault) {
            stop(out, Phase::kDone, "stopped by the operator");
          }
        }
      },
      input);
  guard_z_moves(time_of(input), out);
  out.state = state();
  const bool active = phase_ != Phase::kIdle && phase_ != Phase::kDone && phase_ != Phase::kFault;
  if (active && (std::holds_alternative<TimerTick>(input) ||
                 std::holds_alternative<OperatorRequest>(input))) {
    // The next tick is one period on, or earlier where a policy needs it (a timed stop).
    const Time next = time_of(input) + duration_from_seconds(config_.tick_period_s);
    out.wake_at = out.wake_at ? std::min(*out.wake_at, next) : next;
  }
  return out;
}

void ScanController::on_z_request(const ZRequest& r, Output& out) {
  if (config_.policy != FocusPolicy::kOracleDriven || phase_ != Phase::kScanning) {
    // Two drivers of one stage would fight; the request is dropped and the log says why.
    out.diagnostics.push_back(make_warning(
        r.t, {{"value", static_cast<double>(r.value)}},
        "Z request ignored: only a scanning controller with policy oracle-driven follows them "
        "(policy " +
            std::string(to_string(config_.policy)) + ", state " + std::string(to_string(state())) +
            ")"));
    return;
  }
  out.commands.push_back(r.kind == ZRequest::Kind::kMoveAbsolute
                             ? move_absolute(AxisId::kZ, r.value)
                             : set_speed(AxisId::kZ, r.value));
}

void ScanController::on_axis(const AxisState& s) {
  (s.axis == AxisId::kX ? x_track_ : z_track_).add(s.t_sample, s.position_counts);
  if (s.axis == AxisId::kX) {
    x_state_ = s;
    if (phase_ == Phase::kXForward && s.moving) {
      x_forward_track_.push_back({s.t_sample, s.position_counts});
    }
  } else {
    z_state_ = s;
  }
}

ScanObservation ScanController::observe(Time t) const {
  ScanObservation obs;
  obs.t = t;
  obs.x_counts = x_state_->position_counts;
  obs.z_counts = z_state_->position_counts;
  obs.x_moving = x_state_->moving;
  obs.z_moving = z_state_->moving;
  obs.z_at_limit = z_state_->limit_low || z_state_->limit_high;
  obs.laser = laser_;
  obs.laser_x_counts = static_cast<double>(obs.x_counts);
  obs.laser_z_counts = static_cast<double>(obs.z_counts);
  if (config_.calibration.laser_delay_s > 0 && laser_.valid()) {
    const Time measured = laser_.t_sample - duration_from_seconds(config_.calibration.laser_delay_s);
    obs.laser_x_counts = x_track_.at(measured).value_or(obs.laser_x_counts);
    obs.laser_z_counts = z_track_.at(measured).value_or(obs.laser_z_counts);
  }
  return obs;
}

std::int64_t ScanController::blind_area_counts() const {
  if (compat()) {
    // FOCUS_MEASUREMENT_DISPLACEMENT * FOCUS_XSTEPS_PER_MM, both ints: 13 * 631 = 8203 (defect 8).
    return static_cast<std::int64_t>(static_cast<int>(config_.calibration.laser_offset_mm) *
                                     static_cast<int>(config_.calibration.x_counts_per_mm));
  }
  return std::llround(config_.calibration.laser_offset_mm * config_.calibration.x_counts_per_mm);
}

void ScanController::start(Time t, Output& out) {
  if (phase_ != Phase::kIdle) return;
  if (!x_state_ || !z_state_) {
    stop(out, Phase::kFault, "no stage position received before the start");
    return;
  }
  if (!z_travel_.contains(z_state_->position_counts)) {
    // The pre-run returns Z to where it starts and every refocus aims relative to it: a start
    // outside the travel could be neither, so the operator moves Z inside first.
    stop(out, Phase::kFault,
         "Z is at " + std::to_string(z_state_->position_counts) +
             " counts, outside controller.z_low_counts..z_high_counts " +
             std::to_string(z_travel_.low_counts()) + ".." +
             std::to_string(z_travel_.high_counts()) + ": move it inside before the scan");
    return;
  }
  prerun_.x_initial_counts = x_state_->position_counts;
  prerun_.z_initial_counts = z_state_->position_counts;
  out.commands.push_back(set_speed(AxisId::kZ, config_.prerun_z_speed_setting));
  // Near the travel's end the calibration move is cut short: fewer pairs, the same fit.
  push_z_move(
      z_travel_.target(saturating_add(prerun_.z_initial_counts, config_.prerun_z_travel_counts)),
      z_travel_, t, "pre-run Z calibration move", out);
  out.diagnostics.push_back(make_diagnostic("phase", t, {}, "pre-run: Z steps/mm calibration"));
  phase_ = Phase::kZDown;
}

void ScanController::stop(Output& out, Phase end_phase, const std::string& why) {
  out.commands.push_back(stop_axis(AxisId::kX));
  out.commands.push_back(stop_axis(AxisId::kZ));
  out.commands.push_back(CameraCommand{CameraCommand::Kind::kStop});
  count_rejected_readings(out);
  out.end = RunEnd{end_phase == Phase::kFault ? RunEnd::Kind::kFault : RunEnd::Kind::kDone, why};
  phase_ = end_phase;
}

void ScanController::on_tick(Time t, Output& out) {
  if (phase_ == Phase::kIdle || phase_ == Phase::kDone || phase_ == Phase::kFault) return;
  if (x_state_->fault || z_state_->fault) {
    stop(out, Phase::kFault, "a stage reported a fault");
    return;
  }
  if (const auto why = x_limit_reached()) {
    stop(out, Phase::kFault, *why);
    return;
  }
  const ScanObservation obs = observe(t);
  switch (phase_) {
    case Phase::kZDown:
      on_z_down(obs, out);
      break;
    case Phase::kZUp:
      on_z_up(obs, out);
      break;
    case Phase::kXBack:
      x_reference_counts_ = prerun_.x_initial_counts + blind_area_counts();
      survey_end_counts_ = x_reference_counts_ + reference_survey_counts();
      out.commands.push_back(set_speed(AxisId::kX, config_.scan_speed_setting));
      out.commands.push_back(move_absolute(AxisId::kX, survey_end_counts_));
      phase_ = Phase::kXBackWait;
      break;
    case Phase::kXBackWait:
    case Phase::kXReturnToReference:
      on_reference_survey(obs, out);
      break;
    case Phase::kXForward:
      if (obs.x_moving) {
        ++prerun_tick_counter_;
        refocus_->add_sample(obs);
      } else {
        finish_x_speed(obs, out);
      }
      break;
    case Phase::kScanning:
      on_scanning(obs, out);
      break;
    default:
      break;
  }
}

void ScanController::on_z_down(const ScanObservation& obs, Output& out) {
  if (obs.z_moving) {
    if (compat()) {
      compat_pairs_.add(obs.laser.valid() ? obs.laser.distance_mm : 0.0, obs.z_counts);
    } else if (obs.laser.valid()) {
      pairs_.push_back({obs.laser.distance_mm, std::llround(obs.laser_z_counts)});
    }
    return;
  }
  out.commands.push_back(set_speed(AxisId::kZ, config_.prerun_z_speed_setting));
  push_z_move(z_travel_.target(prerun_.z_initial_counts), z_travel_, obs.t, "pre-run Z return",
              out);
  phase_ = Phase::kZUp;
}

void ScanController::on_z_up(const ScanObservation& obs, Output& out) {
  if (!obs.z_moving) {
    finish_z_calibration(obs.t, out);
    return;
  }
  // Correct arithmetic uses the way back too: the sensor's averaging lag biases the two
  // directions in opposite ways, so together they cancel.
  if (!compat() && obs.laser.valid()) {
    pairs_.push_back({obs.laser.distance_mm, std::llround(obs.laser_z_counts)});
  }
}

void ScanController::on_reference_survey(const ScanObservation& obs, Output& out) {
  const bool back = phase_ == Phase::kXBackWait;
  if (obs.x_moving) {
    if (!compat() && obs.laser.valid() && config_.calibration.laser_tilt_deg > 0) {
      (back ? back_move_ : survey_)
          .push_back({scan_position_mm(obs.laser_x_counts, prerun_, config_.calibration),
                      obs.laser.distance_mm});
    }
    return;
  }
  if (!surveyed()) {
    take_reference(obs, out);
    return;
  }
  if (std::llabs(obs.x_counts - (back ? survey_end_counts_ : x_reference_counts_)) >
      kArrivedCounts) {
    // Not started yet, or stopped short.
    if (++reference_wait_ticks_ > kReferenceWaitTicks) {
      stop(out, Phase::kFault, "X did not reach the end of the pre-run's survey move");
    }
    return;
  }
  reference_wait_ticks_ = 0;
  if (back) {
    out.commands.push_back(move_absolute(AxisId::kX, x_reference_counts_));
    phase_ = Phase::kXReturnToReference;
    return;
  }
  take_reference(obs, out);
}

void ScanController::on_scanning(const ScanObservation& obs, Output& out) {
  const double s_mm = static_cast<double>(prerun_.x_initial_counts - obs.x_counts) /
                      config_.calibration.x_counts_per_mm;
  if (s_mm >= config_.scan_length_mm) {
    stop(out, Phase::kDone, "scan length reached");
    return;
  }
  if (config_.policy != FocusPolicy::kNone && config_.policy != FocusPolicy::kOracleDriven) {
    refocus_->refocus(obs, out);
  }
  refocus_->add_sample(obs);
}

void ScanController::take_reference(const ScanObservation& obs, Output& out) {
  if (!compat() && !obs.laser.valid()) {
    if (++reference_wait_ticks_ > kReferenceWaitTicks) {
      stop(out, Phase::kFault, "no valid laser distance at the camera line for the reference");
    }
    return;
  }
  // mInitialDisp = getDisplacement(): 0 when invalid in the thesis code.
  prerun_.reference_distance_mm = obs.laser.valid() ? obs.laser.distance_mm : 0.0;
  if (surveyed()) correct_reference_for_footprint(obs, out);
  correct_for_tilt(obs.t, out);
  check_z_counts_per_mm(obs.t, out);
  x_last_refocus_counts_ = obs.x_counts;
  out.commands.push_back(set_speed(AxisId::kX, config_.scan_speed_setting));
  out.commands.push_back(move_absolute(AxisId::kX, prerun_.x_initial_counts));
  x_forward_track_.clear();
  phase_ = Phase::kXForward;
  if (compat()) {
    refocus_ = std::make_unique<ThesisCompatRefocus>(config_, prerun_, x_last_refocus_counts_);
  } else if (config_.policy == FocusPolicy::kPlanned ||
             config_.policy == FocusPolicy::kPauseAndAdjust) {
    refocus_ = std::make_unique<PlannedRefocus>(config_, prerun_,
                                                config_.policy == FocusPolicy::kPauseAndAdjust);
  } else {
    refocus_ = std::make_unique<ThesisRefocus>(config_, prerun_);
  }
}

void ScanController::finish_z_calibration(Time t, Output& out) {
  if (compat()) {
    prerun_.z_counts_per_laser_mm = compat_pairs_.steps_per_mm();
    prerun_.z_counts_per_laser_mm_stderr = 0.0;
  } else {
    const auto fit = fit_counts_per_mm(pairs_);
    if (fit) {
      prerun_.z_counts_per_laser_mm = std::abs(fit->slope);
      prerun_.z_counts_per_laser_mm_stderr = fit->slope_stderr;
    }
  }
  if (!(prerun_.z_counts_per_laser_mm > 0)) {
    stop(out, Phase::kFault, "pre-run Z calibration got too few valid laser readings");
    return;
  }
  out.diagnostics.push_back(make_diagnostic(
      "z_calibration", t,
      {{"z_steps_per_mm", prerun_.z_counts_per_laser_mm},
       {"z_steps_per_mm_stderr", prerun_.z_counts_per_laser_mm_stderr},
       {"pairs", static_cast<double>(compat() ? compat_pairs_.pairs().size() : pairs_.size())}}));
  phase_ = Phase::kXBack;
}

void ScanController::correct_for_tilt(Time t, Output& out) {
  if (compat() || !(config_.calibration.laser_tilt_deg > 0)) return;
  const auto c = tilt_corrected_counts_per_mm(pairs_, back_move_, prerun_.reference_distance_mm,
                                              config_.calibration.laser_offset_mm,
                                              config_.calibration.laser_tilt_deg);
  if (!c) {
    out.diagnostics.push_back(make_warning(
        t, {}, "too few laser readings on the move back to correct Z counts/mm for the tilt"));
    return;
  }
  const double raw = prerun_.z_counts_per_laser_mm;
  prerun_.z_counts_per_laser_mm = c->counts_per_mm.value;
  prerun_.z_counts_per_laser_mm_stderr = c->counts_per_mm.uncertainty;
  out.diagnostics.push_back(
      make_diagnostic("tilt_correction", t,
                      {{"surface_slope", c->surface_slope.value},
                       {"surface_slope_stderr", c->surface_slope.uncertainty},
                       {"spot_mm", c->spot_mm},
                       {"z_steps_per_mm_uncorrected", raw},
                       {"z_steps_per_mm", prerun_.z_counts_per_laser_mm},
                       {"readings", static_cast<double>(c->surface_readings)}}));
}

void ScanController::check_z_counts_per_mm(Time t, Output& out) {
  if (compat()) return;
  const CalibrationBelief& cal = config_.calibration;
  const double flat = flat_counts_per_laser_mm(cal.z_counts_per_mm, cal.laser_tilt_deg);
  const double measured = prerun_.z_counts_per_laser_mm;
  const double off = measured / flat - 1.0;
  if (std::abs(off) <= kPrerunCountsTolerance) return;
  // The laser's spot on a step's edge or wall while Z moved (an object too near the start): the
  // readings follow the spot across the edge, not Z. Left so, every refocus would be off by the
  // same factor, the whole scan out of focus. A calibrated value is this rig's and replaces it;
  // the thesis's is only another rig's, and a warning is all it gives.
  const bool calibrated = cal.z_counts_per_mm > 0;
  char text[400];
  if (calibrated) {
    std::snprintf(text, sizeof text,
                  "pre-run: Z moved %.0f counts per mm of laser reading, %+.0f %% off the "
                  "calibrated %.0f of flat ground: the laser's spot was on an edge or a step; the "
                  "scan uses %.0f (leave flat ground under the spot, %.1f mm ahead of the camera "
                  "line, at the start)",
                  measured, 100.0 * off, flat, flat, cal.laser_offset_mm);
  } else {
    std::snprintf(text, sizeof text,
                  "pre-run: Z moved %.0f counts per mm of laser reading, %+.0f %% off the %.0f "
                  "of the thesis's rig on flat ground: the laser's spot was probably on an edge "
                  "or a step, and every refocus will be off by that much (leave flat ground under "
                  "the spot, %.1f mm ahead of the camera line, at the start; with 'linefocus "
                  "calibrate tilt' the scan uses the calibrated value instead)",
                  measured, 100.0 * off, flat, cal.laser_offset_mm);
  }
  out.diagnostics.push_back(make_warning(
      t, {{"z_steps_per_mm_measured", measured}, {"z_steps_per_mm", calibrated ? flat : measured}},
      text));
  if (!calibrated) return;
  prerun_.z_counts_per_laser_mm = flat;
  prerun_.z_counts_per_laser_mm_stderr = 0.0;  // the calibration's, in the calibration file
}

void ScanController::finish_x_speed(const ScanObservation& obs, Output& out) {
  const double steps_travelled = static_cast<double>(std::llabs(obs.x_counts - x_last_refocus_counts_));
  if (compat()) {
    // time_spent_ms = mPreRunCounter * FOCUS_FRAMERATE: the nominal tick, not a clock (defect 3).
    const double time_spent_ms = prerun_tick_counter_ * std::round(config_.tick_period_s * 1000);
    prerun_.x_counts_per_s = time_spent_ms > 0 ? steps_travelled * 1000 / time_spent_ms : 0.0;
  } else {
    std::vector<std::pair<double, double>> tx;
    tx.reserve(x_forward_track_.size());
    for (const auto& p : x_forward_track_) {
      tx.emplace_back(to_seconds(p.t), static_cast<double>(p.counts));
    }
    prerun_.x_counts_per_s = fitted_speed_counts_per_s(tx).value_or(0.0);
  }
  if (!(prerun_.x_counts_per_s > 0)) {
    stop(out, Phase::kFault, "pre-run could not measure the X speed");
    return;
  }
  out.prerun =
      PreRunSummary{obs.t,
                    prerun_.z_counts_per_laser_mm,
                    prerun_.z_counts_per_laser_mm_stderr,
                    prerun_.x_counts_per_s,
                    prerun_.reference_distance_mm,
                    surveyed() ? std::optional(prerun_.reference_footprint_bias_mm) : std::nullopt};
  out.commands.push_back(set_speed(AxisId::kX, config_.scan_speed_setting));
  prerun_.x_scan_target_counts =
      compat() ? obs.x_counts - kScanMoveCounts
               : prerun_.x_initial_counts - std::llround((config_.scan_length_mm + kScanOverrunMm) *
                                                         config_.calibration.x_counts_per_mm);
  out.commands.push_back(move_absolute(AxisId::kX, prerun_.x_scan_target_counts));
  out.commands.push_back(CameraCommand{CameraCommand::Kind::kStart});
  refocus_->scan_started(prerun_.x_counts_per_s, prerun_.x_scan_target_counts);
  phase_ = Phase::kScanning;
}

}  // namespace lf

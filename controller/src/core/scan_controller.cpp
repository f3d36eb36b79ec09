#include "lf/core/scan_controller.h"

#include <algorithm>
#include <string>
#include <type_traits>

#include "lf/core/planned_refocus.h"
#include "lf/core/thesis_compat_prerun.h"
#include "lf/core/thesis_compat_refocus.h"
#include "lf/core/thesis_prerun.h"
#include "lf/core/thesis_refocus.h"

namespace lf {

ScanController::ScanController(const ControllerConfig& config)
    : config_(config), z_travel_(config_) {
  if (config_.policy == FocusPolicy::kThesisCompat) {
    prerun_ = std::make_unique<ThesisCompatPreRun>(config_, z_travel_);
  } else {
    prerun_ = std::make_unique<ThesisPreRun>(config_, z_travel_);
  }
}
ScanController::~ScanController() = default;

ControllerState ScanController::state() const {
  switch (phase_) {
    case Phase::kIdle: return ControllerState::kIdle;
    case Phase::kScanning: return ControllerState::kScanning;
    case Phase::kDone: return ControllerState::kDone;
    case Phase::kFault: return ControllerState::kFault;
    case Phase::kPreRun: return ControllerState::kPreRun;
  }
  return ControllerState::kFault;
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
    if (phase_ == Phase::kPreRun) prerun_->on_x_report(s);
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
  prerun_->start(t, x_state_->position_counts, z_state_->position_counts, out);
  phase_ = Phase::kPreRun;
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
  if (phase_ == Phase::kPreRun) {
    on_prerun(obs, out);
  } else {
    on_scanning(obs, out);
  }
}

void ScanController::on_prerun(const ScanObservation& obs, Output& out) {
  switch (prerun_->on_tick(obs, out)) {
    case PreRunStatus::kBusy:
      break;
    case PreRunStatus::kReferenceTaken:
      refocus_ = make_policy(obs.x_counts);
      break;
    case PreRunStatus::kBlindAreaReading:
      refocus_->add_sample(obs);
      break;
    case PreRunStatus::kDone:
      start_scan(obs, out);
      break;
    case PreRunStatus::kFailed:
      stop(out, Phase::kFault, prerun_->failure());
      break;
  }
}

std::unique_ptr<RefocusPolicy> ScanController::make_policy(std::int64_t x_counts) const {
  const PreRunResult& prerun = prerun_->result();
  switch (config_.policy) {
    case FocusPolicy::kThesisCompat:
      return std::make_unique<ThesisCompatRefocus>(config_, prerun, x_counts);
    case FocusPolicy::kPlanned:
    case FocusPolicy::kPauseAndAdjust:
      return std::make_unique<PlannedRefocus>(config_, prerun,
                                              config_.policy == FocusPolicy::kPauseAndAdjust);
    case FocusPolicy::kNone:
    case FocusPolicy::kThesis:
    case FocusPolicy::kOracleDriven:
      break;
  }
  // kNone and kOracleDriven never call refocus(); the thesis policy still keeps the samples.
  return std::make_unique<ThesisRefocus>(config_, prerun);
}

void ScanController::start_scan(const ScanObservation& obs, Output& out) {
  const PreRunResult& prerun = prerun_->result();
  out.prerun = prerun_->summary(obs.t);
  out.commands.push_back(set_speed(AxisId::kX, config_.scan_speed_setting));
  out.commands.push_back(move_absolute(AxisId::kX, prerun.x_scan_target_counts));
  out.commands.push_back(CameraCommand{CameraCommand::Kind::kStart});
  refocus_->scan_started(prerun.x_counts_per_s, prerun.x_scan_target_counts);
  phase_ = Phase::kScanning;
}

void ScanController::on_scanning(const ScanObservation& obs, Output& out) {
  const PreRunResult& prerun = prerun_->result();
  const double s_mm = static_cast<double>(prerun.x_initial_counts - obs.x_counts) /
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

}  // namespace lf

#include "lf/core/calibration_procedure.h"

#include <cstdlib>
#include <type_traits>

namespace lf {

CalibrationProcedure::CalibrationProcedure(double tick_s, double laser_delay_s)
    : tick_s_(tick_s), laser_delay_s_(laser_delay_s) {}

ControllerState CalibrationProcedure::state() const {
  switch (phase_) {
    case Phase::kIdle:
      return ControllerState::kIdle;
    case Phase::kDone:
      return ControllerState::kDone;
    case Phase::kFault:
      return ControllerState::kFault;
    default:
      return ControllerState::kCalibrating;
  }
}

Output CalibrationProcedure::handle(const Input& input) {
  Output out;
  std::visit(
      [&](const auto& in) {
        using T = std::decay_t<decltype(in)>;
        if constexpr (std::is_same_v<T, AxisState>) {
          on_axis(in);
        } else if constexpr (std::is_same_v<T, DisplacementSample>) {
          on_laser(in);
        } else if constexpr (std::is_same_v<T, TimerTick>) {
          if (phase_ != Phase::kRunning) return;
          if (x_state_->fault || z_state_->fault) {
            fail(out, "a stage reported a fault");
            return;
          }
          step(in.t, out);
        } else if constexpr (std::is_same_v<T, CameraWindow>) {
          if (phase_ == Phase::kRunning) on_camera_window(in, out);
        } else if constexpr (std::is_same_v<T, OperatorRequest>) {
          if (in.kind == OperatorRequest::Kind::kStartScan) {
            if (phase_ != Phase::kIdle) return;
            if (!x_state_ || !z_state_) {
              fail(out, "no stage position received before the start");
              return;
            }
            phase_ = Phase::kRunning;
            begin(in.t, out);
          } else if (phase_ == Phase::kRunning || phase_ == Phase::kIdle) {
            fail(out, "stopped by the operator");
          }
        }
      },
      input);
  out.state = state();
  if (phase_ == Phase::kRunning && (std::holds_alternative<TimerTick>(input) ||
                                    std::holds_alternative<OperatorRequest>(input))) {
    out.wake_at = time_of(input) + duration_from_seconds(tick_s_);
  }
  return out;
}

void CalibrationProcedure::on_axis(const AxisState& s) {
  (s.axis == AxisId::kX ? x_state_ : z_state_) = s;
  (s.axis == AxisId::kX ? x_track_ : z_track_).add(s.t_sample, s.position_counts);
  MoveWatch& w = watch(s.axis);
  if (w.active && s.moving) w.seen_moving = true;
}

void CalibrationProcedure::on_laser(const DisplacementSample& s) {
  if (!recording_on_) return;
  // The application polls the newest output; the same reading polled twice is one reading.
  if (last_laser_t_ && s.t_sample <= *last_laser_t_) return;
  last_laser_t_ = s.t_sample;
  const Time t = s.t_sample - duration_from_seconds(laser_delay_s_);
  TaggedReading r;
  r.t_s = to_seconds(t);
  r.x_counts = x_track_.at(t).value_or(0.0);
  r.z_counts = z_track_.at(t).value_or(0.0);
  r.valid = s.valid();
  r.distance_mm = r.valid ? s.distance_mm : 0.0;
  recording_.push_back(r);
}

void CalibrationProcedure::move_axis(AxisId axis, std::int64_t target_counts,
                                     std::int64_t speed_setting, Output& out) {
  out.commands.push_back(set_speed(axis, speed_setting));
  out.commands.push_back(move_absolute(axis, target_counts));
  watch(axis) = MoveWatch{true, false, target_counts, false};
}

void CalibrationProcedure::stop_axis_now(AxisId axis, Output& out) {
  out.commands.push_back(stop_axis(axis));
  watch(axis) = MoveWatch{true, true, 0, true};
}

bool CalibrationProcedure::move_done(AxisId axis) const {
  const MoveWatch& w = watch(axis);
  if (!w.active) return true;
  const AxisState& s = axis_state(axis);
  if (s.moving) return false;
  // Not moving: over once it has been seen moving, or when it never had to move. A report from
  // before the command took effect shows neither.
  return w.seen_moving || (!w.is_stop && std::llabs(s.position_counts - w.target_counts) <= 1);
}

void CalibrationProcedure::start_recording() {
  recording_on_ = true;
  recording_.clear();
}

Sweep CalibrationProcedure::take_recording() {
  recording_on_ = false;
  Sweep out;
  out.swap(recording_);
  return out;
}

void CalibrationProcedure::finish(Output& out, Diagnostic result, std::string why) {
  out.diagnostics.push_back(std::move(result));
  out.end = RunEnd{RunEnd::Kind::kDone, std::move(why)};
  phase_ = Phase::kDone;
}

void CalibrationProcedure::fail(Output& out, const std::string& why) {
  out.commands.push_back(stop_axis(AxisId::kX));
  out.commands.push_back(stop_axis(AxisId::kZ));
  out.end = RunEnd{RunEnd::Kind::kFault, why};
  failure_ = why;
  phase_ = Phase::kFault;
}

const AxisState& CalibrationProcedure::axis_state(AxisId axis) const {
  return axis == AxisId::kX ? *x_state_ : *z_state_;
}

const PositionTrack& CalibrationProcedure::track(AxisId axis) const {
  return axis == AxisId::kX ? x_track_ : z_track_;
}

}  // namespace lf

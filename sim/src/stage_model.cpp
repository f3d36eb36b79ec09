#include "lf/sim/stage_model.h"

#include <algorithm>
#include <cmath>

namespace lf::sim {

StageModel::StageModel(AxisId id, const StageParams& params)
    : id_(id), params_(params), position_counts_(static_cast<double>(params.start_counts)) {}

double StageModel::speed_counts_per_s(std::int64_t setting) const {
  const double v = params_.speed_gain_counts_per_s * static_cast<double>(std::max<std::int64_t>(setting, 1)) +
                   params_.speed_offset_counts_per_s;
  return std::clamp(v, 1.0, params_.max_speed_mm_s * params_.counts_per_mm);
}

double StageModel::travel_mm() const {
  return (physical_counts() - static_cast<double>(params_.start_counts)) / params_.counts_per_mm;
}

double StageModel::velocity_mm_s() const {
  return direction_ * speed_counts_per_s_ / params_.counts_per_mm;
}

AxisState StageModel::state(Time now) const {
  AxisState s;
  s.axis = id_;
  s.position_counts = std::llround(position_counts_);
  s.moving = moving();
  s.limit_low = limit_low_;
  s.limit_high = limit_high_;
  s.t_sample = now;
  return s;
}

void StageModel::report(Time now, Inbox& inbox) { inbox.push(state(now)); }

void StageModel::begin_move(double target_counts) {
  target_counts_ = target_counts;
  cruise_counts_per_s_ = speed_counts_per_s(speed_setting_);
  if (std::abs(target_counts_ - position_counts_) < 0.5) {
    mode_ = Mode::kIdle;
    return;
  }
  direction_ = target_counts_ > position_counts_ ? 1.0 : -1.0;
  speed_counts_per_s_ = 0.0;
  mode_ = Mode::kMoving;
}

void StageModel::command(const AxisCommand& command, Time /*now*/) {
  switch (command.kind) {
    case AxisCommand::Kind::kSetSpeed:
      speed_setting_ = command.value;
      break;
    case AxisCommand::Kind::kStop:
      pending_target_.reset();
      if (mode_ == Mode::kMoving) {
        mode_ = Mode::kStopping;
      } else if (mode_ == Mode::kPausing) {
        mode_ = Mode::kIdle;
      }
      break;
    case AxisCommand::Kind::kMoveAbsolute:
    case AxisCommand::Kind::kMoveRelative: {
      const double target = command.kind == AxisCommand::Kind::kMoveAbsolute
                                ? static_cast<double>(command.value)
                                : std::round(position_counts_) + static_cast<double>(command.value);
      if (mode_ == Mode::kIdle) {
        begin_move(target);
      } else {
        // A new command during a move: the controller stops the motor, pauses, then starts the
        // new move from rest.
        speed_counts_per_s_ = 0.0;
        pending_target_ = target;
        pause_left_s_ = params_.pause_s;
        mode_ = Mode::kPausing;
      }
      break;
    }
  }
}

void StageModel::advance(double dt_s) {
  const double a = params_.accel_mm_s2 * params_.counts_per_mm;
  const double d = params_.decel_mm_s2 * params_.counts_per_mm;
  const double v_before = direction_ * speed_counts_per_s_;
  switch (mode_) {
    case Mode::kIdle:
      break;
    case Mode::kPausing:
      pause_left_s_ -= dt_s;
      if (pause_left_s_ <= 0 && pending_target_) {
        const double target = *pending_target_;
        pending_target_.reset();
        begin_move(target);
      }
      break;
    case Mode::kStopping:
      speed_counts_per_s_ = std::max(0.0, speed_counts_per_s_ - d * dt_s);
      position_counts_ += direction_ * speed_counts_per_s_ * dt_s;
      if (speed_counts_per_s_ <= 0) mode_ = Mode::kIdle;
      break;
    case Mode::kMoving: {
      const double remaining = std::abs(target_counts_ - position_counts_);
      // The fastest end-of-step speed from which the stage still stops at the target decelerating
      // at d: v_end^2 = 2 d (remaining - step) with step = (v + v_end) dt / 2, solved for v_end.
      const double v = speed_counts_per_s_;
      const double slack = std::max(remaining - 0.5 * v * dt_s, 0.0);
      const double v_stop = 0.5 * (-d * dt_s + std::sqrt(d * d * dt_s * dt_s + 8.0 * d * slack));
      const double v_next = std::max(0.0, std::min({cruise_counts_per_s_, v + a * dt_s, v_stop}));
      // Trapezoidal rule: the step covers the mean of the speeds at its two ends.
      double step = 0.5 * (v + v_next) * dt_s;
      if (v_next == 0.0 && step <= 0.0) step = remaining;  // creeping onto the last fraction
      if (step >= remaining) {
        position_counts_ = target_counts_;
        speed_counts_per_s_ = 0.0;
        mode_ = Mode::kIdle;
      } else {
        position_counts_ += direction_ * step;
        speed_counts_per_s_ = v_next;
      }
      if (speed_setting_ > params_.slip_above_setting) {
        lost_counts_ += direction_ * std::min(step, remaining) * params_.slip_fraction;
      }
      break;
    }
  }
  // Limit switches sit on the mechanics, so they see the physical position: motion stops at once.
  const double low = static_cast<double>(params_.limit_low_counts);
  const double high = static_cast<double>(params_.limit_high_counts);
  limit_low_ = physical_counts() <= low;
  limit_high_ = physical_counts() >= high;
  if ((limit_low_ && direction_ < 0) || (limit_high_ && direction_ > 0)) {
    position_counts_ = std::clamp(physical_counts(), low, high) + lost_counts_;
    if (mode_ == Mode::kMoving || mode_ == Mode::kStopping) {
      speed_counts_per_s_ = 0.0;
      mode_ = Mode::kIdle;
    }
  }
  const double v_after = direction_ * speed_counts_per_s_;
  last_accel_mm_s2_ = (v_after - v_before) / dt_s / params_.counts_per_mm;
}

}  // namespace lf::sim

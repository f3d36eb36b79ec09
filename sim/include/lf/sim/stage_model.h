#pragma once
// A stepper stage as the 8SMC1 drives it: native counts, an integer speed setting mapped to
// counts/s, trapezoidal moves (accelerate, cruise, decelerate), a short pause when a new command
// arrives during a move, soft stop, and limit switches at the travel ends.
#include <cstdint>
#include <optional>

#include "lf/io/devices.h"

namespace lf::sim {

struct StageParams {
  double counts_per_mm = 631.0;  ///< true counts per mm of travel (calibrations estimate it)
  /// counts/s = speed_gain * setting + speed_offset, capped at max_speed_mm_s.
  double speed_gain_counts_per_s = 8.8;
  double speed_offset_counts_per_s = 0.0;
  double max_speed_mm_s = 10.0;
  double accel_mm_s2 = 20.0;
  double decel_mm_s2 = 20.0;
  double pause_s = 0.08;  ///< "The stage will pause slightly when issued a new command."
  std::int64_t start_counts = 1000000;  ///< the thesis sets every position to 1000000 at start
  std::int64_t limit_low_counts = 0;
  std::int64_t limit_high_counts = 2000000;
  /// Above this setting the motor slips: the counter keeps counting but the stage moves this
  /// fraction less ("above 1000 makes z-stage occasionally slip and lose track of position").
  std::int64_t slip_above_setting = 1000;
  double slip_fraction = 0.03;
  /// Settings up to this run in 1/8-microstep mode, above in full-step mode (8SMC1 divisor rule);
  /// full-step mode is what makes the camera vibrate.
  std::int64_t microstep_max_setting = 600;
};

class StageModel final : public Axis {
 public:
  StageModel(AxisId id, const StageParams& params);

  AxisId id() const override { return id_; }
  void command(const AxisCommand& command, Time now) override;
  void report(Time now, Inbox& inbox) override;

  /// Advances the motion by dt_s seconds.
  void advance(double dt_s);

  /// Counts moved per second at a speed setting (the mapping a velocity calibration discovers).
  double speed_counts_per_s(std::int64_t setting) const;
  /// The step counter: what the controller is told.
  double position_counts() const { return position_counts_; }
  /// Counts the motor really moved (differs from the counter once it has slipped).
  double physical_counts() const { return position_counts_ - lost_counts_; }
  /// True travel from the start position in mm (positive towards higher counts).
  double travel_mm() const;
  bool full_step_mode() const { return speed_setting_ > params_.microstep_max_setting; }
  double velocity_mm_s() const;  ///< signed, towards higher counts
  double acceleration_mm_s2() const { return last_accel_mm_s2_; }
  bool moving() const { return mode_ != Mode::kIdle; }
  std::int64_t speed_setting() const { return speed_setting_; }
  bool at_limit_low() const { return limit_low_; }
  bool at_limit_high() const { return limit_high_; }
  AxisState state(Time now) const;

 private:
  enum class Mode { kIdle, kMoving, kPausing, kStopping };
  void begin_move(double target_counts);

  AxisId id_;
  StageParams params_;
  double position_counts_;
  double speed_counts_per_s_ = 0.0;  ///< magnitude along direction_
  double direction_ = 1.0;
  double last_accel_mm_s2_ = 0.0;
  Mode mode_ = Mode::kIdle;
  double target_counts_ = 0.0;
  double cruise_counts_per_s_ = 0.0;
  double pause_left_s_ = 0.0;
  std::optional<double> pending_target_;
  std::int64_t speed_setting_ = 100;
  bool limit_low_ = false, limit_high_ = false;
  double lost_counts_ = 0.0;
};

}  // namespace lf::sim

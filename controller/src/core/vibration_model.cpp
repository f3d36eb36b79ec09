#include "lf/core/vibration_model.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lf {

VibrationModel::VibrationModel(const VibrationParams& params)
    : params_(params),
      omega_(2 * std::numbers::pi * params.frequency_hz),
      t_s_(params.ripple_phase_deg / (360.0 * params.frequency_hz)) {}

void VibrationModel::advance(double dt_s, double z_accel_mm_s2, double z_speed_mm_s,
                             bool full_step) {
  if (!params_.enabled) return;
  double force = -params_.accel_gain * z_accel_mm_s2;
  if (full_step) {
    force += params_.ripple_gain * std::max(0.0, std::abs(z_speed_mm_s) - params_.ripple_speed_mm_s) *
             std::sin(omega_ * t_s_);
  }
  // Semi-implicit Euler: stable for w dt << 1 (10 Hz at 0.5 ms: w dt = 0.03).
  const double accel = force - 2 * params_.damping * omega_ * v_mm_s_ - omega_ * omega_ * q_mm_;
  v_mm_s_ += accel * dt_s;
  q_mm_ += v_mm_s_ * dt_s;
  t_s_ += dt_s;
}

}  // namespace lf

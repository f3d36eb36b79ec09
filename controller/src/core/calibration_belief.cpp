#include "lf/core/controller_config.h"

namespace lf {

ZMotionModel CalibrationBelief::z_motion() const {
  ZMotionModel m;
  m.microstep_max_setting = z_microstep_max_setting;
  for (std::size_t i = 0; i < kZSpeedSettings.size(); ++i) {
    if (!(z_speed_counts_per_s[i] > 0)) continue;
    auto& table = kZSpeedSettings[i] <= z_microstep_max_setting ? m.microstep : m.fullstep;
    table.emplace_back(static_cast<double>(kZSpeedSettings[i]), z_speed_counts_per_s[i]);
  }
  m.accel_counts_per_s2 = z_accel_counts_per_s2;
  m.decel_counts_per_s2 = z_decel_counts_per_s2;
  m.latency_s = z_latency_s;
  m.pause_s = z_pause_s;
  return m;
}

}  // namespace lf

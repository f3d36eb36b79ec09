#include "lf/sim/rig_config.h"

#include <cmath>
#include <numbers>

namespace lf::sim {

StageParams RigConfig::default_x_stage() {
  // Isel LF4 on an 8SMC1: 631 counts/mm (RIG.md). Setting 150 gives 2.1 mm/s and 450 about
  // 6.2 mm/s (thesis 5.2): 8.8 counts/s per setting unit. 490 mm travel.
  StageParams p;
  p.counts_per_mm = 631.0;
  p.speed_gain_counts_per_s = 8.8;
  p.speed_offset_counts_per_s = 0.0;
  p.max_speed_mm_s = 20.0;
  p.accel_mm_s2 = 20.0;
  p.decel_mm_s2 = 20.0;
  p.pause_s = 0.08;
  p.start_counts = 1000000;
  p.limit_low_counts = p.start_counts - static_cast<std::int64_t>(245 * 631);
  p.limit_high_counts = p.start_counts + static_cast<std::int64_t>(245 * 631);
  return p;
}

StageParams RigConfig::default_z_stage() {
  // Standa 8MT175-100: the laser calibration on a flat table gives 1555 counts per laser mm; a
  // 15 deg tilted beam reads 1/cos(15 deg) mm per mm of height, so 1555 / cos(15 deg) = 1610
  // counts per real mm. Speed: the thesis's velocity law setting = -22.1491 + 0.112218 * counts/s
  // read the other way. Factory profile 5 mm/s^2 up, 10 mm/s^2 down; 10 mm/s maximum.
  StageParams p;
  p.counts_per_mm = 1555.0 / std::cos(15.0 * std::numbers::pi / 180.0);
  p.speed_gain_counts_per_s = 1.0 / 0.112218;
  p.speed_offset_counts_per_s = 22.1491 / 0.112218;
  p.max_speed_mm_s = 10.0;
  p.accel_mm_s2 = 5.0;
  p.decel_mm_s2 = 10.0;
  p.pause_s = 0.08;
  p.start_counts = 1000000;
  // 100 mm travel; the scan starts with the stage near the middle.
  p.limit_low_counts = p.start_counts - static_cast<std::int64_t>(50 * p.counts_per_mm);
  p.limit_high_counts = p.start_counts + static_cast<std::int64_t>(50 * p.counts_per_mm);
  return p;
}

}  // namespace lf::sim

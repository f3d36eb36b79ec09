#include "lf/sim/rig_config.h"

#include <cmath>
#include <numbers>

namespace lf::sim {

StageParams RigConfig::default_x_stage() {
  // Isel LF4 on an 8SMC1: 631 counts/mm (docs/rig.md), 490 mm travel. Setting 150 gives 2.1 mm/s
  // and 450 about 6.2 mm/s (thesis 5.2). The gain (8.87 counts/s per setting unit) and the 50
  // mm/s^2 ramps are chosen so the thesis's tick-counted pre-run sees the 8203-count blind-area
  // move take 62 ticks at 150 and 21 at 450, exactly the values behind table 6's 1323.06 and
  // 3906.19 counts/s (docs/thesis-method.md defect 8, fidelity target F4).
  StageParams p;
  p.counts_per_mm = 631.0;
  p.speed_gain_counts_per_s = 8.87;
  p.speed_offset_counts_per_s = 0.0;
  p.max_speed_mm_s = 20.0;
  p.accel_mm_s2 = 50.0;
  p.decel_mm_s2 = 50.0;
  p.pause_s = 0.08;
  p.start_counts = 1000000;
  p.limit_low_counts = p.start_counts - static_cast<std::int64_t>(245 * 631);
  p.limit_high_counts = p.start_counts + static_cast<std::int64_t>(245 * 631);
  return p;
}

StageParams RigConfig::default_z_stage() {
  // Standa 8MT175-100. The thesis's pre-run read 1555 counts per laser mm on a flat table, but its
  // estimator (mean of pairwise ratios of quantised, noisy readings) reads high: on the twin it
  // gives +4 % on average. 1561 counts per real mm is the truth for which it reads 1555 on the
  // flat table (a 15 deg beam reads 1/cos(15 deg) laser mm per mm of height, so 1508 counts per
  // laser mm). Speed: the thesis's velocity law setting = -22.1491 + 0.112218 * counts/s read the
  // other way. Ramps 10 mm/s^2 up, 20 down: the factory profile's 2000 and 4000 full steps/s^2
  // (libximc 8MT175-100) on a 1 mm lead screw, the pitch that makes 1/8 steps match the laser
  // calibration's ~1550 counts/mm (docs/physics.md 3.1). With the 0.5 mm pitch's 5 and
  // 10 mm/s^2 the stage could not finish the thesis's logged high-speed arm adjustments
  // (1.1-1.7 mm every 0.7 s at settings 250-475) and would fall behind; with these it does.
  // 10 mm/s maximum.
  StageParams p;
  p.counts_per_mm = 1561.0;
  p.speed_gain_counts_per_s = 1.0 / 0.112218;
  p.speed_offset_counts_per_s = 22.1491 / 0.112218;
  p.max_speed_mm_s = 10.0;
  p.accel_mm_s2 = 10.0;
  p.decel_mm_s2 = 20.0;
  p.pause_s = 0.08;
  p.start_counts = 1000000;
  // 100 mm travel; the scan starts with the stage near the middle.
  p.limit_low_counts = p.start_counts - static_cast<std::int64_t>(50 * p.counts_per_mm);
  p.limit_high_counts = p.start_counts + static_cast<std::int64_t>(50 * p.counts_per_mm);
  return p;
}

}  // namespace lf::sim

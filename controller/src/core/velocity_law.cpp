#include "lf/core/velocity_law.h"

#include <algorithm>
#include <cmath>

namespace lf {

ThesisCompatSpeed thesis_compat_speed(std::int64_t counts, const VelocityLaw& law,
                                      int refocus_dist_mm, int x_steps_per_mm,
                                      double x_counts_per_s) {
  // double time_for_adjustment = abs(double(FOCUS_REFOCUS_DIST * FOCUS_XSTEPS_PER_MM) / xsps);
  const double time_for_adjustment =
      std::abs(static_cast<double>(refocus_dist_mm * x_steps_per_mm) / x_counts_per_s);
  // int target_velocity = double(a + b * abs(steps)) / time_for_adjustment;  (truncation)
  const auto target_velocity = static_cast<std::int64_t>(
      (law.a + law.b * static_cast<double>(std::llabs(counts))) / time_for_adjustment);
  // setSpeed(int(double(target_velocity * 0.75)))
  ThesisCompatSpeed out;
  out.printed = static_cast<std::int64_t>(static_cast<double>(target_velocity) * 0.75);
  out.commanded = std::clamp<std::int64_t>(out.printed, 50, 1000);
  return out;
}

std::int64_t speed_setting_for_move(double counts, double time_s, const VelocityLaw& law,
                                    std::int64_t min_setting, std::int64_t max_setting) {
  const double counts_per_s = std::abs(counts) / time_s;
  const auto setting = static_cast<std::int64_t>(std::llround(law.setting_for(counts_per_s)));
  return std::clamp(setting, min_setting, max_setting);
}

}  // namespace lf

#pragma once
// From "move this many counts in this much time" to a stage speed setting.
#include <cstdint>

namespace lf {

/// The thesis's calibrated law: setting = a + b * counts_per_s.
struct VelocityLaw {
  double a = 0.0;
  double b = 0.0;
  double setting_for(double counts_per_s) const { return a + b * counts_per_s; }
};

/// The thesis code's arithmetic (XAutoFocus::update, 7.8.1 lines 218-227), defects included:
/// t_adj from the integer refocus distance and integer X steps/mm, the velocity truncated to int,
/// then 3/4 of it truncated again; TranslationStage::setSpeed clamps to 50..1000.
struct ThesisCompatSpeed {
  std::int64_t printed = 0;    ///< int(target_velocity * 0.75), what the log shows
  std::int64_t commanded = 0;  ///< after setSpeed's clamp
};
ThesisCompatSpeed thesis_compat_speed(std::int64_t counts, const VelocityLaw& law,
                                      int refocus_dist_mm, int x_steps_per_mm,
                                      double x_counts_per_s);

/// Correct arithmetic: the setting that moves `counts` in `time_s` by the law, rounded, clamped to
/// [min_setting, max_setting].
std::int64_t speed_setting_for_move(double counts, double time_s, const VelocityLaw& law,
                                    std::int64_t min_setting, std::int64_t max_setting);

}  // namespace lf

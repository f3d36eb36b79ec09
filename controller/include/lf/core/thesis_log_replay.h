#pragma once
// Estimators applied to the thesis's printed focus-test logs (appendix 7.5, transcribed in
// data/thesis-logs): the sensor's raw-count conversion, the step count behind a printed
// adjustment, the steps/mm the printed adjustments were computed with, and the refocus spacing.
// The Z steps/mm estimators themselves are in steps_per_mm.h, the velocity law's in
// velocity_law_fit.h.
#include <cstdint>
#include <optional>
#include <vector>

namespace lf {

/// DisplacementSensor::getDisplacement: (raw * 1.02 / 4096 - 0.01) * 200 + 60 mm, evaluated in
/// the thesis code's order, so the result is the exact double the program held for a raw count.
double thesis_sensor_distance_mm(int raw_count);

/// The whole number of Z steps behind a printed adjustment A = steps / Z: round(|A| * Z).
std::int64_t adjustment_steps(double adjust_mm, int z_steps_per_mm);

/// The smallest integer Z in [min_z, max_z] for which every printed adjustment (6 significant
/// digits, C++ cout) is a whole number of steps within its print rounding: the steps/mm the
/// program really divided by. nullopt when none is, or when `adjust_mm` is empty.
std::optional<int> whole_step_steps_per_mm(const std::vector<double>& adjust_mm, int min_z,
                                           int max_z);

/// Distances between consecutive refocus events along the scan.
struct RefocusSpacing {
  double median_mm = 0.0;
  double min_mm = 0.0;  ///< over single intervals (gaps below 1.5 x the median)
  double max_mm = 0.0;
  int intervals = 0;  ///< single intervals
  int skipped = 0;    ///< gaps of 1.5 x the median or more: events skipped by the dead-band
};

/// Positions in log order (increasing along the scan); nullopt for an event whose position is
/// unknown, whose gaps to either side are then not counted. nullopt without two adjacent known
/// positions.
std::optional<RefocusSpacing> refocus_spacing(const std::vector<std::optional<double>>& x_mm);

}  // namespace lf

#pragma once
// The optoNCDT ILD1302-200 in its 12-bit output as the thesis rig read it (thesis §7.8.3,
// DisplacementSensor::getDisplacement): a device fact shared by the simulator, the thesis-log
// replay and the hardware driver. distance_mm = (raw * 1.02 / 4096 - 0.01) * 200 + 60, i.e.
// the 60 mm start of range plus raw's share of the 200 mm range; valid only for raw 40..4055.
#include <algorithm>
#include <cmath>

namespace lf::ild1302 {

inline constexpr int kRawMin = 40;
inline constexpr int kRawMax = 4055;

/// Measuring range: from 60 mm in front of the sensor, 200 mm long.
inline constexpr double kRangeStartMm = 60.0;
inline constexpr double kRangeMm = 200.0;

/// The spot's 1/e^2 diameter: 2.1 mm at the start of the range, 2.3 mm at its end (thesis 3.2,
/// docs/physics.md 2.3), taken to grow linearly in between.
inline double spot_diameter_mm(double distance_mm) {
  const double frac = std::clamp((distance_mm - kRangeStartMm) / kRangeMm, 0.0, 1.0);
  return 2.1 + 0.2 * frac;
}

/// Evaluated left to right as the thesis code does (raw * 1.02 first, then / 4096), so the
/// result is the exact double the thesis program held for a raw count.
inline double distance_from_raw(int raw) {
  return (static_cast<double>(raw) * 1.02 / 4096 - 0.01) * 200 + 60;
}

/// Nearest raw count for a distance (may fall outside the valid range): raw = (d - 58) /
/// (204 / 4096), the inverse of distance_from_raw.
inline int raw_from_distance(double distance_mm) {
  return static_cast<int>(std::lround((distance_mm - 58.0) / (204.0 / 4096.0)));
}

}  // namespace lf::ild1302

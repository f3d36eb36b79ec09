#pragma once
// The optoNCDT ILD1302-200 in its 12-bit output as the thesis rig read it (thesis §7.8.3,
// DisplacementSensor::getDisplacement): a device fact shared by the simulator, the thesis-log
// replay and the hardware driver. distance_mm = (raw * 1.02 / 4096 - 0.01) * 200 + 60, i.e.
// the 60 mm start of range plus raw's share of the 200 mm range; valid only for raw 40..4055.
#include <cmath>

namespace lf::ild1302 {

inline constexpr int kRawMin = 40;
inline constexpr int kRawMax = 4055;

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

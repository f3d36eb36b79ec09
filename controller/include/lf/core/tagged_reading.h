#pragma once
// A laser reading tagged with the stage positions at the moment the sensor measured it.
#include <cstddef>
#include <vector>

namespace lf {

struct TaggedReading {
  double t_s = 0.0;          ///< when the reading was measured (sample time minus the delay)
  double x_counts = 0.0;     ///< X stage then, interpolated between its reports
  double z_counts = 0.0;     ///< Z stage then
  double distance_mm = 0.0;  ///< meaningful only when valid
  bool valid = false;
};

using Sweep = std::vector<TaggedReading>;

/// A calibrated quantity and its standard uncertainty (1 sigma), in the quantity's unit.
struct Estimate {
  double value = 0.0;
  double uncertainty = 0.0;
};

}  // namespace lf

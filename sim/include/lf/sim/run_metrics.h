#pragma once
// Focus quality of a run from its ground-truth lines.
#include <cstdint>
#include <vector>

#include "lf/sim/line_record.h"

namespace lf::sim {

struct RunMetrics {
  double in_dof_track = 0.0;    ///< fraction of lines whose laser-track pixel is within the DOF
  double in_dof_line = 0.0;     ///< fraction of all pixels of all lines within the DOF
  double rms_defocus_mm = 0.0;  ///< on the track pixel
  double max_defocus_mm = 0.0;  ///< on the track pixel
  std::int64_t adjustments = 0;
  double max_z_speed_mm_s = 0.0;
  std::int64_t lines = 0;
};

/// Accumulates lines one at a time (the cube is never held).
class MetricsAccumulator {
 public:
  void add(const LineRecord& line);
  /// adjustments and max_z_speed come from the controller's log and the harness.
  RunMetrics result(std::int64_t adjustments, double max_z_speed_mm_s) const;

 private:
  std::int64_t lines_ = 0;
  std::int64_t in_track_ = 0;
  double in_line_sum_ = 0.0;
  double sum_sq_ = 0.0;
  double max_ = 0.0;
};

}  // namespace lf::sim

#include "lf/sim/run_metrics.h"

#include <algorithm>
#include <cmath>

namespace lf::sim {

void MetricsAccumulator::add(const LineRecord& line) {
  ++lines_;
  in_track_ += line.in_dof ? 1 : 0;
  in_line_sum_ += line.in_dof_line;
  sum_sq_ += line.defocus_mm * line.defocus_mm;
  max_ = std::max(max_, line.defocus_mm);
}

RunMetrics MetricsAccumulator::result(std::int64_t adjustments, double max_z_speed_mm_s) const {
  RunMetrics m;
  m.lines = lines_;
  m.adjustments = adjustments;
  m.max_z_speed_mm_s = max_z_speed_mm_s;
  if (lines_ == 0) return m;
  const auto n = static_cast<double>(lines_);
  m.in_dof_track = static_cast<double>(in_track_) / n;
  m.in_dof_line = in_line_sum_ / n;
  m.rms_defocus_mm = std::sqrt(sum_sq_ / n);
  m.max_defocus_mm = max_;
  return m;
}

}  // namespace lf::sim

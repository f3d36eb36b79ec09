#pragma once
// Ground truth for one camera line: where it was taken and how far out of focus it was.
#include <cstdint>
#include <span>

namespace lf::sim {

struct LineRecord {
  std::int64_t line = 0;
  double t_s = 0.0;
  double x_mm = 0.0;         ///< camera line position along the scan, from the scan start
  double z_focal_mm = 0.0;   ///< focal plane height (world z)
  double surface_mm = 0.0;   ///< surface height on the laser track pixel
  double defocus_mm = 0.0;   ///< |surface - focal plane| on the track pixel
  bool in_dof = false;       ///< defocus_mm <= depth of field on the track pixel
  double in_dof_line = 0.0;  ///< fraction of the line's pixels within the depth of field
  double max_defocus_line_mm = 0.0;
};

/// Receives each line as it is captured; bil is empty when no cube is rendered.
class LineSink {
 public:
  virtual ~LineSink() = default;
  virtual void on_line(const LineRecord& record, std::span<const std::uint16_t> bil) = 0;
};

}  // namespace lf::sim

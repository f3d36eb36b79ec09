#include "lf/sim/line_defocus.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace lf::sim {

LineDefocus measure_line_defocus(std::span<const float> surface_mm, double z_focal_mm,
                                 const CameraParams& camera, double line_of_sight_offset_px) {
  if (surface_mm.empty()) throw std::invalid_argument("measure_line_defocus: empty line");
  const double axis_px = static_cast<double>(surface_mm.size() / 2);
  const double s_mm = camera.focus_distance_mm;
  const double along_sq_px2 = line_of_sight_offset_px * line_of_sight_offset_px;
  std::size_t in = 0;
  double sum_sq_mm2 = 0.0, worst_mm = 0.0, sum_sq_px2 = 0.0, worst_sq_px2 = 0.0;
  for (std::size_t p = 0; p < surface_mm.size(); ++p) {
    const double signed_mm = z_focal_mm - static_cast<double>(surface_mm[p]);
    const double dz_mm = std::abs(signed_mm);
    in += dz_mm <= camera.dof_mm;
    sum_sq_mm2 += dz_mm * dz_mm;
    worst_mm = std::max(worst_mm, dz_mm);
    const double distance_mm = s_mm + signed_mm;
    if (!(distance_mm > 0.0)) {
      throw std::invalid_argument("measure_line_defocus: surface at or above the camera");
    }
    const double across_px = (static_cast<double>(p) - axis_px) * (s_mm / distance_mm - 1.0);
    const double d_sq_px2 = along_sq_px2 + across_px * across_px;
    sum_sq_px2 += d_sq_px2;
    worst_sq_px2 = std::max(worst_sq_px2, d_sq_px2);
  }
  const auto n = static_cast<double>(surface_mm.size());
  LineDefocus out;
  out.in_dof_fraction = static_cast<double>(in) / n;
  out.rms_defocus_mm = std::sqrt(sum_sq_mm2 / n);
  out.max_defocus_mm = worst_mm;
  out.rms_distortion_px = std::sqrt(sum_sq_px2 / n);
  out.max_distortion_px = std::sqrt(worst_sq_px2);
  return out;
}

}  // namespace lf::sim

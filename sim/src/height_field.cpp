#include "lf/sim/height_field.h"

#include <stdexcept>
#include <string>
#include <utility>

namespace lf::sim {

HeightField::HeightField() = default;

HeightField::HeightField(int nx, int ny, double x0_mm, double y0_mm, double mm_per_px,
                         std::vector<float> heights_mm)
    : nx_(nx),
      ny_(ny),
      x0_mm_(x0_mm),
      y0_mm_(y0_mm),
      mm_per_px_(mm_per_px),
      heights_mm_(std::move(heights_mm)) {
  if (nx < 1 || ny < 1 || !(mm_per_px > 0.0) ||
      heights_mm_.size() != static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny)) {
    throw std::invalid_argument("HeightField: need nx, ny >= 1, mm_per_px > 0 and nx*ny heights (" +
                                std::to_string(nx) + " x " + std::to_string(ny) + ", " +
                                std::to_string(heights_mm_.size()) + " values)");
  }
  px_per_mm_ = 1.0 / mm_per_px;
  fx_max_ = nx - 1;
  fy_max_ = ny - 1;
  ix_max_ = std::max(nx - 2, 0);
  iy_max_ = std::max(ny - 2, 0);
  step_x_ = nx > 1 ? 1 : 0;
  step_y_ = ny > 1 ? nx : 0;
  const auto [lo, hi] = std::minmax_element(heights_mm_.begin(), heights_mm_.end());
  min_height_mm_ = *lo;
  max_height_mm_ = *hi;
}

}  // namespace lf::sim

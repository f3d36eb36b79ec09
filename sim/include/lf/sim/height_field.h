#pragma once
// A regular grid of surface heights, the ground truth every sim model ray-casts or samples.
#include <algorithm>
#include <cstddef>
#include <vector>

namespace lf::sim {

/// Heights in mm on a regular grid: sample (ix, iy) sits at (x0_mm + ix * mm_per_px,
/// y0_mm + iy * mm_per_px) and is stored row-major with x fastest (index iy * nx + ix).
///
/// `at()` interpolates bilinearly. Outside the grid it returns the value at the nearest edge
/// (clamped), so a model that strays past the scanned area sees the border continue flat instead
/// of a cliff; NaN coordinates also land on an edge rather than reading out of bounds. The default
/// field is a single sample of 0 mm, i.e. a flat table everywhere.
class HeightField {
 public:
  HeightField();
  /// Throws std::invalid_argument unless nx, ny >= 1, mm_per_px > 0 and heights has nx * ny
  /// values (a programming error: the scene loader validates user input before this).
  HeightField(int nx, int ny, double x0_mm, double y0_mm, double mm_per_px,
              std::vector<float> heights_mm);

  /// Bilinear height in mm at a world point, clamped to the edge values outside the grid.
  /// Called millions of times per scan, hence inline and with the degenerate 1-sample axes folded
  /// into precomputed strides instead of branches.
  double at(double x_mm, double y_mm) const {
    const double fx = std::max(0.0, std::min(fx_max_, (x_mm - x0_mm_) * px_per_mm_));
    const double fy = std::max(0.0, std::min(fy_max_, (y_mm - y0_mm_) * px_per_mm_));
    const int ix = std::min(static_cast<int>(fx), ix_max_);
    const int iy = std::min(static_cast<int>(fy), iy_max_);
    const double tx = fx - ix;
    const double ty = fy - iy;
    const float* p = heights_mm_.data() + static_cast<std::ptrdiff_t>(iy) * nx_ + ix;
    const double h00 = p[0];
    const double h10 = p[step_x_];
    const double h01 = p[step_y_];
    const double h11 = p[step_y_ + step_x_];
    const double low = h00 + (h10 - h00) * tx;
    const double high = h01 + (h11 - h01) * tx;
    return low + (high - low) * ty;
  }

  /// The stored sample, no interpolation; ix in [0, nx), iy in [0, ny).
  double sample_mm(int ix, int iy) const {
    return heights_mm_[static_cast<std::size_t>(iy) * nx_ + ix];
  }

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  double mm_per_px() const { return mm_per_px_; }
  double x_min_mm() const { return x0_mm_; }
  double y_min_mm() const { return y0_mm_; }
  double x_max_mm() const { return x0_mm_ + (nx_ - 1) * mm_per_px_; }
  double y_max_mm() const { return y0_mm_ + (ny_ - 1) * mm_per_px_; }
  double max_height_mm() const { return max_height_mm_; }
  double min_height_mm() const { return min_height_mm_; }
  const std::vector<float>& heights_mm() const { return heights_mm_; }

 private:
  int nx_ = 1;
  int ny_ = 1;
  double x0_mm_ = 0.0;
  double y0_mm_ = 0.0;
  double mm_per_px_ = 1.0;
  double px_per_mm_ = 1.0;  // reciprocal, so at() multiplies instead of divides
  double fx_max_ = 0.0;     // nx - 1 as a double: the clamp bound in grid units
  double fy_max_ = 0.0;
  int ix_max_ = 0;  // last cell origin: nx - 2, or 0 for a single column
  int iy_max_ = 0;
  int step_x_ = 0;  // offset to the +x neighbour: 1, or 0 for a single column
  int step_y_ = 0;  // offset to the +y neighbour: nx, or 0 for a single row
  double max_height_mm_ = 0.0;
  double min_height_mm_ = 0.0;
  std::vector<float> heights_mm_{0.0f};
};

}  // namespace lf::sim

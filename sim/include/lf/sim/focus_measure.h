#pragma once
// A focus measure of a band image that arrives line by line.
#include <cstdint>
#include <span>
#include <vector>

namespace lf::sim {

/// Energy of the image gradient (GRAE, Subbarao et al. 1993; docs/physics.md 4.1): per
/// line, the sum over pixels of the squared difference to the next pixel across track plus the
/// squared difference to the same pixel of the previous line along track, in DN^2. Defocus blur
/// lowers it; comparing two renderings of the same scene tells how much sharpness was lost.
class GradientEnergy {
 public:
  /// The energy this line adds (the first line has no along-track term). Every line must have
  /// the first line's size (std::invalid_argument otherwise).
  double add_line(std::span<const std::uint16_t> line);
  double total() const { return total_; }

 private:
  std::vector<double> previous_, current_;
  double total_ = 0.0;
};

}  // namespace lf::sim

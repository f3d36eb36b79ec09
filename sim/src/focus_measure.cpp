#include "lf/sim/focus_measure.h"

#include <stdexcept>

#include "lf/core/focus_measures.h"

namespace lf::sim {

double GradientEnergy::add_line(std::span<const std::uint16_t> line) {
  const bool first = previous_.empty();
  if (!first && line.size() != previous_.size()) {
    throw std::invalid_argument("GradientEnergy: line of " + std::to_string(line.size()) +
                                " pixels after lines of " + std::to_string(previous_.size()));
  }
  // The arithmetic is the controller's focus measures' (lf/core/focus_measures.h), the one
  // implementation: equation 4 across track plus the line-to-line term along track.
  current_.assign(line.begin(), line.end());
  double energy = gradient_energy_line(current_);
  if (!first) energy += line_difference_energy(previous_, current_);
  previous_.swap(current_);
  total_ += energy;
  return energy;
}

}  // namespace lf::sim

#include "lf/sim/focus_measure.h"

#include <stdexcept>

namespace lf::sim {

double GradientEnergy::add_line(std::span<const std::uint16_t> line) {
  const bool first = previous_.empty();
  if (!first && line.size() != previous_.size()) {
    throw std::invalid_argument("GradientEnergy: line of " + std::to_string(line.size()) +
                                " pixels after lines of " + std::to_string(previous_.size()));
  }
  double energy = 0.0;
  for (std::size_t p = 0; p + 1 < line.size(); ++p) {
    const double d = static_cast<double>(line[p + 1]) - static_cast<double>(line[p]);
    energy += d * d;
  }
  if (first) {
    previous_.resize(line.size());
  } else {
    for (std::size_t p = 0; p < line.size(); ++p) {
      const double d = static_cast<double>(line[p]) - previous_[p];
      energy += d * d;
    }
  }
  for (std::size_t p = 0; p < line.size(); ++p) previous_[p] = line[p];
  total_ += energy;
  return energy;
}

}  // namespace lf::sim

#pragma once
// A focus window: a few camera lines of one (band-selected) image, the unit every focus measure
// works on.
#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>

namespace lf {

/// Read-only rows x cols view of grayscale samples, row-major. Rows are camera lines (along
/// track, oldest first), columns are pixels across the line. Sample units are the caller's (DN,
/// or DN / row mean after normalisation); each measure's unit follows from them.
struct GrayWindow {
  std::span<const double> samples;
  int rows = 0;
  int cols = 0;

  /// Throws std::invalid_argument when rows * cols does not match the samples.
  GrayWindow(std::span<const double> samples_in, int rows_in, int cols_in)
      : samples(samples_in), rows(rows_in), cols(cols_in) {
    if (rows < 0 || cols < 0 ||
        static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols) != samples.size()) {
      throw std::invalid_argument("GrayWindow: " + std::to_string(rows) + " x " +
                                  std::to_string(cols) + " does not match " +
                                  std::to_string(samples.size()) + " samples");
    }
  }

  std::span<const double> row(int r) const {
    return samples.subspan(static_cast<std::size_t>(r) * static_cast<std::size_t>(cols),
                           static_cast<std::size_t>(cols));
  }
  double at(int r, int c) const {
    return samples[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) +
                   static_cast<std::size_t>(c)];
  }
};

}  // namespace lf

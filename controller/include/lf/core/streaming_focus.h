#pragma once
// A focus measure over a sliding window of the newest camera lines, updated line by line (the
// thesis's continuous passive focus keeps a 20-line window, section 2.3).
#include <cstdint>
#include <span>
#include <vector>

#include "lf/core/focus_measures.h"
#include "lf/core/wavelet_focus.h"

namespace lf {

/// Keeps what each line contributes to the measure, so adding a line costs O(width) and the
/// window's value is a combination of `lines` per-line numbers (O(lines) scalars):
/// - gradient, brenner: the line's own sum (the gradient window is then the moving average of
///   equation 4 over k = lines lines, equation 5);
/// - laplacian, tenengrad, laplacian-variance: the 3 x 3 stencil's sums for the line before the
///   newest, computed once when its lower neighbour arrives;
/// - normalized-variance: the line's moments, merged exactly;
/// - dwt: the line's axis-1 (along the line) transform and energy. The along-track half of the
///   transform cannot be kept: a window one line further changes the downsampling phase and the
///   boundary extension of every column, so it is redone on the cached halves at each value(),
///   O(lines * width / 2).
/// value() equals focus_measure() on the same window bit for bit: both add the same per-row
/// numbers in the same order.
class StreamingFocusMeasure {
 public:
  /// Throws std::invalid_argument when lines < min_rows(measure) or width < 3.
  StreamingFocusMeasure(FocusMeasure measure, int lines, int width);

  /// Adds the newest line (width samples, oldest dropped once the window is full).
  void push(std::span<const double> line);
  bool full() const { return pushed_ >= lines_; }
  /// The measure over the newest `lines` lines; throws std::logic_error before full().
  double value() const;
  void reset() { pushed_ = 0; }

  FocusMeasure measure() const { return measure_; }
  int lines() const { return lines_; }
  int width() const { return width_; }

 private:
  std::size_t slot(std::int64_t line) const { return static_cast<std::size_t>(line % lines_); }
  std::span<const double> stored(std::int64_t line) const;

  FocusMeasure measure_;
  int lines_, width_;
  std::int64_t pushed_ = 0;      ///< lines pushed since reset; newest is pushed_ - 1
  std::vector<double> samples_;  ///< ring of lines, slot(line) * width_
  std::vector<double> line_sum_;           ///< gradient, brenner
  std::vector<StencilRowSums> stencil_;    ///< by the slot of the stencil's centre line
  std::vector<Moments> moments_;           ///< normalized-variance
  std::vector<double> energy_;             ///< dwt: sum x^2 of the line
  std::vector<double> low_, high_;         ///< dwt: ring of axis-1 transforms
  int dwt_width_ = 0;
  // dwt scratch, reused by value() (const: it only caches buffers).
  mutable std::vector<std::span<const double>> low_rows_, high_rows_;
  mutable WaveletRatioWorkspace wavelet_;
};

}  // namespace lf

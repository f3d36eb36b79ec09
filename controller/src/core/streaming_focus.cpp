#include "lf/core/streaming_focus.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace lf {

StreamingFocusMeasure::StreamingFocusMeasure(FocusMeasure measure, int lines, int width)
    : measure_(measure), lines_(lines), width_(width) {
  if (lines < min_rows(measure) || width < 3) {
    throw std::invalid_argument(std::string(to_string(measure)) + ": streaming window of " +
                                std::to_string(lines) + " lines x " + std::to_string(width) +
                                " px (need at least " + std::to_string(min_rows(measure)) +
                                " lines and 3 px)");
  }
  const auto n = static_cast<std::size_t>(lines);
  samples_.resize(n * static_cast<std::size_t>(width));
  switch (measure) {
    case FocusMeasure::kGradient:
    case FocusMeasure::kBrenner: line_sum_.resize(n); break;
    case FocusMeasure::kLaplacian:
    case FocusMeasure::kTenengrad:
    case FocusMeasure::kLaplacianVariance: stencil_.resize(n); break;
    case FocusMeasure::kNormalizedVariance: moments_.resize(n); break;
    case FocusMeasure::kWavelet:
      dwt_width_ = dwt_length(width);
      energy_.resize(n);
      low_.resize(n * static_cast<std::size_t>(dwt_width_));
      high_.resize(low_.size());
      break;
  }
}

std::span<const double> StreamingFocusMeasure::stored(std::int64_t line) const {
  return std::span<const double>(samples_).subspan(slot(line) * static_cast<std::size_t>(width_),
                                                   static_cast<std::size_t>(width_));
}

void StreamingFocusMeasure::push(std::span<const double> line) {
  if (line.size() != static_cast<std::size_t>(width_)) {
    throw std::invalid_argument("StreamingFocusMeasure: line of " + std::to_string(line.size()) +
                                " samples, window is " + std::to_string(width_) + " wide");
  }
  const std::int64_t n = pushed_;
  const std::size_t s = slot(n);
  std::copy(line.begin(), line.end(), samples_.begin() + static_cast<std::ptrdiff_t>(
                                                            s * static_cast<std::size_t>(width_)));
  switch (measure_) {
    case FocusMeasure::kGradient: line_sum_[s] = gradient_energy_line(line); break;
    case FocusMeasure::kBrenner: line_sum_[s] = brenner_line(line); break;
    case FocusMeasure::kLaplacian:
    case FocusMeasure::kTenengrad:
    case FocusMeasure::kLaplacianVariance:
      if (n >= 2) {
        const auto row_fn = measure_ == FocusMeasure::kLaplacian   ? laplacian_energy_row
                            : measure_ == FocusMeasure::kTenengrad ? tenengrad_row
                                                                   : laplacian4_row;
        stencil_[slot(n - 1)] = row_fn(stored(n - 2), stored(n - 1), stored(n));
      }
      break;
    case FocusMeasure::kNormalizedVariance: moments_[s] = Moments::of(line); break;
    case FocusMeasure::kWavelet: {
      double e = 0.0;
      for (double v : line) e += v * v;
      energy_[s] = e;
      const auto w = static_cast<std::size_t>(dwt_width_);
      dwt_1d(line, std::span<double>(low_.data() + s * w, w),
             std::span<double>(high_.data() + s * w, w));
      break;
    }
  }
  ++pushed_;
}

double StreamingFocusMeasure::value() const {
  if (!full()) {
    throw std::logic_error("StreamingFocusMeasure: " + std::to_string(pushed_) + " of " +
                           std::to_string(lines_) + " lines so far");
  }
  const std::int64_t oldest = pushed_ - lines_;
  switch (measure_) {
    case FocusMeasure::kGradient:
    case FocusMeasure::kBrenner: {
      double total = 0.0;
      for (std::int64_t i = oldest; i < pushed_; ++i) total += line_sum_[slot(i)];
      return measure_ == FocusMeasure::kGradient
                 ? total / lines_
                 : total / (static_cast<double>(lines_) * (width_ - 2));
    }
    case FocusMeasure::kLaplacian:
    case FocusMeasure::kTenengrad:
    case FocusMeasure::kLaplacianVariance: {
      StencilRowSums total;
      for (std::int64_t i = oldest + 1; i + 1 < pushed_; ++i) {
        const StencilRowSums& s = stencil_[slot(i)];
        total.sum += s.sum;
        total.sum_sq += s.sum_sq;
        total.count += s.count;
      }
      if (measure_ == FocusMeasure::kLaplacian) return total.sum_sq;
      if (measure_ == FocusMeasure::kTenengrad) {
        return total.sum_sq / static_cast<double>(total.count);
      }
      return stencil_variance(total);
    }
    case FocusMeasure::kNormalizedVariance: {
      Moments m;
      for (std::int64_t i = oldest; i < pushed_; ++i) m.merge(moments_[slot(i)]);
      return normalized_variance(m);
    }
    case FocusMeasure::kWavelet: {
      low_rows_.clear();
      high_rows_.clear();
      double energy = 0.0;
      const auto w = static_cast<std::size_t>(dwt_width_);
      for (std::int64_t i = oldest; i < pushed_; ++i) {
        low_rows_.emplace_back(low_.data() + slot(i) * w, w);
        high_rows_.emplace_back(high_.data() + slot(i) * w, w);
        energy += energy_[slot(i)];
      }
      return wavelet_.ratio_from_row_transforms(low_rows_, high_rows_, energy);
    }
  }
  return 0.0;
}

}  // namespace lf

#include "lf/core/focus_measures.h"

#include <array>
#include <stdexcept>

#include "lf/core/input_error.h"
#include "lf/core/wavelet_focus.h"

namespace lf {
namespace {

// Four partial sums so the reductions pipeline (and can vectorise) without -ffast-math; the
// result does not depend on the machine.
constexpr std::size_t kLanes = 4;

double lane_total(const std::array<double, kLanes>& a) { return (a[0] + a[1]) + (a[2] + a[3]); }

// Sums of response(c) and its square over c in [first, end).
template <class Response>
StencilRowSums sum_responses(std::size_t first, std::size_t end, Response response) {
  std::array<double, kLanes> sum{}, sum_sq{};
  std::size_t c = first;
  for (; c + kLanes <= end; c += kLanes) {
    for (std::size_t k = 0; k < kLanes; ++k) {
      const double r = response(c + k);
      sum[k] += r;
      sum_sq[k] += r * r;
    }
  }
  for (; c < end; ++c) {
    const double r = response(c);
    sum[0] += r;
    sum_sq[0] += r * r;
  }
  return {lane_total(sum), lane_total(sum_sq), end > first ? end - first : 0};
}

void check_row(std::span<const double> above, std::span<const double> mid,
               std::span<const double> below) {
  if (above.size() != mid.size() || below.size() != mid.size() || mid.size() < 3) {
    throw std::invalid_argument("focus stencil: rows of " + std::to_string(above.size()) + ", " +
                                std::to_string(mid.size()) + ", " + std::to_string(below.size()) +
                                " pixels (need three equal rows of at least 3)");
  }
}

void check_window(FocusMeasure measure, const GrayWindow& w) {
  if (w.rows < min_rows(measure) || w.cols < 3) {
    throw std::invalid_argument(std::string(to_string(measure)) + ": window of " +
                                std::to_string(w.rows) + " x " + std::to_string(w.cols) +
                                " (need at least " + std::to_string(min_rows(measure)) +
                                " rows and 3 columns)");
  }
}

template <class RowFn>
StencilRowSums sum_stencil_rows(const GrayWindow& w, RowFn row_fn) {
  StencilRowSums total;
  for (int r = 1; r + 1 < w.rows; ++r) {
    const StencilRowSums s = row_fn(w.row(r - 1), w.row(r), w.row(r + 1));
    total.sum += s.sum;
    total.sum_sq += s.sum_sq;
    total.count += s.count;
  }
  return total;
}

}  // namespace

const std::vector<FocusMeasure>& all_focus_measures() {
  static const std::vector<FocusMeasure> all = {
      FocusMeasure::kGradient,  FocusMeasure::kLaplacian,         FocusMeasure::kWavelet,
      FocusMeasure::kTenengrad, FocusMeasure::kBrenner,           FocusMeasure::kLaplacianVariance,
      FocusMeasure::kNormalizedVariance};
  return all;
}

std::string_view to_string(FocusMeasure measure) {
  switch (measure) {
    case FocusMeasure::kGradient: return "gradient";
    case FocusMeasure::kLaplacian: return "laplacian";
    case FocusMeasure::kWavelet: return "dwt";
    case FocusMeasure::kTenengrad: return "tenengrad";
    case FocusMeasure::kBrenner: return "brenner";
    case FocusMeasure::kLaplacianVariance: return "laplacian-variance";
    case FocusMeasure::kNormalizedVariance: return "normalized-variance";
  }
  return "?";
}

FocusMeasure parse_focus_measure(const std::string& name) {
  std::string names;
  for (FocusMeasure m : all_focus_measures()) {
    if (name == to_string(m)) return m;
    names += (names.empty() ? "" : ", ") + std::string(to_string(m));
  }
  throw InputError("unknown focus measure '" + name + "' (one of: " + names + ")");
}

int min_rows(FocusMeasure measure) {
  switch (measure) {
    case FocusMeasure::kLaplacian:
    case FocusMeasure::kTenengrad:
    case FocusMeasure::kLaplacianVariance: return 3;
    default: return 1;
  }
}

double focus_measure(FocusMeasure measure, const GrayWindow& window) {
  check_window(measure, window);
  switch (measure) {
    case FocusMeasure::kGradient: return gradient_energy(window);
    case FocusMeasure::kLaplacian: return laplacian_energy(window);
    case FocusMeasure::kWavelet: return wavelet_ratio(window);
    case FocusMeasure::kTenengrad: return tenengrad(window);
    case FocusMeasure::kBrenner: return brenner(window);
    case FocusMeasure::kLaplacianVariance: return laplacian_variance(window);
    case FocusMeasure::kNormalizedVariance: return normalized_variance(window);
  }
  return 0.0;
}

double gradient_energy_line(std::span<const double> line) {
  const double* x = line.data();
  if (line.size() < 2) return 0.0;
  return sum_responses(0, line.size() - 1, [x](std::size_t c) { return x[c + 1] - x[c]; }).sum_sq;
}

double brenner_line(std::span<const double> line) {
  const double* x = line.data();
  if (line.size() < 3) return 0.0;
  return sum_responses(0, line.size() - 2, [x](std::size_t c) { return x[c + 2] - x[c]; }).sum_sq;
}

double line_difference_energy(std::span<const double> a, std::span<const double> b) {
  if (a.size() != b.size()) {
    throw std::invalid_argument("line_difference_energy: lines of " + std::to_string(a.size()) +
                                " and " + std::to_string(b.size()) + " samples");
  }
  const double *pa = a.data(), *pb = b.data();
  return sum_responses(0, a.size(), [pa, pb](std::size_t c) { return pb[c] - pa[c]; }).sum_sq;
}

StencilRowSums laplacian_energy_row(std::span<const double> above, std::span<const double> mid,
                                    std::span<const double> below) {
  check_row(above, mid, below);
  const double *a = above.data(), *m = mid.data(), *b = below.data();
  // Table 1: [-1 -4 -1; -4 20 -4; -1 -4 -1] (symmetric: convolution = correlation).
  return sum_responses(1, mid.size() - 1, [a, m, b](std::size_t c) {
    return 20.0 * m[c] - 4.0 * (m[c - 1] + m[c + 1] + a[c] + b[c]) -
           (a[c - 1] + a[c + 1] + b[c - 1] + b[c + 1]);
  });
}

StencilRowSums tenengrad_row(std::span<const double> above, std::span<const double> mid,
                             std::span<const double> below) {
  check_row(above, mid, below);
  const double *a = above.data(), *m = mid.data(), *b = below.data();
  std::array<double, kLanes> acc{};
  const std::size_t end = mid.size() - 1;
  auto g2 = [a, m, b](std::size_t c) {
    const double gx = (a[c + 1] - a[c - 1]) + 2.0 * (m[c + 1] - m[c - 1]) + (b[c + 1] - b[c - 1]);
    const double gy = (b[c - 1] + 2.0 * b[c] + b[c + 1]) - (a[c - 1] + 2.0 * a[c] + a[c + 1]);
    return gx * gx + gy * gy;
  };
  std::size_t c = 1;
  for (; c + kLanes <= end; c += kLanes) {
    for (std::size_t k = 0; k < kLanes; ++k) acc[k] += g2(c + k);
  }
  for (; c < end; ++c) acc[0] += g2(c);
  return {0.0, lane_total(acc), end - 1};
}

StencilRowSums laplacian4_row(std::span<const double> above, std::span<const double> mid,
                              std::span<const double> below) {
  check_row(above, mid, below);
  const double *a = above.data(), *m = mid.data(), *b = below.data();
  // [0 1 0; 1 -4 1; 0 1 0]: cv::Laplacian with ksize 1.
  return sum_responses(1, mid.size() - 1, [a, m, b](std::size_t c) {
    return (a[c] + b[c]) + (m[c - 1] + m[c + 1]) - 4.0 * m[c];
  });
}

Moments Moments::of(std::span<const double> samples) {
  Moments out;
  if (samples.empty()) return out;
  const double* x = samples.data();
  double sum = 0.0;
  for (std::size_t i = 0; i < samples.size(); ++i) sum += x[i];
  out.count = static_cast<double>(samples.size());
  out.mean = sum / out.count;
  const double mean = out.mean;
  out.m2 = sum_responses(0, samples.size(), [x, mean](std::size_t i) { return x[i] - mean; }).sum_sq;
  return out;
}

void Moments::merge(const Moments& other) {
  if (other.count == 0.0) return;
  if (count == 0.0) {
    *this = other;
    return;
  }
  const double n = count + other.count;
  const double delta = other.mean - mean;
  m2 += other.m2 + delta * delta * count * other.count / n;
  mean += delta * other.count / n;
  count = n;
}

double normalized_variance(const Moments& moments) {
  return moments.count > 0.0 && moments.mean != 0.0 ? moments.variance() / moments.mean : 0.0;
}

double stencil_variance(const StencilRowSums& sums) {
  if (sums.count == 0) return 0.0;
  const double n = static_cast<double>(sums.count);
  const double mean = sums.sum / n;
  return sums.sum_sq / n - mean * mean;
}

double gradient_energy(const GrayWindow& w) {
  check_window(FocusMeasure::kGradient, w);
  double total = 0.0;
  for (int r = 0; r < w.rows; ++r) total += gradient_energy_line(w.row(r));
  return total / w.rows;
}

double laplacian_energy(const GrayWindow& w) {
  check_window(FocusMeasure::kLaplacian, w);
  return sum_stencil_rows(w, laplacian_energy_row).sum_sq;
}

double tenengrad(const GrayWindow& w) {
  check_window(FocusMeasure::kTenengrad, w);
  const StencilRowSums s = sum_stencil_rows(w, tenengrad_row);
  return s.sum_sq / static_cast<double>(s.count);
}

double brenner(const GrayWindow& w) {
  check_window(FocusMeasure::kBrenner, w);
  double total = 0.0;
  for (int r = 0; r < w.rows; ++r) total += brenner_line(w.row(r));
  return total / (static_cast<double>(w.rows) * (w.cols - 2));
}

double laplacian_variance(const GrayWindow& w) {
  check_window(FocusMeasure::kLaplacianVariance, w);
  return stencil_variance(sum_stencil_rows(w, laplacian4_row));
}

double normalized_variance(const GrayWindow& w) {
  check_window(FocusMeasure::kNormalizedVariance, w);
  Moments m;
  for (int r = 0; r < w.rows; ++r) m.merge(Moments::of(w.row(r)));
  return normalized_variance(m);
}

}  // namespace lf

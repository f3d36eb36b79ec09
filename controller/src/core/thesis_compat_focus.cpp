#include "lf/core/thesis_compat_focus.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "lf/core/wavelet_focus.h"

namespace lf {
namespace {

void need(const GrayWindow& w, int rows, int cols, const char* what) {
  if (w.rows < rows || w.cols < cols) {
    throw std::invalid_argument(std::string(what) + ": window of " + std::to_string(w.rows) +
                                " x " + std::to_string(w.cols) + " (need at least " +
                                std::to_string(rows) + " x " + std::to_string(cols) + ")");
  }
}

}  // namespace

std::string_view to_string(ThesisCompatMeasure measure) {
  switch (measure) {
    case ThesisCompatMeasure::kGradient: return "gradient-compat";
    case ThesisCompatMeasure::kLaplacian: return "laplacian-compat";
    case ThesisCompatMeasure::kWavelet: return "dwt-compat";
  }
  return "?";
}

double thesis_compat_gradient(const GrayWindow& w) {
  need(w, 1, 1, "gradient-compat");
  double total = 0.0;
  for (int c = 0; c < w.cols; ++c) {
    double telescoped = 0.0;  // sum over n of x(n) - x(n+1), as the loop builds g_x
    for (int r = 0; r + 1 < w.rows; ++r) telescoped += w.at(r, c) - w.at(r + 1, c);
    total += telescoped * telescoped;
  }
  return total;
}

double thesis_compat_laplacian(const GrayWindow& w) {
  need(w, 4, 4, "laplacian-compat");
  double total = 0.0;
  // MATLAB x = 2:rows-2 is zero-based 1..rows-3.
  for (int r = 1; r <= w.rows - 3; ++r) {
    for (int c = 1; c <= w.cols - 3; ++c) {
      const double v = -w.at(r - 1, c - 1) - 4 * w.at(r - 1, c) - w.at(r - 1, c + 1) -
                       4 * w.at(r, c - 1) + 20 * w.at(r, c) - 4 * w.at(r, c + 1) -
                       w.at(r + 1, c - 1) - 4 * w.at(r + 1, c) - w.at(r + 1, c + 1);
      total += v * v;
    }
  }
  return total;
}

double thesis_compat_wavelet(const GrayWindow& w) {
  need(w, 1, 1, "dwt-compat");
  const Dwt2 level1 = dwt2(w);
  const Dwt2 level2 = dwt2(GrayWindow(level1.approx, level1.rows, level1.cols));
  const double last_approx = level2.approx.back();
  const double detail_sq =
      level1.detail_energy() + level2.detail_energy() + last_approx * last_approx;
  double image_sq = 0.0;
  for (double v : w.samples) image_sq += v * v;
  const double detail_norm = std::sqrt(detail_sq), image_norm = std::sqrt(image_sq);
  const double rest = image_norm - detail_norm;
  if (detail_norm == 0.0) return 0.0;
  return rest > 0.0 ? detail_norm / rest : std::numeric_limits<double>::infinity();
}

double thesis_compat_focus_measure(ThesisCompatMeasure measure, const GrayWindow& window) {
  switch (measure) {
    case ThesisCompatMeasure::kGradient: return thesis_compat_gradient(window);
    case ThesisCompatMeasure::kLaplacian: return thesis_compat_laplacian(window);
    case ThesisCompatMeasure::kWavelet: return thesis_compat_wavelet(window);
  }
  return 0.0;
}

}  // namespace lf

#pragma once
// Passive focus measures on a focus window (gray_window.h): the thesis's three (section 2.3,
// equations 4, 6 and 9, with the arithmetic of docs/thesis-method.md defect 5 corrected) and the
// usual best performers of the focus-measure literature (Pertuz et al. 2013; docs/physics.md 4).
// Every measure grows as the image gets sharper. Pure functions, no allocation except the
// wavelet transform's.
//
// | measure              | definition (x = samples, rows r = lines, cols c = pixels)       |
// |----------------------|-----------------------------------------------------------------|
// | gradient             | eq. 4 per line, sum_c (x[c+1] - x[c])^2, averaged over the      |
// |                      | window's lines (eq. 5, moving average over k = rows lines)      |
// | laplacian            | eq. 6: sum over interior pixels of (table 1 kernel * x)^2       |
// | dwt                  | eq. 9: |h|^2 / (|f|^2 - |h|^2), 4-tap Daubechies, level 2       |
// | tenengrad            | mean over interior pixels of Sobel gx^2 + gy^2 (TENG)           |
// | brenner              | mean over pixels of (x[c+2] - x[c])^2 along the line (BREN)     |
// | laplacian-variance   | variance of the 4-neighbour Laplacian over interior pixels      |
// | normalized-variance  | variance / mean of the samples (GLVN)                           |
//
// "Interior" is every pixel whose 3 x 3 neighbourhood lies inside the window (no border
// extension), so a value never depends on invented samples. The thesis measures are sums as its
// equations write them; the literature measures are means as Pertuz's fmeasure.m computes them.
// Variances are population variances (divide by N).
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "lf/core/gray_window.h"

namespace lf {

enum class FocusMeasure {
  kGradient,
  kLaplacian,
  kWavelet,
  kTenengrad,
  kBrenner,
  kLaplacianVariance,
  kNormalizedVariance,
};

/// Every measure, in the order above.
const std::vector<FocusMeasure>& all_focus_measures();
/// Command-line name: gradient, laplacian, dwt, tenengrad, brenner, laplacian-variance,
/// normalized-variance.
std::string_view to_string(FocusMeasure measure);
/// The measure called name; throws lf::InputError listing the names otherwise.
FocusMeasure parse_focus_measure(const std::string& name);
/// Fewest window rows the measure needs: 3 for the 3 x 3 stencils, 1 otherwise.
int min_rows(FocusMeasure measure);

/// The measure on one window. Throws std::invalid_argument when the window has fewer than
/// min_rows(measure) rows or fewer than 3 columns.
double focus_measure(FocusMeasure measure, const GrayWindow& window);

double gradient_energy(const GrayWindow& window);
double laplacian_energy(const GrayWindow& window);
double tenengrad(const GrayWindow& window);
double brenner(const GrayWindow& window);
double laplacian_variance(const GrayWindow& window);
double normalized_variance(const GrayWindow& window);
// wavelet_ratio(): wavelet_focus.h.

// The per-line and per-row pieces the measures are made of. The streaming form
// (streaming_focus.h) keeps these per line, so both forms run the same arithmetic.

/// Equation 4 on one line: sum_c (x[c+1] - x[c])^2.
double gradient_energy_line(std::span<const double> line);
/// Sum over c of (x[c+2] - x[c])^2 on one line.
double brenner_line(std::span<const double> line);
/// The along-track gradient energy between two lines of the same size: sum_c (b[c] - a[c])^2.
/// Throws std::invalid_argument on different sizes.
double line_difference_energy(std::span<const double> a, std::span<const double> b);

/// Sums of a stencil response r over the interior pixels of one row.
struct StencilRowSums {
  double sum = 0.0;     ///< sum of r
  double sum_sq = 0.0;  ///< sum of r^2 (for Tenengrad: of gx^2 + gy^2)
  std::size_t count = 0;
};
/// Row `mid` with its neighbours above and below (all the same size, >= 3).
StencilRowSums laplacian_energy_row(std::span<const double> above, std::span<const double> mid,
                                    std::span<const double> below);
StencilRowSums tenengrad_row(std::span<const double> above, std::span<const double> mid,
                             std::span<const double> below);
StencilRowSums laplacian4_row(std::span<const double> above, std::span<const double> mid,
                              std::span<const double> below);

/// Count, mean and sum of squared deviations of a set of samples; merge() combines two sets
/// exactly (Chan et al.), which keeps the variance accurate when the mean is large.
struct Moments {
  double count = 0.0;
  double mean = 0.0;
  double m2 = 0.0;
  static Moments of(std::span<const double> samples);
  void merge(const Moments& other);
  double variance() const { return count > 0.0 ? m2 / count : 0.0; }
};

/// Variance / mean from moments; 0 for an empty set or a zero mean.
double normalized_variance(const Moments& moments);
/// Population variance of a stencil response from its summed rows.
double stencil_variance(const StencilRowSums& sums);

}  // namespace lf

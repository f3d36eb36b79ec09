#pragma once
// The wavelet focus measure of Kautsky et al. 2002 as the thesis writes it (equation 9, with the
// squared norms that its code replaced by norms, docs/thesis-method.md defect 5): the energy of the
// detail sub-bands of a level-2 2-D DWT against the rest of the image energy. 4-tap Daubechies
// filters (PyWavelets "db2", MATLAB/DIPUM "db4"), half-sample symmetric extension, the conventions
// of PyWavelets' dwt2/wavedec2 in their default mode, so that library can check this one.
#include <span>
#include <vector>

#include "lf/core/gray_window.h"

namespace lf {

/// Decomposition filters, PyWavelets order: out[k] = sum_j f[j] x[2k + 1 - j].
struct DaubechiesFilters {
  double low[4];
  double high[4];
};
/// The 4-tap Daubechies pair from its closed form, h = (1 + s, 3 + s, 3 - s, 1 - s) / (4 sqrt 2)
/// with s = sqrt 3.
const DaubechiesFilters& daubechies4();

/// Coefficients per axis after one level on n samples: floor((n + 3) / 2).
int dwt_length(int n);

/// One level along a line with symmetric extension (x[-1 - i] = x[i], x[n + i] = x[n - 1 - i]).
/// approx and detail must have dwt_length(x.size()) elements; throws std::invalid_argument
/// otherwise or when x is empty.
void dwt_1d(std::span<const double> x, std::span<double> approx, std::span<double> detail);

/// One level of the separable 2-D transform, sub-bands named as PyWavelets' dwt2 returns them:
/// approx (low, low), horizontal (high along rows' axis 0, low along axis 1), vertical (low,
/// high), diagonal (high, high). Each is rows x cols, row-major.
struct Dwt2 {
  int rows = 0;
  int cols = 0;
  std::vector<double> approx, horizontal, vertical, diagonal;
  double detail_energy() const;  ///< sum of squares over the three detail sub-bands
};

Dwt2 dwt2(const GrayWindow& window);
/// The axis-0 half of dwt2, given every row's axis-1 transform (low[r], high[r], all of the same
/// length). The streaming measure keeps each line's axis-1 transform and calls this.
Dwt2 dwt2_from_row_transforms(const std::vector<std::span<const double>>& low_rows,
                              const std::vector<std::span<const double>>& high_rows);

/// Equation 9 with level 2: |h|^2 / (|f|^2 - |h|^2), h every detail coefficient of both levels.
/// 0 for a constant window; +infinity when the details hold all the energy (never for an image
/// with a mean brightness). Allocates its buffers on each call: a WaveletRatioWorkspace does not.
double wavelet_ratio(const GrayWindow& window);

/// Equation 9 with buffers kept between calls: after the first call for a window size nothing is
/// allocated (fresh buffers of a 20 x 1600 window cost more than the transform: the allocator
/// hands blocks this large back to the system and takes them again zero-filled).
class WaveletRatioWorkspace {
 public:
  double ratio(const GrayWindow& window);
  /// From every row's axis-1 transform (dwt2_from_row_transforms) and the window's sum x^2.
  double ratio_from_row_transforms(const std::vector<std::span<const double>>& low_rows,
                                   const std::vector<std::span<const double>>& high_rows,
                                   double image_energy);

 private:
  std::vector<double> low_, high_;
  std::vector<std::span<const double>> low_rows_, high_rows_;
  Dwt2 level1_, level2_;
};

}  // namespace lf

#pragma once
// The thesis's passive focus measures as its MATLAB prototype computed them for figures 14-16
// (appendix 7.6.1-7.6.3), defects included (docs/thesis-method.md defect 5), to reproduce its
// observations (docs/fidelity.md F11). The correct measures are focus_measures.h and
// wavelet_focus.h.
#include <string_view>

#include "lf/core/gray_window.h"

namespace lf {

enum class ThesisCompatMeasure { kGradient, kLaplacian, kWavelet };

/// "gradient-compat", "laplacian-compat", "dwt-compat".
std::string_view to_string(ThesisCompatMeasure measure);

/// focus_sim_general.m's "1D algorithm": gradient_energy() on every column of the window (along
/// track), whose sum(g_x)^2 squares a telescoping sum: per column (x[first] - x[last])^2, summed.
double thesis_compat_gradient(const GrayWindow& window);
/// f_laplacian.m: the table 1 kernel squared and summed (correct), but its loops x = 2:rows-2,
/// y = 2:cols-2 skip the last interior row and column.
double thesis_compat_laplacian(const GrayWindow& window);
/// The DWT lines of focus_sim_general.m: norms where equation 9 has squared norms,
/// |h| / (|f| - |h|), and a detail index off by one that counts the last level-2 approximation
/// coefficient as detail. (The DIPUM wavefast it called is replaced by wavelet_focus.h's
/// transform; both are 4-tap Daubechies with symmetric extension.)
double thesis_compat_wavelet(const GrayWindow& window);

double thesis_compat_focus_measure(ThesisCompatMeasure measure, const GrayWindow& window);

}  // namespace lf

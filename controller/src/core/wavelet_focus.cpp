#include "lf/core/wavelet_focus.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace lf {
namespace {

// Half-sample symmetric index into [0, n) for any integer i (period 2n).
int reflect(int i, int n) {
  const int period = 2 * n;
  int k = i % period;
  if (k < 0) k += period;
  return k < n ? k : period - 1 - k;
}

double sum_sq(const std::vector<double>& v) {
  double a = 0.0, b = 0.0;
  std::size_t i = 0;
  for (; i + 2 <= v.size(); i += 2) {
    a += v[i] * v[i];
    b += v[i + 1] * v[i + 1];
  }
  if (i < v.size()) a += v[i] * v[i];
  return a + b;
}

// Axis-0 pass: out row k = sum_j f[j] * in row reflect(2k + 1 - j), for the low and the high
// filter, on whole rows at a time (contiguous, so the inner loop vectorises).
void column_pass(const std::vector<std::span<const double>>& in, int cols, std::vector<double>& low,
                 std::vector<double>& high) {
  const DaubechiesFilters& f = daubechies4();
  const int n = static_cast<int>(in.size());
  const int out_rows = dwt_length(n);
  const auto width = static_cast<std::size_t>(cols);
  low.assign(static_cast<std::size_t>(out_rows) * width, 0.0);
  high.assign(static_cast<std::size_t>(out_rows) * width, 0.0);
  for (int k = 0; k < out_rows; ++k) {
    double* lo = low.data() + static_cast<std::size_t>(k) * width;
    double* hi = high.data() + static_cast<std::size_t>(k) * width;
    for (int j = 0; j < 4; ++j) {
      const double* x = in[static_cast<std::size_t>(reflect(2 * k + 1 - j, n))].data();
      const double fl = f.low[j], fh = f.high[j];
      for (std::size_t c = 0; c < width; ++c) {
        lo[c] += fl * x[c];
        hi[c] += fh * x[c];
      }
    }
  }
}

void rows_of(const std::vector<double>& v, int rows, int cols,
             std::vector<std::span<const double>>& out) {
  out.clear();
  for (int r = 0; r < rows; ++r) {
    out.emplace_back(v.data() + static_cast<std::size_t>(r) * static_cast<std::size_t>(cols),
                     static_cast<std::size_t>(cols));
  }
}

// Axis-1 transform of every row into low/high (rows x dwt_length(cols)), with row views.
void row_pass(const GrayWindow& window, std::vector<double>& low, std::vector<double>& high,
              std::vector<std::span<const double>>& low_rows,
              std::vector<std::span<const double>>& high_rows) {
  if (window.rows == 0 || window.cols == 0) throw std::invalid_argument("dwt2: empty window");
  const int m = dwt_length(window.cols);
  const auto width = static_cast<std::size_t>(m);
  low.resize(static_cast<std::size_t>(window.rows) * width);
  high.resize(low.size());
  for (int r = 0; r < window.rows; ++r) {
    const std::size_t at = static_cast<std::size_t>(r) * width;
    dwt_1d(window.row(r), std::span<double>(low.data() + at, width),
           std::span<double>(high.data() + at, width));
  }
  rows_of(low, window.rows, m, low_rows);
  rows_of(high, window.rows, m, high_rows);
}

void column_passes(const std::vector<std::span<const double>>& low_rows,
                   const std::vector<std::span<const double>>& high_rows, Dwt2& out) {
  if (low_rows.empty() || low_rows.size() != high_rows.size()) {
    throw std::invalid_argument("dwt2: need the same number (> 0) of low and high rows");
  }
  const std::size_t cols = low_rows.front().size();
  for (std::size_t r = 0; r < low_rows.size(); ++r) {
    if (low_rows[r].size() != cols || high_rows[r].size() != cols) {
      throw std::invalid_argument("dwt2: row transforms of different lengths");
    }
  }
  out.rows = dwt_length(static_cast<int>(low_rows.size()));
  out.cols = static_cast<int>(cols);
  // Axis 1 low then axis 0 low/high: approx and horizontal; axis 1 high: vertical and diagonal.
  column_pass(low_rows, out.cols, out.approx, out.horizontal);
  column_pass(high_rows, out.cols, out.vertical, out.diagonal);
}

double ratio_of(double details, double image_energy) {
  const double rest = image_energy - details;
  if (details == 0.0) return 0.0;
  return rest > 0.0 ? details / rest : std::numeric_limits<double>::infinity();
}

}  // namespace

const DaubechiesFilters& daubechies4() {
  static const DaubechiesFilters filters = [] {
    const double s = std::sqrt(3.0);
    const double d = 4.0 * std::sqrt(2.0);
    const double h[4] = {(1 + s) / d, (3 + s) / d, (3 - s) / d, (1 - s) / d};
    // Decomposition low-pass is h reversed; high-pass the quadrature mirror (-1)^k h[k].
    DaubechiesFilters out{};
    for (int j = 0; j < 4; ++j) {
      out.low[j] = h[3 - j];
      out.high[j] = (j % 2 == 0 ? -1.0 : 1.0) * h[j];
    }
    return out;
  }();
  return filters;
}

int dwt_length(int n) { return (n + 3) / 2; }

void dwt_1d(std::span<const double> x, std::span<double> approx, std::span<double> detail) {
  const int n = static_cast<int>(x.size());
  const int m = dwt_length(n);
  if (n == 0 || approx.size() != static_cast<std::size_t>(m) ||
      detail.size() != static_cast<std::size_t>(m)) {
    throw std::invalid_argument("dwt_1d: " + std::to_string(n) + " samples need " +
                                std::to_string(m) + " outputs each");
  }
  const DaubechiesFilters& f = daubechies4();
  // Away from the ends the indices need no reflection: 2k + 1 - j in [0, n) for j = 0..3.
  const int first_inner = 1, end_inner = n / 2;
  auto edge = [&](int k) {
    double a = 0.0, d = 0.0;
    for (int j = 0; j < 4; ++j) {
      const double v = x[static_cast<std::size_t>(reflect(2 * k + 1 - j, n))];
      a += f.low[j] * v;
      d += f.high[j] * v;
    }
    approx[static_cast<std::size_t>(k)] = a;
    detail[static_cast<std::size_t>(k)] = d;
  };
  for (int k = 0; k < std::min(first_inner, m); ++k) edge(k);
  for (int k = first_inner; k < end_inner; ++k) {
    const double* p = x.data() + 2 * k - 2;  // p[3 - j] = x[2k + 1 - j]
    approx[static_cast<std::size_t>(k)] =
        f.low[0] * p[3] + f.low[1] * p[2] + f.low[2] * p[1] + f.low[3] * p[0];
    detail[static_cast<std::size_t>(k)] =
        f.high[0] * p[3] + f.high[1] * p[2] + f.high[2] * p[1] + f.high[3] * p[0];
  }
  for (int k = std::max(end_inner, first_inner); k < m; ++k) edge(k);
}

double Dwt2::detail_energy() const {
  return sum_sq(horizontal) + sum_sq(vertical) + sum_sq(diagonal);
}

Dwt2 dwt2_from_row_transforms(const std::vector<std::span<const double>>& low_rows,
                              const std::vector<std::span<const double>>& high_rows) {
  Dwt2 out;
  column_passes(low_rows, high_rows, out);
  return out;
}

Dwt2 dwt2(const GrayWindow& window) {
  std::vector<double> low, high;
  std::vector<std::span<const double>> low_rows, high_rows;
  row_pass(window, low, high, low_rows, high_rows);
  return dwt2_from_row_transforms(low_rows, high_rows);
}

double wavelet_ratio(const GrayWindow& window) {
  WaveletRatioWorkspace w;
  return w.ratio(window);
}

double WaveletRatioWorkspace::ratio(const GrayWindow& window) {
  // Row by row, as the streaming form adds its per-line energies.
  double energy = 0.0;
  for (int r = 0; r < window.rows; ++r) {
    double e = 0.0;
    for (double v : window.row(r)) e += v * v;
    energy += e;
  }
  row_pass(window, low_, high_, low_rows_, high_rows_);
  column_passes(low_rows_, high_rows_, level1_);
  return ratio_from_row_transforms({}, {}, energy);
}

double WaveletRatioWorkspace::ratio_from_row_transforms(
    const std::vector<std::span<const double>>& low_rows,
    const std::vector<std::span<const double>>& high_rows, double image_energy) {
  // Empty rows: level1_ is already there (from ratio()).
  if (!low_rows.empty() || !high_rows.empty()) column_passes(low_rows, high_rows, level1_);
  row_pass(GrayWindow(level1_.approx, level1_.rows, level1_.cols), low_, high_, low_rows_,
           high_rows_);
  column_passes(low_rows_, high_rows_, level2_);
  return ratio_of(level1_.detail_energy() + level2_.detail_energy(), image_energy);
}

}  // namespace lf

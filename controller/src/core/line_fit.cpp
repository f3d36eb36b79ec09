#include "lf/core/line_fit.h"

#include <algorithm>
#include <cmath>

namespace lf {

double CentredLine::slope_stderr() const {
  return sxx > 0 ? correlation_factor * sigma / std::sqrt(sxx) : 0.0;
}

double CentredLine::x_at_stderr(double y, double sigma_floor) const {
  const double s = std::max(sigma, sigma_floor);
  const double dx = x_at(y) - x_mean;
  const double var_y = s * s / static_cast<double>(n) + dx * dx * s * s / sxx;
  return correlation_factor * std::sqrt(var_y) / std::abs(slope);
}

std::optional<CentredLine> fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = std::min(x.size(), y.size());
  if (n < 2) return std::nullopt;
  CentredLine f;
  f.n = n;
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < n; ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= static_cast<double>(n);
  my /= static_cast<double>(n);
  double sxy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    f.sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
  }
  if (!(f.sxx > 0)) return std::nullopt;
  f.x_mean = mx;
  f.intercept = my;
  f.slope = sxy / f.sxx;
  if (n > 2) {
    double ssr = 0, lag1 = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double r = y[i] - f.at(x[i]);
      ssr += r * r;
      if (i > 0) lag1 += r * (y[i - 1] - f.at(x[i - 1]));
    }
    f.sigma = std::sqrt(ssr / static_cast<double>(n - 2));
    if (n > 3 && ssr > 0) {
      const double r1 = std::clamp(lag1 / ssr, 0.0, 0.95);
      f.correlation_factor = std::sqrt((1 + r1) / (1 - r1));
    }
  }
  return f;
}

}  // namespace lf

#pragma once
// Least-squares straight lines with their uncertainty, centred for precision (stage counts are
// around 1e6). Shared by every calibration estimator.
#include <cstddef>
#include <optional>
#include <vector>

namespace lf {

/// y = intercept + slope * (x - x_mean).
struct CentredLine {
  double x_mean = 0.0;
  double intercept = 0.0;  ///< y at x_mean
  double slope = 0.0;
  double sigma = 0.0;  ///< residual standard deviation (n - 2 degrees of freedom; 0 for n = 2)
  double sxx = 0.0;    ///< sum of (x - x_mean)^2
  std::size_t n = 0;
  /// sqrt((1 + r) / (1 - r)) for the lag-1 autocorrelation r >= 0 of the residuals in the order
  /// given: averaged sensor readings polled faster than their window are not independent, and
  /// the standard errors below are widened by this to account for it.
  double correlation_factor = 1.0;
  double at(double x) const { return intercept + slope * (x - x_mean); }
  double slope_stderr() const;
  /// x where the line reaches y, and its standard error for a y known exactly, with sigma_y
  /// used in place of the residual sigma when that is larger (few points).
  double x_at(double y) const { return x_mean + (y - intercept) / slope; }
  double x_at_stderr(double y, double sigma_floor) const;
};

/// Points in acquisition order. nullopt with fewer than 2 points or no spread in x.
std::optional<CentredLine> fit_line(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace lf

#include "lf/core/prerun_tilt.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace lf {
namespace {

// A curvature needs readings over at least this much of the surface, and this many of them.
constexpr double kQuadraticSpanMm = 2.0;
constexpr std::size_t kQuadraticReadings = 8;
constexpr std::size_t kMinReadings = 4;

struct Surface {
  double height_at(double du) const { return a + b * du + c * du * du; }
  double a = 0, b = 0, c = 0;
  double slope_stderr = 0;
};

// A curvature is kept only when it stands this many standard errors clear of zero: a noise
// curvature extrapolated to the pairs' spots would bias a flat target.
constexpr double kCurvatureSignificance = 3.0;

// Least squares z = a + b du (+ c du^2 when asked).
std::optional<Surface> fit_polynomial(const std::vector<double>& du, const std::vector<double>& z,
                                      bool quadratic, double* curvature_stderr) {
  const auto n = static_cast<Eigen::Index>(du.size());
  double lo = du.front(), hi = du.front();
  for (double v : du) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  const Eigen::Index k = quadratic ? 3 : 2;
  Eigen::MatrixXd A(n, k);
  Eigen::VectorXd y(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    A(i, 0) = 1.0;
    A(i, 1) = du[static_cast<std::size_t>(i)];
    if (quadratic) A(i, 2) = du[static_cast<std::size_t>(i)] * du[static_cast<std::size_t>(i)];
    y(i) = z[static_cast<std::size_t>(i)];
  }
  const Eigen::MatrixXd normal = A.transpose() * A;
  Eigen::LDLT<Eigen::MatrixXd> ldlt(normal);
  if (ldlt.info() != Eigen::Success || !(hi > lo)) return std::nullopt;
  const Eigen::VectorXd p = ldlt.solve(A.transpose() * y);
  const double dof = static_cast<double>(n - k);
  const double sigma2 = dof > 0 ? (A * p - y).squaredNorm() / dof : 0.0;
  const Eigen::MatrixXd cov = sigma2 * ldlt.solve(Eigen::MatrixXd::Identity(k, k));
  Surface s;
  s.a = p(0);
  s.b = p(1);
  s.c = quadratic ? p(2) : 0.0;
  s.slope_stderr = std::sqrt(std::max(0.0, cov(1, 1)));
  if (quadratic && curvature_stderr) *curvature_stderr = std::sqrt(std::max(0.0, cov(2, 2)));
  return s;
}

std::optional<Surface> fit_surface(const std::vector<double>& du, const std::vector<double>& z) {
  const auto [lo, hi] = std::minmax_element(du.begin(), du.end());
  if (du.size() >= kQuadraticReadings && *hi - *lo >= kQuadraticSpanMm) {
    double c_stderr = 0.0;
    const auto q = fit_polynomial(du, z, true, &c_stderr);
    if (q && std::abs(q->c) > kCurvatureSignificance * c_stderr) return q;
  }
  return fit_polynomial(du, z, false, nullptr);
}

}  // namespace

std::optional<TiltCorrectedFit> tilt_corrected_counts_per_mm(
    const std::vector<DistancePositionPair>& pairs, const std::vector<BackMoveReading>& back_move,
    double reference_distance_mm, double laser_offset_mm, double tilt_deg, double window_mm) {
  if (pairs.size() < 3) return std::nullopt;
  const double tilt = tilt_deg * std::numbers::pi / 180.0;
  const double sin_t = std::sin(tilt), cos_t = std::cos(tilt);
  // Where a reading's spot was, for the camera line at scan_mm: a longer reading than the
  // reference saw the surface lower, nearer the camera line.
  auto spot_mm = [&](double scan_mm, double distance_mm) {
    return scan_mm + laser_offset_mm - (distance_mm - reference_distance_mm) * sin_t;
  };
  double centre_mm = 0;
  for (const auto& p : pairs) centre_mm += spot_mm(0.0, p.distance_mm);
  centre_mm /= static_cast<double>(pairs.size());

  // The surface, relative to the focal plane with Z at its start: below it by (d - d_ref) cos.
  std::vector<double> du, z;
  for (const auto& r : back_move) {
    const double u = spot_mm(r.scan_mm, r.distance_mm) - centre_mm;
    if (std::abs(u) > window_mm) continue;
    du.push_back(u);
    z.push_back(-(r.distance_mm - reference_distance_mm) * cos_t);
  }
  if (du.size() < kMinReadings) return std::nullopt;
  const auto surface = fit_surface(du, z);
  if (!surface) return std::nullopt;

  // Each pair's reading as a flat surface at the height under the mean spot would have read it.
  std::vector<DistancePositionPair> corrected = pairs;
  for (auto& p : corrected) {
    const double u = spot_mm(0.0, p.distance_mm) - centre_mm;
    p.distance_mm += (surface->height_at(u) - surface->height_at(0.0)) / cos_t;
  }
  const auto fit = fit_counts_per_mm(corrected);
  if (!fit) return std::nullopt;
  TiltCorrectedFit out;
  out.spot_mm = centre_mm;
  out.surface_readings = du.size();
  out.surface_slope = {surface->b, surface->slope_stderr};
  // The slope's uncertainty scales the readings by tan(tilt) * sigma_b.
  out.counts_per_mm = {std::abs(fit->slope),
                       std::hypot(fit->slope_stderr,
                                  std::abs(fit->slope) * std::tan(tilt) * surface->slope_stderr)};
  return out;
}

}  // namespace lf

#include "lf/core/mixed_rise_fit.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace lf {
namespace {

constexpr double kPartWayFrom = 0.03;
// Plausible bounds: sigma within a factor of the spot's (the real spot and the sensor's moving
// average may widen it), rho within what matte surfaces differ by at the laser line (black
// rubber on white paper is beyond; the caller keeps its half-way edge there), and the sides
// within a tenth of the step of the map's.
constexpr double kSigmaFactor = 1.6;
constexpr double kMaxReflectanceRatio = 4.0;
constexpr double kMaxSideShift = 0.1;
// A reading this close to a fitted side's height is on it (the sensor's noise is some 0.05 mm);
// the fit needs kMinOnSide on each, and the readings' RMS distance from the fitted curve may be
// at most kMaxResidualMm.
constexpr double kOnSideMm = 0.15;
constexpr std::size_t kMinOnSide = 2;
constexpr double kMaxResidualMm = 0.1;
constexpr int kMaxIterations = 60;
constexpr double kDerivativeStep = 1e-4;  // of each parameter, for the numerical Jacobian

// edge_mm, ln rho, ln sigma_mm, floor_mm, top_mm
using Params = Eigen::Matrix<double, 5, 1>;

double model_mm(const Params& p, double u_mm) {
  const double a = 0.5 * std::erfc(-(u_mm - p[0]) / (std::exp(p[2]) * std::numbers::sqrt2));
  const double rho = std::exp(p[1]);
  const double denominator = rho * a + 1.0 - a;
  const double f = denominator > 0 ? rho * a / denominator : 0.0;
  return p[3] + f * (p[4] - p[3]);
}

double sum_sq(const Params& p, const std::vector<double>& u, const std::vector<double>& h) {
  double s = 0;
  for (std::size_t i = 0; i < u.size(); ++i) s += std::pow(model_mm(p, u[i]) - h[i], 2);
  return s;
}

using Jacobian = Eigen::Matrix<double, Eigen::Dynamic, 5>;

// The model's derivatives by each parameter at every reading, numerically.
Jacobian jacobian(const Params& p, const std::vector<double>& u) {
  Jacobian jac(static_cast<Eigen::Index>(u.size()), 5);
  for (Eigen::Index i = 0; i < jac.rows(); ++i) {
    const double ui = u[static_cast<std::size_t>(i)];
    for (Eigen::Index k = 0; k < 5; ++k) {
      Params up = p, down = p;
      up[k] += kDerivativeStep;
      down[k] -= kDerivativeStep;
      jac(i, k) = (model_mm(up, ui) - model_mm(down, ui)) / (2 * kDerivativeStep);
    }
  }
  return jac;
}

// Levenberg-Marquardt from p; whether it reached a minimum.
bool minimise(Params& p, const std::vector<double>& u, const std::vector<double>& h) {
  const auto n = static_cast<Eigen::Index>(u.size());
  double cost = sum_sq(p, u, h), lambda = 1e-3;
  for (int it = 0; it < kMaxIterations; ++it) {
    const Jacobian jac = jacobian(p, u);
    Eigen::VectorXd r(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      r[i] = model_mm(p, u[static_cast<std::size_t>(i)]) - h[static_cast<std::size_t>(i)];
    }
    const Eigen::Matrix<double, 5, 5> jtj = jac.transpose() * jac;
    const Params jtr = jac.transpose() * r;
    bool stepped = false;
    for (int tries = 0; tries < 20 && !stepped; ++tries) {
      Eigen::Matrix<double, 5, 5> a = jtj;
      a.diagonal() += lambda * jtj.diagonal().cwiseMax(1e-12);
      const Params step = a.ldlt().solve(-jtr);
      const Params next = p + step;
      const double next_cost = sum_sq(next, u, h);
      if (std::isfinite(next_cost) && next_cost <= cost) {
        const bool done =
            step.cwiseAbs().maxCoeff() < 1e-7 || cost - next_cost < 1e-12 * (1 + cost);
        p = next;
        cost = next_cost;
        lambda = std::max(lambda / 3, 1e-9);
        if (done) return true;
        stepped = true;
      } else {
        lambda *= 4;
      }
    }
    if (!stepped) return true;  // no downhill step left: a minimum
  }
  return false;
}

}  // namespace

std::optional<MixedRise> fit_mixed_rise(const std::vector<double>& u_mm,
                                        const std::vector<double>& height_mm,
                                        const MixedRiseGuess& guess) {
  const double step_mm = guess.top_mm - guess.floor_mm;
  if (!(step_mm > 0) || !(guess.sigma_mm > 0) || u_mm.size() != height_mm.size()) {
    return std::nullopt;
  }
  const auto part_way = std::count_if(height_mm.begin(), height_mm.end(), [&](double h) {
    const double f = (h - guess.floor_mm) / step_mm;
    return f > kPartWayFrom && f < 1.0 - kPartWayFrom;
  });
  if (static_cast<std::size_t>(part_way) < kMinMixedRiseReadings) return std::nullopt;

  Params p;
  p << guess.edge_mm, 0.0, std::log(guess.sigma_mm), guess.floor_mm, guess.top_mm;
  if (!minimise(p, u_mm, height_mm)) return std::nullopt;
  MixedRise out{p[0], std::exp(p[1]), std::exp(p[2]), p[3], p[4]};
  const auto on = [&](double side_mm) {
    return static_cast<std::size_t>(
        std::count_if(height_mm.begin(), height_mm.end(),
                      [&](double h) { return std::abs(h - side_mm) <= kOnSideMm; }));
  };
  const double rms_mm = std::sqrt(sum_sq(p, u_mm, height_mm) / static_cast<double>(u_mm.size()));
  const bool plausible =
      std::isfinite(out.edge_mm) && out.sigma_mm <= kSigmaFactor * guess.sigma_mm &&
      out.sigma_mm >= guess.sigma_mm / kSigmaFactor &&
      out.reflectance_ratio <= kMaxReflectanceRatio &&
      out.reflectance_ratio >= 1.0 / kMaxReflectanceRatio &&
      std::abs(out.floor_mm - guess.floor_mm) <= kMaxSideShift * step_mm &&
      std::abs(out.top_mm - guess.top_mm) <= kMaxSideShift * step_mm &&
      on(out.floor_mm) >= kMinOnSide && on(out.top_mm) >= kMinOnSide && rms_mm <= kMaxResidualMm;
  if (!plausible) return std::nullopt;
  // The edge's standard error from the fit's curvature, with the readings' scatter about the
  // curve (five parameters fitted), or the floor given if that is larger.
  const double dof = static_cast<double>(u_mm.size()) - 5.0;
  const double scatter_mm =
      std::max(guess.reading_floor_mm, std::sqrt(sum_sq(p, u_mm, height_mm) / std::max(1.0, dof)));
  const Jacobian jac = jacobian(p, u_mm);
  const Eigen::Matrix<double, 5, 5> covariance =
      (jac.transpose() * jac).inverse() * (scatter_mm * scatter_mm);
  out.edge_stderr_mm = std::sqrt(std::max(0.0, covariance(0, 0)));
  return out;
}

}  // namespace lf

// A rise's edge from readings whose two sides reflect differently, on readings made from the
// model with known edge, ratio and spot (the analytic case), with and without noise.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "lf/core/mixed_rise_fit.h"

namespace lf {
namespace {

constexpr double kStepMm = 9.0;  // floor 0, top 9 mm: a lego brick on the table

// The fraction of the step read with the beam at u: a share a of the Gaussian spot lights the
// top, whose light counts rho times the floor's.
double mixed_fraction(double u_mm, double edge_mm, double rho, double sigma_mm) {
  const double a = 0.5 * std::erfc(-(u_mm - edge_mm) / (sigma_mm * std::numbers::sqrt2));
  return rho * a / (rho * a + 1.0 - a);
}

struct Readings {
  std::vector<double> u_mm, height_mm;
};

// Every spacing_mm from edge - 2.2 to until_mm (default edge + 2.2), starting at phase_mm;
// noise_mm: a fixed alternating error (the sensor's is some 0.05 mm).
Readings rise(double edge_mm, double rho, double sigma_mm, double spacing_mm, double phase_mm,
              double noise_mm, double until_mm = 1e9) {
  Readings r;
  int i = 0;
  for (double u = edge_mm - 2.2 + phase_mm; u <= std::min(edge_mm + 2.2, until_mm);
       u += spacing_mm, ++i) {
    r.u_mm.push_back(u);
    r.height_mm.push_back(kStepMm * mixed_fraction(u, edge_mm, rho, sigma_mm) +
                          (i % 2 ? noise_mm : -noise_mm));
  }
  return r;
}

// Where the reading is half the step: the estimate that assumes equal reflectance.
double half_way_mm(double edge_mm, double rho, double sigma_mm) {
  double lo = edge_mm - 5 * sigma_mm, hi = edge_mm + 5 * sigma_mm;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (mixed_fraction(mid, edge_mm, rho, sigma_mm) < 0.5 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(MixedRiseFit, RecoversTheEdgeTheRatioAndTheSidesOfABrightOrDarkTop) {
  const double sigma = 0.55;
  for (const double rho : {0.4, 1.0, 1.9, 3.0}) {
    for (const double phase : {0.0, 0.07, 0.14}) {
      const Readings r = rise(10.0, rho, sigma, 0.21, phase, 0.0);
      // Started where the reading is half the step, as place_rises does, with the top 0.15 mm
      // low (the map's median next to an edge takes in some of the climb).
      const auto fit = fit_mixed_rise(r.u_mm, r.height_mm,
                                      {half_way_mm(10.0, rho, sigma), 0.0, kStepMm - 0.15, 0.54});
      ASSERT_TRUE(fit) << "rho " << rho << " phase " << phase;
      EXPECT_NEAR(fit->edge_mm, 10.0, 1e-3) << "rho " << rho << " phase " << phase;
      EXPECT_NEAR(fit->reflectance_ratio, rho, 1e-3 * rho);
      EXPECT_NEAR(fit->sigma_mm, sigma, 1e-3);
      EXPECT_NEAR(fit->top_mm, kStepMm, 1e-3);
      EXPECT_NEAR(fit->floor_mm, 0.0, 1e-3);
    }
  }
  // The bias it removes: red ABS on a grey table (rho 1.9) reads half the step 0.22 mm early.
  EXPECT_NEAR(half_way_mm(10.0, 1.9, sigma), 10.0 - sigma * 0.3993, 1e-3);  // Phi^-1(1 / 2.9)
}

TEST(MixedRiseFit, WithTheSensorsNoiseTheEdgeIsWithinALineOfTheCamera) {
  // Lines are 0.063 mm apart at normal speed.
  for (const double rho : {0.5, 1.9}) {
    for (const double phase : {0.0, 0.1}) {
      const Readings r = rise(10.0, rho, 0.55, 0.21, phase, 0.05);
      const auto fit =
          fit_mixed_rise(r.u_mm, r.height_mm, {half_way_mm(10.0, rho, 0.55), 0.0, kStepMm, 0.54});
      ASSERT_TRUE(fit) << "rho " << rho << " phase " << phase;
      EXPECT_NEAR(fit->edge_mm, 10.0, 0.063) << "rho " << rho << " phase " << phase;
    }
  }
}

TEST(MixedRiseFit, TheEdgesStandardErrorIsTheScatterOfItsFitsUnderNoise) {
  // 400 climbs with independent Gaussian noise of 0.05 mm: the edges' spread is what the fit
  // states for each, within the sampling error of a spread from 400 (some 4 %, 15 % allowed).
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.05);
  const double rho = 1.6, sigma = 0.55;
  double sum = 0, sum_sq = 0, stated = 0;
  int n = 0;
  for (int k = 0; k < 400; ++k) {
    Readings r = rise(10.0, rho, sigma, 0.084, 0.001 * k, 0.0);
    for (double& h : r.height_mm) h += noise(rng);
    const auto fit =
        fit_mixed_rise(r.u_mm, r.height_mm, {half_way_mm(10.0, rho, sigma), 0.0, kStepMm, sigma});
    if (!fit) continue;
    sum += fit->edge_mm;
    sum_sq += fit->edge_mm * fit->edge_mm;
    stated += fit->edge_stderr_mm;
    ++n;
  }
  ASSERT_GE(n, 390);
  const double mean = sum / n;
  const double spread = std::sqrt((sum_sq - n * mean * mean) / (n - 1));
  EXPECT_NEAR(stated / n, spread, 0.15 * spread);
  EXPECT_NEAR(mean, 10.0, 3 * spread / std::sqrt(n));  // unbiased
  // A floor above the scatter raises the stated error in proportion.
  const Readings clean = rise(10.0, rho, sigma, 0.084, 0.0, 0.0);
  const auto floored = fit_mixed_rise(clean.u_mm, clean.height_mm,
                                      {half_way_mm(10.0, rho, sigma), 0.0, kStepMm, sigma, 0.05});
  ASSERT_TRUE(floored);
  EXPECT_NEAR(floored->edge_stderr_mm, stated / n, 0.15 * stated / n);
}

TEST(MixedRiseFit, SparseReadingsAClimbTheSpotCannotMakeOrNoTopGiveNoAnswer) {
  // High speed: readings 0.62 mm apart leave three or four part-way up; twice as many (ground
  // read again after a pause) are still fewer than eight: each is averaged over 0.62 mm.
  for (const double spacing : {0.62, 0.31}) {
    const Readings sparse = rise(10.0, 1.9, 0.55, spacing, 0.0, 0.0);
    EXPECT_FALSE(fit_mixed_rise(sparse.u_mm, sparse.height_mm, {9.8, 0.0, kStepMm, 0.54}))
        << spacing;
  }
  // A climb three times as wide as the spot can make is not one edge seen through it.
  const Readings wide = rise(10.0, 1.0, 1.65, 0.21, 0.0, 0.0);
  EXPECT_FALSE(fit_mixed_rise(wide.u_mm, wide.height_mm, {10.0, 0.0, kStepMm, 0.54}));
  // The map's far end: the readings stop part-way up, no top to fit.
  const Readings unfinished = rise(10.0, 1.0, 0.55, 0.21, 0.0, 0.0, 10.6);
  EXPECT_FALSE(fit_mixed_rise(unfinished.u_mm, unfinished.height_mm, {10.0, 0.0, 7.0, 0.54}));
}

}  // namespace
}  // namespace lf

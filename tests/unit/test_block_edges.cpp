// Block edges in laser sweeps: a shadowed end at its half step, a lit end where its wall's ramp
// meets the top, to a fraction of the sample spacing, with and without noise; the sensor's delay
// from an edge crossed both ways.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "lf/core/block_edges.h"
#include "lf/core/calibration_error.h"
#include "synthetic_sweep.h"

namespace lf {
namespace {

// The block's top from counts 970000 (lit end) to 1000000 (shadowed end): 47.5 mm at 631/mm.
constexpr double kLit = 970000, kShadowed = 1000000;
constexpr double kTop = 157.6, kTable = 170.0;
constexpr double kRamp = 2000;  // the wall: 12 mm * tan(15 deg) = 3.2 mm at 631 counts/mm

test::SweepSpec forward_spec() {
  test::SweepSpec s;
  s.reading_mm = test::block_profile(kLit, kShadowed, kTop, kTable, kRamp);
  s.start_counts = 1005000.3;  // not on the sample grid of either edge
  s.speed_counts_per_s = -2000;
  s.duration_s = 21.0;
  return s;
}

TEST(BlockEdges, ShadowedAndLitEndsOfANoiseFreeSweep) {
  test::SweepSpec s = forward_spec();
  s.blur_counts = 800;  // a spot ~1.3 mm wide: blurs both ends symmetrically
  const auto edges = locate_edges(test::make_sweep(s), 5.0);
  ASSERT_EQ(edges.size(), 2u);
  // First met: the shadowed end (the sweep runs towards lower counts onto the top).
  EXPECT_EQ(edges[0].kind, EdgeKind::kShadowed);
  EXPECT_EQ(edges[1].kind, EdgeKind::kLit);
  EXPECT_DOUBLE_EQ(edges[0].direction, -1.0);
  // Samples are 40 counts apart; the edges land within a count.
  EXPECT_NEAR(edges[0].x_counts.value, kShadowed, 1.0);
  EXPECT_NEAR(edges[1].x_counts.value, kLit, 1.0);
  EXPECT_NEAR(edges[0].near_mm, kTop, 1e-9);
  EXPECT_NEAR(edges[0].far_mm, kTable, 1e-9);
  // The wall's ramp: (170 - 157.6) mm over 2000 counts, falling towards lower counts.
  EXPECT_NEAR(edges[1].ramp_mm_per_count, -12.4 / 2000, 1e-6);
}

// The shadowed end of a top that returns rho times the table's light: a Gaussian spot of sigma
// (counts) with a share a on the top reads the top's fraction rho a / (rho a + 1 - a) of the
// step (the centroid of the light returned).
std::function<double(double)> bright_top_profile(double rho, double sigma_counts) {
  return [=](double x) {
    if (x < kLit) return kTable;  // the lit end stays far from this end's readings
    const double a = 0.5 * std::erfc((x - kShadowed) / (sigma_counts * std::sqrt(2.0)));
    const double f = rho * a / (rho * a + 1.0 - a);
    return kTable + f * (kTop - kTable);
  };
}

TEST(BlockEdges, AShadowedEndOfABrighterTopIsPlacedByItsReflectance) {
  const double rho = 1.6, sigma = 350;  // wood on the grey table; the spot at 631 counts/mm
  test::SweepSpec s = forward_spec();
  s.reading_mm = bright_top_profile(rho, sigma);
  s.duration_s = 6.0;  // the shadowed end only
  const Sweep sweep = test::make_sweep(s);
  const auto half_way = locate_edges(sweep, 5.0);
  const auto fitted = locate_edges(sweep, 5.0, ShadowedEdge::kReflectanceFitted);
  ASSERT_EQ(half_way.size(), 1u);
  ASSERT_EQ(fitted.size(), 1u);
  ASSERT_EQ(fitted[0].kind, EdgeKind::kShadowed);
  // Half the step is read where a = 1 / (1 + rho): Phi^-1(1 / 2.6) = -0.2934 sigma on the top's
  // side of the edge, i.e. 103 counts past it towards the table (the line half-way finds it
  // with, through 20-80 % of a curved climb, a few counts off).
  EXPECT_NEAR(half_way[0].x_counts.value, kShadowed + 0.2934 * sigma, 5.0);
  EXPECT_FALSE(half_way[0].reflectance_fitted);
  EXPECT_TRUE(fitted[0].reflectance_fitted);
  EXPECT_NEAR(fitted[0].x_counts.value, kShadowed, 1.0);
  EXPECT_NEAR(fitted[0].reflectance_ratio, rho, 0.01);
  EXPECT_DOUBLE_EQ(fitted[0].half_way_counts.value, half_way[0].x_counts.value);
  // With the sensor's noise and quantum: within the stated uncertainty, wider than half-way's.
  for (unsigned seed = 1; seed <= 5; ++seed) {
    s.noise_mm = 0.03;
    s.quantum_mm = 0.0498;
    s.seed = seed;
    const auto e = locate_edges(test::make_sweep(s), 5.0, ShadowedEdge::kReflectanceFitted);
    ASSERT_EQ(e.size(), 1u);
    ASSERT_TRUE(e[0].reflectance_fitted) << "seed " << seed;
    EXPECT_NEAR(e[0].x_counts.value, kShadowed, 3 * e[0].x_counts.uncertainty) << seed;
    EXPECT_GT(e[0].x_counts.uncertainty, e[0].half_way_counts.uncertainty);
  }
}

TEST(BlockEdges, AnEndThatIsNotAGaussianClimbStaysHalfWay) {
  // The box-blurred step of the other tests: a straight ramp, which the fit rejects.
  test::SweepSpec s = forward_spec();
  s.blur_counts = 800;
  const auto edges = locate_edges(test::make_sweep(s), 5.0, ShadowedEdge::kReflectanceFitted);
  ASSERT_EQ(edges.size(), 2u);
  EXPECT_FALSE(edges[0].reflectance_fitted);
  EXPECT_NEAR(edges[0].x_counts.value, kShadowed, 1.0);
}

TEST(BlockEdges, TheOtherDirectionFindsTheSameEnds) {
  test::SweepSpec s = forward_spec();
  s.start_counts = 965000.7;
  s.speed_counts_per_s = +2000;
  s.blur_counts = 800;
  const auto edges = locate_edges(test::make_sweep(s), 5.0);
  ASSERT_EQ(edges.size(), 2u);
  EXPECT_EQ(edges[0].kind, EdgeKind::kLit);
  EXPECT_EQ(edges[1].kind, EdgeKind::kShadowed);
  EXPECT_NEAR(edges[0].x_counts.value, kLit, 1.0);
  EXPECT_NEAR(edges[1].x_counts.value, kShadowed, 1.0);
}

TEST(BlockEdges, NoiseAndQuantisationStayWithinTheUncertainty) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    test::SweepSpec s = forward_spec();
    s.blur_counts = 800;
    s.noise_mm = 0.03;
    s.quantum_mm = 0.0498;
    s.seed = seed;
    const auto edges = locate_edges(test::make_sweep(s), 5.0);
    ASSERT_EQ(edges.size(), 2u);
    for (const auto& e : edges) {
      const double truth = e.kind == EdgeKind::kShadowed ? kShadowed : kLit;
      EXPECT_GT(e.x_counts.uncertainty, 0.0);
      EXPECT_LT(e.x_counts.uncertainty, 20.0);
      // 0.03 mm of noise on a 12.4 mm step is ~0.1 % of a 800-count blur: a few counts.
      EXPECT_NEAR(e.x_counts.value, truth, 4 * e.x_counts.uncertainty + 2.0) << "seed " << seed;
    }
  }
}

TEST(BlockEdges, ADelayedReadingShiftsTheCrossingByDelayTimesSpeed) {
  test::SweepSpec s = forward_spec();
  s.blur_counts = 800;
  s.delay_s = 0.05;  // 0.05 s * 2000 counts/s = 100 counts later, i.e. lower
  const auto edges = locate_edges(test::make_sweep(s), 5.0);
  ASSERT_EQ(edges.size(), 2u);
  EXPECT_NEAR(edges[0].x_counts.value, kShadowed - 100, 1.0);
  EXPECT_NEAR(edges[1].x_counts.value, kLit - 100, 1.0);
  EXPECT_NEAR(sweep_speed_counts_per_s(test::make_sweep(s), 5.0), -2000, 1e-6);
}

TEST(BlockEdges, BothWaysGiveTheEdgeAndTheDelay) {
  // Crossings at edge + u * delay: 1000 + 3000 * 0.05 = 1150 and 1000 - 1000 * 0.05 = 950.
  EdgeCrossing a, b;
  a.x_counts = {1150.0, 3.0};
  b.x_counts = {950.0, 4.0};
  const DelayFreeEdge e = delay_free_edge(a, 3000.0, b, -1000.0);
  EXPECT_NEAR(e.x_counts.value, 1000.0, 1e-9);
  EXPECT_NEAR(e.delay_s.value, 0.05, 1e-12);
  // Weights 1/4 and 3/4 (the slower crossing moved less, so it counts more).
  EXPECT_NEAR(e.x_counts.uncertainty, std::hypot(0.25 * 3.0, 0.75 * 4.0), 1e-9);
  EXPECT_THROW(delay_free_edge(a, 3000.0, b, 1000.0), CalibrationError);
}

TEST(BlockEdges, AHiddenWallIsPlacedBetweenOnsetAndFailure) {
  // The reading leaves the top at 990100 (rising 12.4 mm per 2000 counts), and fails from
  // 989700 on: the onset at 2.5 % of the step is 50 counts past 990100, the failure half-way
  // between the last good (989720) and first bad (989700) readings.
  Sweep sweep;
  for (int i = 0; i <= 800; ++i) {
    TaggedReading r;
    r.x_counts = 1000000.0 - 20.0 * i;
    r.t_s = 0.01 * i;
    const double x = r.x_counts;
    if (x > 995000) {
      r.distance_mm = kTable;  // before the block
    } else if (x >= 990100) {
      r.distance_mm = kTop;
    } else if (x >= 989720) {
      r.distance_mm = kTop + 12.4 * (990100 - x) / 2000;
    } else if (x >= 989000) {
      r.valid = false;
      r.distance_mm = 0.0;
      sweep.push_back(r);
      continue;
    } else {
      r.distance_mm = kTable;
    }
    r.valid = true;
    sweep.push_back(r);
  }
  const auto edges = locate_edges(sweep, 5.0);
  ASSERT_EQ(edges.size(), 2u);
  const EdgeCrossing& lit = edges[1];
  EXPECT_EQ(lit.kind, EdgeKind::kLit);
  EXPECT_TRUE(lit.wall_hidden);
  EXPECT_NEAR(lit.onset_counts, 990100 - 0.025 * 2000, 1e-6);
  EXPECT_NEAR(lit.gap_counts, 989710, 1e-6);
  EXPECT_NEAR(lit.x_counts.value, 0.5 * (990050 + 989710), 1e-6);
}

TEST(BlockEdges, NoStepIsAnError) {
  test::SweepSpec s = forward_spec();
  s.reading_mm = [](double) { return 170.0; };
  s.noise_mm = 0.05;
  EXPECT_THROW(locate_edges(test::make_sweep(s), 5.0), CalibrationError);
}

}  // namespace
}  // namespace lf

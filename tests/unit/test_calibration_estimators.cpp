// The calibration estimators on synthetic sweeps with a known answer: X counts/mm from a block
// swept both ways, the laser-to-FOV distance and the sensor's delay from an edge crossed both
// ways, the tilt from an edge swept at two heights; exact without noise, close with it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "lf/core/calibration_error.h"
#include "lf/core/laser_offset_calibration.h"
#include "lf/core/tilt_calibration.h"
#include "lf/core/x_counts_calibration.h"
#include "synthetic_sweep.h"

namespace lf {
namespace {

constexpr double kTop = 157.6, kTable = 170.0;

// Both passes over a 50 mm block at 700 counts/mm, the sensor 0.05 s late.
struct BlockPasses {
  Sweep forward, backward;
};
BlockPasses block_passes(double counts_per_mm, double delay_s, double noise_mm, unsigned seed) {
  const double shadowed = 1000000, lit = shadowed - 50 * counts_per_mm;
  test::SweepSpec s;
  s.reading_mm = test::block_profile(lit, shadowed, kTop, kTable, 3.2 * counts_per_mm);
  s.blur_counts = 1.4 * counts_per_mm;
  s.delay_s = delay_s;
  s.noise_mm = noise_mm;
  s.quantum_mm = noise_mm > 0 ? 0.0498 : 0.0;
  s.seed = seed;
  s.speed_counts_per_s = -2600;
  s.start_counts = shadowed + 10 * counts_per_mm + 0.37;
  s.duration_s = (70 * counts_per_mm) / 2600;
  BlockPasses p;
  p.forward = test::make_sweep(s);
  s.speed_counts_per_s = +2600;
  s.start_counts = lit - 10 * counts_per_mm - 0.61;
  s.t0_s = 100.0;
  s.seed = seed + 100;
  p.backward = test::make_sweep(s);
  return p;
}

TEST(XCountsEstimate, BlockSweptBothWaysGivesCountsPerMmAndDelay) {
  const BlockPasses p = block_passes(700.0, 0.05, 0.0, 1);
  const XCountsEstimate e = estimate_x_counts_per_mm(p.forward, p.backward, 50.0);
  EXPECT_NEAR(e.counts_per_mm.value, 700.0, 0.02);
  EXPECT_NEAR(e.shadowed_counts.value, 1000000, 1.0);
  EXPECT_NEAR(e.lit_counts.value, 1000000 - 35000, 1.0);
  EXPECT_NEAR(e.delay_s.value, 0.05, 0.001);
  EXPECT_FALSE(e.lit_wall_hidden);
}

TEST(XCountsEstimate, NoisySweepsStayWithinATenthOfAPercent) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const BlockPasses p = block_passes(631.0, 0.056, 0.03, seed);
    const XCountsEstimate e = estimate_x_counts_per_mm(p.forward, p.backward, 50.0);
    EXPECT_NEAR(e.counts_per_mm.value, 631.0, 0.631) << "seed " << seed;
    EXPECT_GT(e.counts_per_mm.uncertainty, 0.0);
  }
}

TEST(XCountsEstimate, ASweepMissingAnEndIsAnError) {
  BlockPasses p = block_passes(631.0, 0.0, 0.0, 1);
  p.forward.resize(p.forward.size() / 2);  // stops on the block's top
  EXPECT_THROW(estimate_x_counts_per_mm(p.forward, p.backward, 50.0), CalibrationError);
  EXPECT_THROW(estimate_x_counts_per_mm(p.forward, p.backward, 0.0), CalibrationError);
}

// The laser-to-FOV set-up: the block's shadowed end on the camera line (start 1000000), the
// spot 18 mm ahead on its top at 650 counts/mm; the back pass moves the spot towards the edge.
struct EdgePasses {
  Sweep back, forth;
  double edge_counts;
};
EdgePasses edge_passes(double offset_mm, double counts_per_mm, double delay_s, double noise_mm) {
  const double start = 1000000;
  // Moving the camera back (higher counts) by offset_mm brings the spot onto the edge.
  const double edge = start + offset_mm * counts_per_mm;
  test::SweepSpec s;
  // The top lies at lower counts than the edge (it is the block's shadowed end).
  s.reading_mm = test::block_profile(edge - 100 * counts_per_mm, edge, kTop, kTable + 12, 0);
  s.blur_counts = 1.4 * counts_per_mm;
  s.delay_s = delay_s;
  s.noise_mm = noise_mm;
  s.speed_counts_per_s = 1774;
  s.start_counts = start;
  s.duration_s = (offset_mm + 10) * counts_per_mm / 1774;
  EdgePasses p;
  p.edge_counts = edge;
  p.back = test::make_sweep(s);
  s.start_counts = start + (offset_mm + 10) * counts_per_mm;
  s.speed_counts_per_s = -1774;
  s.t0_s = 50;
  s.seed = 7;
  p.forth = test::make_sweep(s);
  return p;
}

TEST(LaserOffsetEstimate, EdgeCrossedBothWaysGivesOffsetAndDelay) {
  const EdgePasses p = edge_passes(18.0, 650.0, 0.056, 0.0);
  const LaserOffsetEstimate e = estimate_laser_offset(p.back, p.forth, 1000000, 650.0);
  EXPECT_NEAR(e.offset_mm.value, 18.0, 0.002);
  EXPECT_NEAR(e.residual_delay_s.value, 0.056, 0.001);
  EXPECT_NEAR(e.edge_counts, p.edge_counts, 1.0);
  EXPECT_EQ(e.back.kind, EdgeKind::kShadowed);
}

TEST(LaserOffsetEstimate, NoiseStaysWithinAHundredthOfAMm) {
  const EdgePasses p = edge_passes(13.65, 631.0, 0.056, 0.03);
  const LaserOffsetEstimate e = estimate_laser_offset(p.back, p.forth, 1000000, 631.0, 0.5);
  EXPECT_NEAR(e.offset_mm.value, 13.65, 0.01);
  // The X counts/mm's own 0.5 counts/mm is 0.08 % of 13.65 mm: 0.011 mm at least.
  EXPECT_GT(e.offset_mm.uncertainty, 13.65 * 0.5 / 631.0);
}

TEST(LaserOffsetEstimate, OnePassSeeingNoEdgeIsAnError) {
  const EdgePasses p = edge_passes(13.65, 631.0, 0.0, 0.0);
  Sweep flat = p.back;
  for (auto& r : flat) r.distance_mm = kTop;
  EXPECT_THROW(estimate_laser_offset(flat, p.forth, 1000000, 631.0), CalibrationError);
}

// The block's shadowed end swept at two heights: raising the camera by dz lengthens the top's
// reading by dz / cos(tilt) and moves the crossing to lower counts by dz * tan(tilt) * counts/mm.
TEST(TiltEstimate, EdgeShiftOverReadingChangeIsSinTilt) {
  const double tilt = 12.0 * std::numbers::pi / 180, cpm = 631.0, z_cpm = 1561.0;
  const std::int64_t raise = 20000;
  const double dz_mm = raise / z_cpm;
  auto pass = [&](double top_mm, double edge_counts, unsigned seed, double noise) {
    test::SweepSpec s;
    s.reading_mm =
        test::block_profile(edge_counts - 60 * cpm, edge_counts, top_mm, top_mm + 12.3, 2000);
    s.blur_counts = 1.4 * cpm;
    s.delay_s = 0.05;  // the same in both passes: it cancels
    s.noise_mm = noise;
    s.seed = seed;
    s.start_counts = 1010000;
    s.speed_counts_per_s = -2600;
    s.duration_s = 12;
    return test::make_sweep(s);
  };
  const double low_edge = 1004000;
  const double high_edge = low_edge - dz_mm * std::tan(tilt) * cpm;
  const double high_top = kTop + dz_mm / std::cos(tilt);
  const TiltEstimate e =
      estimate_tilt(pass(kTop, low_edge, 1, 0.0), pass(high_top, high_edge, 2, 0.0), raise, cpm);
  EXPECT_NEAR(e.tilt_deg.value, 12.0, 0.01);
  EXPECT_NEAR(e.z_counts_per_mm.value, z_cpm, 0.5);
  EXPECT_NEAR(e.reading_change_mm, dz_mm / std::cos(tilt), 1e-6);
  // Noisy: the tilt within a tenth of a degree.
  const TiltEstimate n =
      estimate_tilt(pass(kTop, low_edge, 3, 0.03), pass(high_top, high_edge, 4, 0.03), raise, cpm);
  EXPECT_NEAR(n.tilt_deg.value, 12.0, 0.1);
  EXPECT_GT(n.tilt_deg.uncertainty, 0.0);
  // A beam leaning the other way (or swapped passes) cannot be this rig.
  EXPECT_THROW(
      estimate_tilt(pass(high_top, high_edge, 1, 0.0), pass(kTop, low_edge, 2, 0.0), raise, cpm),
      CalibrationError);
}

}  // namespace
}  // namespace lf

// Z steps/mm estimators: the thesis's (defects included) against the printed log values, and the
// least-squares fit against exact lines.
#include <gtest/gtest.h>

#include <cmath>

#include "csv_table.h"
#include "lf/core/steps_per_mm.h"

namespace lf {
namespace {

std::vector<DistancePositionPair> read_calibration(const std::string& run) {
  const auto t = test::read_csv(std::string(LF_SOURCE_DIR) + "/data/thesis-logs/" + run +
                                "_calibration.csv");
  std::vector<DistancePositionPair> pairs;
  for (const auto& row : t.rows) {
    // The program held the exact conversion of the sensor's raw count (7.8.3), not the 6-digit
    // print: rebuild it from the raw count.
    const double raw = std::stod(row.at("raw_count"));
    pairs.push_back({(raw * (1.02 / 4096) - 0.01) * 200 + 60, std::stoll(row.at("zstage_steps"))});
  }
  return pairs;
}

TEST(ThesisCompatStepsPerMm, ByHand) {
  // ratios 800/0.5 = 1600 and 810/0.5 = 1620: mean 1610.
  ThesisCompatCalibrationList list;
  EXPECT_TRUE(list.add(174.0, 1000000));
  EXPECT_TRUE(list.add(173.5, 1000800));
  EXPECT_FALSE(list.add(173.5, 1001000));  // not below the last stored: dropped
  EXPECT_FALSE(list.add(0.0, 1001200));    // the thesis's invalid value
  EXPECT_TRUE(list.add(173.0, 1001610));
  EXPECT_EQ(list.steps_per_mm(), 1610);
  EXPECT_EQ(ThesisCompatCalibrationList().steps_per_mm(), -1);
}

TEST(ThesisCompatStepsPerMm, ReproducesThePrintedValuesOfTheLogs) {
  // data/thesis-logs/README.md: arm normal prints 1729 and stone normal 1632, both reproduced
  // from their own rows; every logged row was stored (they decrease strictly).
  for (const auto& [run, printed] : {std::pair{"arm_normal", 1729}, std::pair{"stone_normal", 1632}}) {
    ThesisCompatCalibrationList list;
    for (const auto& p : read_calibration(run)) list.add(p.distance_mm, p.z_counts);
    EXPECT_EQ(list.steps_per_mm(), printed) << run;
  }
}

TEST(FlatCountsPerLaserMm, TheCalibratedCountsThroughTheTiltedBeamElseTheThesisTable) {
  // One mm of height is 1 / cos(15 deg) = 1.03528 mm of reading: 1561 / 1.03528 = 1507.8.
  EXPECT_NEAR(flat_counts_per_laser_mm(1561.0, 15.0), 1507.8, 0.05);
  EXPECT_DOUBLE_EQ(flat_counts_per_laser_mm(1561.0, 0.0), 1561.0);
  EXPECT_DOUBLE_EQ(flat_counts_per_laser_mm(0.0, 15.0), 1555.0);  // thesis table 7, flat table
}

TEST(FitCountsPerMm, ExactLine) {
  std::vector<DistancePositionPair> pairs;
  for (int i = 0; i < 20; ++i) {
    const double d = 174.0 - 0.25 * i;
    pairs.push_back({d, 1000000 + std::llround(1555.0 * (174.0 - d))});
  }
  const auto fit = fit_counts_per_mm(pairs);
  ASSERT_TRUE(fit);
  EXPECT_NEAR(fit->slope, -1555.0, 0.05);
  EXPECT_LT(fit->slope_stderr, 0.1);
  EXPECT_EQ(fit->n, 20u);
}

TEST(FitCountsPerMm, StandardErrorByHand) {
  // x = -2..2 with residuals (+1, -2, 0, +2, -1): they sum to 0 and are orthogonal to x, so the
  // fit is exactly 1000 counts/mm; SSR = 10, Sxx = 10, n = 5:
  // stderr = sqrt(SSR / (n - 2) / Sxx) = sqrt(1/3) and the residual RMS = sqrt(10 / 5).
  const int residual[] = {1, -2, 0, 2, -1};
  std::vector<DistancePositionPair> pairs;
  for (int i = 0; i < 5; ++i) {
    const int x = i - 2;
    pairs.push_back({static_cast<double>(x), 1000000 + 1000 * x + residual[i]});
  }
  const auto fit = fit_counts_per_mm(pairs);
  ASSERT_TRUE(fit);
  EXPECT_NEAR(fit->slope, 1000.0, 1e-9);
  EXPECT_NEAR(fit->slope_stderr, std::sqrt(1.0 / 3.0), 1e-9);
  EXPECT_NEAR(fit->residual_rms, std::sqrt(2.0), 1e-9);
}

TEST(FitCountsPerMm, NeedsThreePairsAndSpread) {
  EXPECT_FALSE(fit_counts_per_mm({{1.0, 1}, {2.0, 2}}));
  EXPECT_FALSE(fit_counts_per_mm({{1.0, 1}, {1.0, 2}, {1.0, 3}}));
}

}  // namespace
}  // namespace lf

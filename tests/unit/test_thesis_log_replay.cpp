// The Z steps/mm estimators on the thesis's logged pre-runs (data/thesis-logs), against the
// values the thesis program printed and the figures in the transcription's README.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "csv_table.h"
#include "lf/core/steps_per_mm.h"
#include "lf/core/thesis_log_replay.h"

namespace lf {
namespace {

const std::string kLogs = std::string(LF_SOURCE_DIR) + "/data/thesis-logs/";

std::vector<DistancePositionPair> calibration_pairs(const std::string& run,
                                                    double position_scale = 1.0) {
  std::vector<DistancePositionPair> pairs;
  for (const auto& row : test::read_csv(kLogs + run + "_calibration.csv").rows) {
    const auto z = static_cast<double>(std::stoll(row.at("zstage_steps")));
    pairs.push_back({thesis_sensor_distance_mm(std::stoi(row.at("raw_count"))),
                     std::llround(z * position_scale)});
  }
  return pairs;
}

int compat_steps_per_mm(const std::vector<DistancePositionPair>& pairs,
                        std::size_t* stored = nullptr) {
  ThesisCompatCalibrationList list;
  std::size_t n = 0;
  for (const auto& p : pairs) n += list.add(p.distance_mm, p.z_counts);
  if (stored) *stored = n;
  return list.steps_per_mm();
}

TEST(ThesisSensor, RawCountsPrintAsTheLoggedDistances) {
  // README constraint 1: every logged D is the 6-significant-digit print of its raw count.
  int rows = 0;
  for (const char* run :
       {"arm_normal", "arm_high", "lego_normal", "lego_high", "stone_normal", "stone_high"}) {
    for (const auto& row : test::read_csv(kLogs + run + "_calibration.csv").rows) {
      char printed[32];
      std::snprintf(printed, sizeof printed, "%g",
                    thesis_sensor_distance_mm(std::stoi(row.at("raw_count"))));
      EXPECT_EQ(std::stod(printed), std::stod(row.at("displacement_mm")))
          << run << " " << row.at("index");
      ++rows;
    }
  }
  EXPECT_EQ(rows, 130);
  // By hand: 2331 * 1.02 / 4096 = 0.580474..., (0.580474 - 0.01) * 200 + 60 = 174.0947 mm.
  EXPECT_NEAR(thesis_sensor_distance_mm(2331), 174.094726, 1e-6);
}

TEST(ThesisCompatSteps, ReproducesThePrintedValueOfTheNormalSpeedArmAndStone) {
  EXPECT_EQ(compat_steps_per_mm(calibration_pairs("arm_normal")), 1729);
  EXPECT_EQ(compat_steps_per_mm(calibration_pairs("stone_normal")), 1632);
}

TEST(ThesisCompatSteps, OwnRowsOfTheOtherRunsGiveTheReadmeValues) {
  // README summary, recomputed_zsteps_per_mm: none of these is the value the log printed.
  EXPECT_EQ(compat_steps_per_mm(calibration_pairs("arm_high")), 1742);
  EXPECT_EQ(compat_steps_per_mm(calibration_pairs("lego_normal")), 1564);
  EXPECT_EQ(compat_steps_per_mm(calibration_pairs("lego_high")), 1559);
  EXPECT_EQ(compat_steps_per_mm(calibration_pairs("stone_high")), 1636);
}

TEST(ThesisCompatSteps, TheNeverClearedListReusesTheNormalSpeedValue) {
  // One list for the session (defect 9): the normal run's rows, then the high run's.
  struct Case {
    const char* object;
    int expected;
    std::size_t stored_high_rows;
  };
  // README: arm and stone print the normal value again; lego would give 1558, not its 1539.
  for (const Case c : {Case{"arm", 1729, 0}, Case{"stone", 1632, 0}, Case{"lego", 1558, 1}}) {
    ThesisCompatCalibrationList session;
    for (const auto& p : calibration_pairs(std::string(c.object) + "_normal")) {
      session.add(p.distance_mm, p.z_counts);
    }
    std::size_t stored = 0;
    for (const auto& p : calibration_pairs(std::string(c.object) + "_high")) {
      stored += session.add(p.distance_mm, p.z_counts);
    }
    EXPECT_EQ(stored, c.stored_high_rows) << c.object;
    EXPECT_EQ(session.steps_per_mm(), c.expected) << c.object;
  }
}

TEST(ThesisCompatSteps, ComputesFromThePositionsItIsGiven) {
  // Positions 1.1 times larger: every |dP| is 1.1 times larger (to the rounding of the scaled
  // positions), so the mean of the ratios is 1.1 x 1729.29 = 1902.2 (README's exact value).
  const int scaled = compat_steps_per_mm(calibration_pairs("arm_normal", 1.1));
  EXPECT_GE(scaled, 1901);
  EXPECT_LE(scaled, 1903);
  const auto fit = fit_counts_per_mm(calibration_pairs("arm_normal"));
  const auto fit_scaled = fit_counts_per_mm(calibration_pairs("arm_normal", 1.1));
  ASSERT_TRUE(fit && fit_scaled);
  EXPECT_NEAR(fit_scaled->slope / fit->slope, 1.1, 1e-4);
}

TEST(WholeSteps, ThePrintedAdjustmentsAreWholeStepsAtThePrintedValue) {
  // README: A * printed Z is a whole number of steps for every event of every run.
  const std::pair<const char*, int> runs[] = {{"arm_normal", 1729},   {"arm_high", 1729},
                                              {"lego_normal", 1555},  {"lego_high", 1539},
                                              {"stone_normal", 1632}, {"stone_high", 1632}};
  for (const auto& [run, printed] : runs) {
    std::vector<double> a;
    for (const auto& row : test::read_csv(kLogs + run + "_refocus.csv").rows) {
      if (row.at("flag").empty()) a.push_back(std::stod(row.at("adjust_mm")));
    }
    EXPECT_EQ(whole_step_steps_per_mm(a, 100, 10000), printed) << run;
  }
  // By hand: 1.39445 mm is 2411.0 steps at 1729 and 2411.0/1729*1730 = 2412.4 at 1730.
  EXPECT_EQ(whole_step_steps_per_mm({1.39445}, 1729, 1730), 1729);
  EXPECT_EQ(whole_step_steps_per_mm({1.39445}, 1730, 1740), std::nullopt);
  EXPECT_EQ(adjustment_steps(-1.39445, 1729), 2411);
}

TEST(RefocusSpacing, ByHand) {
  // Gaps 4, 4.2, 8.2, 4.1: median 4.15, so 8.2 (>= 6.225) is a skipped event; the single
  // intervals 4, 4.2, 4.1 have median 4.1.
  const auto s = refocus_spacing({0.0, 4.0, 8.2, 16.4, 20.5});
  ASSERT_TRUE(s);
  EXPECT_NEAR(s->median_mm, 4.1, 1e-12);
  EXPECT_NEAR(s->min_mm, 4.0, 1e-12);
  EXPECT_NEAR(s->max_mm, 4.2, 1e-12);
  EXPECT_EQ(s->intervals, 3);
  EXPECT_EQ(s->skipped, 1);
  // An unknown position drops both of its gaps.
  const auto u = refocus_spacing({0.0, std::nullopt, 8.0, 12.0});
  ASSERT_TRUE(u);
  EXPECT_EQ(u->intervals, 1);
  EXPECT_NEAR(u->median_mm, 4.0, 1e-12);
  EXPECT_FALSE(refocus_spacing({1.0}));
}

TEST(RefocusSpacing, NormalSpeedLogsRefocusEvery4To425Mm) {
  // README constraint 4: 4.0-4.25 mm at normal speed, from the clean rows.
  for (const char* run : {"arm_normal", "lego_normal", "stone_normal"}) {
    std::vector<std::optional<double>> x;
    for (const auto& row : test::read_csv(kLogs + run + "_refocus.csv").rows) {
      if (row.at("flag").rfind("unrecoverable", 0) == 0 || row.at("x_mm").empty()) {
        x.push_back(std::nullopt);
      } else {
        x.push_back(std::stod(row.at("x_mm")));
      }
    }
    const auto s = refocus_spacing(x);
    ASSERT_TRUE(s) << run;
    EXPECT_GE(s->min_mm, 4.0) << run;
    EXPECT_LE(s->max_mm, 4.25) << run;
  }
}

}  // namespace
}  // namespace lf

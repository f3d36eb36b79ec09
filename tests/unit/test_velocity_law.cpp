// The velocity law against the thesis's logged refocus rows (appendix 7.5, transcribed in
// data/thesis-logs) and against hand computations.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "csv_table.h"
#include "lf/core/velocity_law.h"

namespace lf {
namespace {

// The law in force during the logged runs and the tick-quantised pre-run X speeds:
// 8203 counts over 62 and 21 ticks of 100 ms (docs/thesis-method.md defect 8).
const VelocityLaw kLaw{-22.1491, 0.112218};
constexpr double kXspsNormal = 8203.0 * 1000 / 6200;
constexpr double kXspsHigh = 8203.0 * 1000 / 2100;

TEST(ThesisCompatSpeed, ArmNormalFirstRowByHand) {
  // 1.39445 mm at 1729 steps/mm is 2411 steps. t_adj = 3*631/1323.06 = 1.43077 s;
  // (-22.1491 + 0.112218*2411)/1.43077 = 173.6 -> 173; 173*0.75 = 129.75 -> 129.
  const auto steps = std::llround(1.39445 * 1729);
  EXPECT_EQ(steps, 2411);
  const auto s = thesis_compat_speed(steps, kLaw, 3, 631, kXspsNormal);
  EXPECT_EQ(s.printed, 129);
  EXPECT_EQ(s.commanded, 129);
}

TEST(ThesisCompatSpeed, ClampsToTheStageRangeButPrintsTheRawValue) {
  // Lego normal row 8: 20.7183 mm at 1555 steps/mm, printed 1883 "(actual 1000)" (thesis 5.7).
  const auto s = thesis_compat_speed(std::llround(20.7183 * 1555), kLaw, 3, 631, kXspsNormal);
  EXPECT_EQ(s.printed, 1883);
  EXPECT_EQ(s.commanded, 1000);
  // A tiny move asks for less than 50 and gets 50.
  const auto tiny = thesis_compat_speed(300, kLaw, 3, 631, kXspsNormal);
  EXPECT_LT(tiny.printed, 50);
  EXPECT_EQ(tiny.commanded, 50);
}

struct LoggedRun {
  const char* name;
  int printed_z_steps_per_mm;
  double x_counts_per_s;
};

// Every clean row of the clean runs: speed reproduced from the adjustment alone.
TEST(ThesisCompatSpeed, ReproducesEveryCleanLoggedRow) {
  const LoggedRun runs[] = {{"arm_normal", 1729, kXspsNormal},
                            {"lego_normal", 1555, kXspsNormal},
                            {"lego_high", 1539, kXspsHigh},
                            {"stone_high", 1632, kXspsHigh}};
  int checked = 0;
  for (const auto& run : runs) {
    const auto table = test::read_csv(std::string(LF_SOURCE_DIR) + "/data/thesis-logs/" +
                                      run.name + "_refocus.csv");
    for (const auto& row : table.rows) {
      if (!row.at("flag").empty()) continue;
      const double adjust_mm = std::stod(row.at("adjust_mm"));
      const long long steps = std::llround(std::abs(adjust_mm) * run.printed_z_steps_per_mm);
      const auto s = thesis_compat_speed(steps, kLaw, 3, 631, run.x_counts_per_s);
      EXPECT_EQ(s.printed, std::stoll(row.at("velocity")))
          << run.name << " row " << row.at("index") << " (" << steps << " steps)";
      ++checked;
    }
  }
  EXPECT_GE(checked, 40);
}

TEST(SpeedSettingForMove, CorrectArithmeticByHand) {
  // 1610 counts in 1 s: -22.1491 + 0.112218*1610 = 158.52 -> 159.
  EXPECT_EQ(speed_setting_for_move(1610, 1.0, kLaw, 50, 1000), 159);
  // Direction does not matter.
  EXPECT_EQ(speed_setting_for_move(-1610, 1.0, kLaw, 50, 1000), 159);
  // Limits.
  EXPECT_EQ(speed_setting_for_move(100000, 1.0, kLaw, 50, 1000), 1000);
  EXPECT_EQ(speed_setting_for_move(10, 1.0, kLaw, 50, 1000), 50);
}

}  // namespace
}  // namespace lf

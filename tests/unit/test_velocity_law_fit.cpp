// What the logged refocus speeds say about the velocity law: the X speed intervals and the (a, b)
// region, against hand computations and the figures of data/thesis-logs/README.md.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "csv_table.h"
#include "lf/core/thesis_log_replay.h"
#include "lf/core/velocity_law_fit.h"

namespace lf {
namespace {

const std::string kLogs = std::string(LF_SOURCE_DIR) + "/data/thesis-logs/";
const VelocityLaw kLaw{-22.1491, 0.112218};  // README: the law in force during the runs
const ThesisCompatArithmetic kThesis{3, 631};
constexpr double kNormal = 8203.0 * 1000 / 6200;  // 8203 counts over 62 ticks of 100 ms
constexpr double kHigh = 8203.0 * 1000 / 2100;

struct LoggedRun {
  const char* name;
  int printed_z;
  double xsps;
  double readme_lo, readme_hi;  ///< README summary, xsteps_per_sec_interval
};
const LoggedRun kRuns[] = {{"arm_normal", 1729, kNormal, 1322.79, 1324.08},
                           {"arm_high", 1729, kHigh, 3905.74, 3906.52},
                           {"lego_normal", 1555, kNormal, 1322.87, 1323.40},
                           {"lego_high", 1539, kHigh, 3905.97, 3906.48},
                           {"stone_normal", 1632, kNormal, 1322.26, 1323.56},
                           {"stone_high", 1632, kHigh, 3905.96, 3906.56}};

std::vector<LoggedSpeed> testable_rows(const LoggedRun& run) {
  std::vector<LoggedSpeed> rows;
  for (const auto& row : test::read_csv(kLogs + "audit_refocus.csv").rows) {
    if (row.at("run") != run.name || row.at("testable") != "True") continue;
    rows.push_back({adjustment_steps(std::stod(row.at("adjust_mm")), run.printed_z),
                    std::stoll(row.at("velocity")), run.xsps});
  }
  return rows;
}

TEST(VelocityLawFit, TickQuantisedSpeedsAreTable6s) {
  EXPECT_NEAR(tick_quantised_counts_per_s(13 * 631, 62, 0.1), 1323.06, 0.005);
  EXPECT_NEAR(tick_quantised_counts_per_s(13 * 631, 21, 0.1), 3906.19, 0.005);
}

TEST(VelocityLawFit, ImpliedSpeedOfOneRowByHand) {
  // 2411 steps printed as 129: int(tv * 0.75) = 129 for tv 172..173, so (a + b * 2411) / t_adj
  // lies in [172, 174). With a = 0, b = 0.1: 241.1 * xsps / 1893 in [172, 174) gives
  // xsps in [172 * 1893 / 241.1, 174 * 1893 / 241.1) = [1350.46, 1366.16).
  const auto iv = implied_x_counts_per_s({{2411, 129, 0}}, {0.0, 0.1}, kThesis);
  ASSERT_TRUE(iv);
  EXPECT_NEAR(iv->lo_counts_per_s, 1350.4604, 1e-3);
  EXPECT_NEAR(iv->hi_counts_per_s, 1366.1634, 1e-3);
}

TEST(VelocityLawFit, ReproducesEveryTestableRowAtTheTickQuantisedSpeeds) {
  int rows = 0;
  for (const LoggedRun& run : kRuns) {
    const auto r = testable_rows(run);
    rows += static_cast<int>(r.size());
    EXPECT_EQ(rows_reproduced(r, kLaw, kThesis), static_cast<int>(r.size())) << run.name;
  }
  EXPECT_EQ(rows, 81);  // README: all 81 testable rows
}

TEST(VelocityLawFit, ImpliedSpeedsAreTheReadmeIntervals) {
  for (const LoggedRun& run : kRuns) {
    const auto iv = implied_x_counts_per_s(testable_rows(run), kLaw, kThesis);
    ASSERT_TRUE(iv) << run.name;
    EXPECT_NEAR(iv->lo_counts_per_s, run.readme_lo, 0.006) << run.name;
    EXPECT_NEAR(iv->hi_counts_per_s, run.readme_hi, 0.006) << run.name;
    EXPECT_LT(iv->lo_counts_per_s, run.xsps);
    EXPECT_GT(iv->hi_counts_per_s, run.xsps);
  }
}

TEST(VelocityLawFit, TheJointRegionIsTheReadmes) {
  // README: with the speeds fixed at 1323.06 / 3906.19, a in [-22.176, -22.107],
  // b in [0.112207, 0.112228] (printed to 3 and 6 decimals).
  std::vector<LoggedSpeed> all;
  for (const LoggedRun& run : kRuns) {
    for (const auto& r : testable_rows(run)) all.push_back(r);
  }
  const LawRegion g = law_region(all, kThesis);
  ASSERT_FALSE(g.empty());
  EXPECT_NEAR(g.a_min, -22.176, 0.0015);
  EXPECT_NEAR(g.a_max, -22.107, 0.0015);
  EXPECT_NEAR(g.b_min, 0.112207, 1.5e-6);
  EXPECT_NEAR(g.b_max, 0.112228, 1.5e-6);
  EXPECT_EQ(rows_reproduced(all, g.centre, kThesis), 81);
  // The text's coefficients lie outside it (README: they miss rows of five runs).
  EXPECT_LT(rows_reproduced(all, {-22.8728, 0.112553}, kThesis), 81);
}

TEST(VelocityLawFit, FindsTheTickCountAndALawFromEachLogAlone) {
  const VelocityLaw text_law{-22.8728, 0.112553};
  for (const LoggedRun& run : kRuns) {
    auto rows = testable_rows(run);
    const auto fit = fit_law_at_tick_quantised_speed(rows, 13 * 631, 0.1, text_law, kThesis);
    ASSERT_TRUE(fit) << run.name;
    EXPECT_EQ(fit->ticks, run.xsps == kNormal ? 62 : 21) << run.name;
    for (auto& r : rows) r.x_counts_per_s = fit->x_counts_per_s;
    EXPECT_EQ(rows_reproduced(rows, fit->region.centre, kThesis), static_cast<int>(rows.size()))
        << run.name;
    // The README's law lies in every run's own region.
    EXPECT_LE(fit->region.a_min, kLaw.a);
    EXPECT_GE(fit->region.a_max, kLaw.a);
    EXPECT_LE(fit->region.b_min, kLaw.b);
    EXPECT_GE(fit->region.b_max, kLaw.b);
  }
}

TEST(VelocityLawFit, ContradictoryRowsHaveNoRegion) {
  // The same move printed as two different speeds.
  EXPECT_TRUE(law_region({{2411, 129, kNormal}, {2411, 200, kNormal}}, kThesis).empty());
  EXPECT_FALSE(implied_x_counts_per_s({{2411, 129, 0}, {2411, 200, 0}}, kLaw, kThesis));
}

}  // namespace
}  // namespace lf

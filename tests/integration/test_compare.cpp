// `linefocus compare` end to end: its tables do not depend on how many runs go at once, the
// oracle row is the 100 % reference, and bad usage is refused before anything runs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "csv_table.h"
#include "run_cli.h"

namespace lf {
namespace {

namespace fs = std::filesystem;

class Compare : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(LF_BINARY_DIR) / "test-work" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  static std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  fs::path dir_;
};

TEST_F(Compare, TablesDoNotDependOnTheNumberOfThreads) {
  const std::string scene = std::string(LF_SOURCE_DIR) + "/scenes/tilted_wood.yaml";
  const std::string common =
      "compare '" + scene + "' --controllers none,oracle --speeds high --seeds 2";
  const auto one = test::run_linefocus(common + " --jobs 1 --out one", dir_.string());
  ASSERT_EQ(one.exit_code, 0) << one.stderr_text;
  const auto two = test::run_linefocus(common + " --jobs 2 --out two", dir_.string());
  ASSERT_EQ(two.exit_code, 0) << two.stderr_text;
  const std::string csv = slurp(dir_ / "one" / "compare.csv");
  EXPECT_EQ(csv, slurp(dir_ / "two" / "compare.csv"));
  EXPECT_EQ(slurp(dir_ / "one" / "compare.md"), slurp(dir_ / "two" / "compare.md"));

  const auto table = test::read_csv((dir_ / "one" / "compare.csv").string());
  ASSERT_EQ(table.rows.size(), 2u);
  const auto& none = table.rows[0];
  const auto& oracle = table.rows[1];
  EXPECT_EQ(none.at("controller"), "none");
  EXPECT_EQ(oracle.at("controller"), "oracle");
  EXPECT_EQ(oracle.at("runs"), "2");
  EXPECT_EQ(std::stod(oracle.at("in_dof_track_vs_oracle")), 1.0);
  // The board climbs 6 mm over 34.65 mm: without focusing most of it is out of the DOF, while the
  // stage can follow the slope easily.
  EXPECT_EQ(std::stod(oracle.at("in_dof_track_mean")), 1.0);
  EXPECT_LT(std::stod(none.at("in_dof_track_mean")), 0.5);
  EXPECT_NEAR(std::stod(none.at("in_dof_track_vs_oracle")), std::stod(none.at("in_dof_track_mean")),
              1e-12);
  // Each run left a folder plot_run.py can read.
  EXPECT_TRUE(fs::exists(dir_ / "one" / "runs" / "tilted_wood-oracle-high-2" / "lines.csv"));
  EXPECT_TRUE(fs::exists(dir_ / "one" / "runs" / "tilted_wood-none-high-1" / "focus_band.png"));
}

TEST_F(Compare, SaysWhyAControllerIsAboveTheOracle) {
  // Lego under the vibration limit. At normal speed the thesis method gets more lines into focus
  // than the oracle by shaking the camera; at high speed the planned policy's mix of one short
  // full-step move and long microstep ones is still, and none of the oracle's rules tries it;
  // pause-and-adjust stops X at the steps, which the oracle's scan never does. Wherever the
  // table's ratio is above 1 the report says why, and only there.
  const auto cal = test::run_linefocus("calibrate all --calibration cal.yaml", dir_.string());
  ASSERT_EQ(cal.exit_code, 0) << cal.stderr_text;
  const std::string scene = std::string(LF_SOURCE_DIR) + "/scenes/lego.yaml";
  const auto r = test::run_linefocus(
      "compare '" + scene +
          "' --controllers thesis,planned,pause-and-adjust,oracle --speeds normal,high --seeds 1 "
          "--no-vibration-artifacts --calibration cal.yaml --out c",
      dir_.string());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  const auto table = test::read_csv((dir_ / "c" / "compare.csv").string());
  ASSERT_EQ(table.rows.size(), 8u);
  int above = 0;
  for (const auto& row : table.rows) {
    const std::string who = row.at("controller") + " on lego at " + row.at("speed") + " speed";
    const bool is_above = std::stod(row.at("in_dof_track_vs_oracle")) > 1.0005;
    above += is_above;
    const auto at = r.stdout_text.find("note: " + who + " is above the oracle");
    EXPECT_EQ(at != std::string::npos, is_above) << who << "\n" << r.stdout_text;
    if (!is_above) continue;
    const bool stops = std::stod(row.at("pause_time_s_mean")) > 0;
    const bool shakes = std::stod(row.at("artifact_lines_mean")) > 0;
    const std::string why = stops    ? "it stops X"
                            : shakes ? "it shakes the camera"
                                     : "the oracle is the best of";
    const auto reason = r.stdout_text.find("): ", at) + 3;
    EXPECT_EQ(r.stdout_text.compare(reason, why.size(), why), 0) << who << "\n" << r.stdout_text;
  }
  // thesis (jitter), planned (a trajectory the oracle does not try) and pause-and-adjust (stops).
  EXPECT_GE(above, 3) << "the case needs a controller above the oracle for each reason";
  EXPECT_NE(slurp(dir_ / "c" / "compare.md").find("Note: thesis on lego at normal speed"),
            std::string::npos);
}

TEST_F(Compare, TheLookaheadOracleIsRecordedWithTheLaserLeadAndRatedAgainstTheOracle) {
  const std::string scene = std::string(LF_SOURCE_DIR) + "/scenes/lego.yaml";
  const auto r = test::run_linefocus("compare '" + scene +
                                         "' --controllers oracle-lookahead,oracle --speeds high"
                                         " --seeds 1 --no-vibration-artifacts --out c",
                                     dir_.string());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  const auto table = test::read_csv((dir_ / "c" / "compare.csv").string());
  ASSERT_EQ(table.rows.size(), 2u);
  const auto& lookahead =
      table.rows[0].at("controller") == "oracle-lookahead" ? table.rows[0] : table.rows[1];
  const auto& oracle = &lookahead == &table.rows[0] ? table.rows[1] : table.rows[0];
  ASSERT_EQ(lookahead.at("controller"), "oracle-lookahead");
  EXPECT_NEAR(
      std::stod(lookahead.at("in_dof_track_vs_oracle")),
      std::stod(lookahead.at("in_dof_track_mean")) / std::stod(oracle.at("in_dof_track_mean")),
      1e-9);
  // Its run says who drove Z and how far ahead it saw: the twin's laser offset (docs/rig.md).
  const std::string config =
      slurp(dir_ / "c" / "runs" / "lego-oracle-lookahead-high-1" / "config.yaml");
  EXPECT_NE(config.find("driver: oracle-lookahead"), std::string::npos) << config;
  EXPECT_NE(config.find("lookahead_mm: 13.65"), std::string::npos) << config;
  EXPECT_NE(config.find("lookahead_tilt_deg: 15"), std::string::npos) << config;
  EXPECT_NE(config.find("no_vibration_artifacts: true"), std::string::npos) << config;
}

TEST_F(Compare, RefusesBadUsageBeforeRunning) {
  const std::string scene = std::string(LF_SOURCE_DIR) + "/scenes/flat.yaml";
  struct Case {
    std::string args, mention;
  } cases[] = {
      {"compare --out x", "at least one scene"},
      {"compare '" + scene + "' --controllers none,pid --out x", "pid"},
      {"compare '" + scene + "' --speeds fast --out x", "fast"},
      {"compare '" + scene + "' --seeds 0 --out x", "--seeds"},
      {"compare '" + scene + "' --controllers none --no-vibration-artifacts --out x", "oracle"}};
  for (const auto& c : cases) {
    const auto r = test::run_linefocus(c.args, dir_.string());
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.stderr_text;
    EXPECT_NE(r.stderr_text.find(c.mention), std::string::npos) << r.stderr_text;
    EXPECT_FALSE(fs::exists(dir_ / "x")) << c.args;
  }
}

}  // namespace
}  // namespace lf

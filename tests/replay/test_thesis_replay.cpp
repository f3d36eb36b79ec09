// `linefocus replay data/thesis-logs`: the six logged thesis runs replayed through the estimators,
// against the values the thesis printed and data/thesis-logs/README.md.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "csv_table.h"
#include "replay_test_dir.h"
#include "run_cli.h"

namespace lf {
namespace {

namespace fs = std::filesystem;

const fs::path kLogs = fs::path(LF_SOURCE_DIR) / "data" / "thesis-logs";

std::map<std::string, YAML::Node> runs_of(const YAML::Node& report) {
  std::map<std::string, YAML::Node> runs;
  for (const auto& r : report["runs"]) runs[r["run"].as<std::string>()] = YAML::Node(r);
  return runs;
}

TEST(ThesisReplay, AllSixRunsAsTheReadmeExplainsThem) {
  const fs::path dir = test::fresh_test_dir();
  const auto r =
      test::run_linefocus("replay '" + kLogs.string() + "' --fit -o report.yaml", dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.stdout_text << r.stderr_text;
  EXPECT_NE(r.stdout_text.find("Z printed"), std::string::npos) << r.stdout_text;
  const auto runs = runs_of(YAML::LoadFile((dir / "report.yaml").string()));
  ASSERT_EQ(runs.size(), 6u);

  struct Expect {
    int printed, own;
    int carried;  ///< -1: a normal-speed run
    std::size_t carried_stored;
    int testable;
  };
  // README summary: printed, recomputed, carried-over values and testable rows.
  const std::map<std::string, Expect> expect = {
      {"arm_normal", {1729, 1729, -1, 0, 20}},  {"arm_high", {1729, 1742, 1729, 0, 24}},
      {"lego_normal", {1555, 1564, -1, 0, 8}},  {"lego_high", {1539, 1559, 1558, 1, 10}},
      {"stone_normal", {1632, 1632, -1, 0, 7}}, {"stone_high", {1632, 1636, 1632, 0, 12}}};
  for (const auto& [name, e] : expect) {
    const YAML::Node z = runs.at(name)["z_steps_per_mm"];
    EXPECT_EQ(z["printed"].as<int>(), e.printed) << name;
    EXPECT_EQ(z["own_rows"].as<int>(), e.own) << name;
    EXPECT_EQ(z["whole_steps_at"].as<int>(), e.printed) << name;
    if (e.carried < 0) {
      EXPECT_FALSE(z["carried_over"]) << name;
    } else {
      EXPECT_EQ(z["carried_over"]["value"].as<int>(), e.carried) << name;
      EXPECT_EQ(z["carried_over"]["rows_stored"].as<std::size_t>(), e.carried_stored) << name;
    }
    const YAML::Node v = runs.at(name)["velocity"];
    EXPECT_EQ(v["testable"].as<int>(), e.testable) << name;
    EXPECT_EQ(v["reproduced"].as<int>(), e.testable) << name;
    EXPECT_EQ(v["fit"]["reproduced"].as<int>(), e.testable) << name;
    EXPECT_EQ(v["fit"]["ticks"].as<int>(), name.ends_with("high") ? 21 : 62) << name;
  }
  // Whole-row check for one run by hand: arm_normal row 1, 1.39445 mm = 2411 steps -> 129.
  const YAML::Node row1 = runs.at("arm_normal")["velocity"]["rows"][0];
  EXPECT_EQ(row1["steps"].as<int>(), 2411);
  EXPECT_EQ(row1["law"].as<int>(), 129);
  // The corrected thesis policy: round(-22.1491 + 0.112218 * 2411 / 1.430773 s) = 167.
  EXPECT_EQ(row1["thesis_policy"].as<int>(), 167);
}

TEST(ThesisReplay, OneHighSpeedRunFindsItsNormalSpeedRun) {
  const fs::path dir = test::fresh_test_dir();
  const auto r =
      test::run_linefocus("replay '" + (kLogs / "stone_high").string() + "'", dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  const auto runs = runs_of(YAML::LoadFile((dir / "replay.yaml").string()));
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs.at("stone_high")["z_steps_per_mm"]["carried_over"]["value"].as<int>(), 1632);
}

TEST(ThesisReplay, ComputesRatherThanLooksUp) {
  // The arm's normal-speed log with every Z position 1.1 times larger: the steps/mm must come out
  // 1.1 times larger (1.1 x 1729.29 = 1902.2, to the rounding of the scaled positions).
  const fs::path dir = test::fresh_test_dir();
  fs::create_directories(dir / "scaled");
  const auto table = test::read_csv((kLogs / "arm_normal_calibration.csv").string());
  std::ofstream out(dir / "scaled" / "arm_normal_calibration.csv");
  out << "index,displacement_mm,zstage_steps,raw_count,flag\n";
  for (const auto& row : table.rows) {
    out << row.at("index") << "," << row.at("displacement_mm") << ","
        << std::llround(1.1 * std::stod(row.at("zstage_steps"))) << "," << row.at("raw_count")
        << ",\n";
  }
  out.close();
  fs::copy(kLogs / "arm_normal_refocus.csv", dir / "scaled" / "arm_normal_refocus.csv");
  auto r = test::run_linefocus("replay scaled/arm_normal -o scaled.yaml", dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  r = test::run_linefocus("replay '" + (kLogs / "arm_normal").string() + "' -o plain.yaml",
                          dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  const YAML::Node scaled = runs_of(YAML::LoadFile((dir / "scaled.yaml").string()))["arm_normal"];
  const YAML::Node plain = runs_of(YAML::LoadFile((dir / "plain.yaml").string()))["arm_normal"];
  const int own = scaled["z_steps_per_mm"]["own_rows"].as<int>();
  EXPECT_GE(own, 1901);
  EXPECT_LE(own, 1903);
  EXPECT_NEAR(scaled["z_steps_per_mm"]["least_squares"].as<double>() /
                  plain["z_steps_per_mm"]["least_squares"].as<double>(),
              1.1, 1e-4);
  // Without summary.csv there is no printed value: the Z in use comes from whole steps alone.
  EXPECT_FALSE(scaled["z_steps_per_mm"]["printed"]);
  EXPECT_EQ(scaled["z_steps_per_mm"]["whole_steps_at"].as<int>(), 1729);
}

TEST(ThesisReplay, AMalformedLogLineIsNamed) {
  const fs::path dir = test::fresh_test_dir();
  fs::create_directories(dir / "bad");
  fs::copy(kLogs / "lego_normal_refocus.csv", dir / "bad" / "lego_normal_refocus.csv");
  test::write_file(dir / "bad" / "lego_normal_calibration.csv",
                   "index,displacement_mm,zstage_steps,raw_count,flag\n1,168.666,1000334,2222,\n"
                   "2,168.467,10006x8,2218,\n");
  const auto r = test::run_linefocus("replay bad/lego_normal", dir.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(
      r.stderr_text.find("lego_normal_calibration.csv:3: zstage_steps: '10006x8' is not a number"),
      std::string::npos)
      << r.stderr_text;
}

}  // namespace
}  // namespace lf

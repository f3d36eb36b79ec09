// `linefocus calibrate` and the calibration file end to end: the file written, a scan loading it
// and recording it, replay of that scan, the warnings for a missing or stale file, bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "run_cli.h"

namespace lf {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path work_dir(const std::string& name) {
  const fs::path d = fs::path(LF_BINARY_DIR) / "test-work" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

const std::string kLego = std::string(LF_SOURCE_DIR) + "/scenes/lego.yaml";

TEST(CalibrateCli, AllWritesTheFileAScanLoadsRecordsAndReplays) {
  const fs::path dir = work_dir("calibrate-all");
  const std::string file = (dir / "cal" / "calibration.yaml").string();
  const auto cal = test::run_linefocus("calibrate all --calibration " + file, dir.string());
  ASSERT_EQ(cal.exit_code, 0) << cal.stderr_text;
  for (const char* line : {"X counts/mm", "laser-to-FOV", "laser tilt", "Z move time", "true"}) {
    EXPECT_TRUE(has(cal.stdout_text, line)) << line << "\n" << cal.stdout_text;
  }
  const std::string text = slurp(file);
  for (const char* key : {"x_counts_per_mm:", "laser_offset_mm:", "laser_delay_s:",
                          "laser_tilt_deg:", "z_counts_per_mm:", "z_velocity:", "uncertainty:",
                          "method:", "date:", "rig: \"sim twin "}) {
    EXPECT_TRUE(has(text, key)) << key;
  }

  const auto scan = test::run_linefocus(
      "scan " + kLego + " --no-cube --calibration " + file + " --out run", dir.string());
  ASSERT_EQ(scan.exit_code, 0) << scan.stderr_text;
  EXPECT_FALSE(has(scan.stderr_text, "warning")) << scan.stderr_text;
  const std::string config = slurp(dir / "run" / "config.yaml");
  EXPECT_TRUE(has(config, "calibration_file: " + file)) << config;
  EXPECT_TRUE(has(config, "calibration_status: loaded"));
  // The calibrated tilt is recorded: the twin's 15 deg to within CalibrationOnTwin's 0.3 deg.
  const auto tilt_at = config.find("laser_tilt_deg: ");
  ASSERT_NE(tilt_at, std::string::npos) << config;
  EXPECT_NEAR(std::stod(config.substr(tilt_at + 16)), 15.0, 0.3) << config;
  // The twin's Z: 1561 counts per mm (docs/rig.md), found to within 0.5 %.
  EXPECT_TRUE(has(config, "z_counts_per_mm: 156")) << config;
  EXPECT_TRUE(has(config, "setting_1000_counts_per_s: 9108."));

  const auto replay = test::run_linefocus("replay run", dir.string());
  ASSERT_EQ(replay.exit_code, 0) << replay.stdout_text << replay.stderr_text;
  EXPECT_TRUE(has(replay.stdout_text, "outputs identical")) << replay.stdout_text;

  // Each procedure left its event log, and it replays record for record.
  for (const char* what : {"x-steps", "laser-offset", "tilt", "z-velocity"}) {
    const fs::path log = dir / "runs" / "calibrate" / what;
    EXPECT_TRUE(has(cal.stdout_text, "log in runs/calibrate/" + std::string(what))) << what;
    const std::string events = slurp(log / "events.jsonl");
    const auto records = std::count(events.begin(), events.end(), '\n');
    ASSERT_GT(records, 100) << what;
    const auto r = test::run_linefocus("replay " + log.string(), dir.string());
    ASSERT_EQ(r.exit_code, 0) << what << "\n" << r.stdout_text << r.stderr_text;
    const std::string n = std::to_string(records);
    EXPECT_TRUE(has(r.stdout_text, n + "/" + n + " outputs identical")) << r.stdout_text;
    EXPECT_TRUE(has(r.stdout_text, "a fresh " + std::string(what) + " calibration procedure"));
  }
}

// A calibration's log replays the procedure its config.yaml records: a changed value of the
// procedure is what replays (and diverges), a bad one is refused naming it, --set is refused.
TEST(CalibrateCli, AProcedureLogReplaysTheRecordedProcedure) {
  const fs::path dir = work_dir("calibrate-log");
  const auto cal = test::run_linefocus("calibrate x-steps --no-save --logs logs", dir.string());
  ASSERT_EQ(cal.exit_code, 0) << cal.stderr_text;
  const fs::path log = dir / "logs" / "x-steps";
  const std::string config = slurp(log / "config.yaml");
  ASSERT_TRUE(has(config, "procedure:\n  name: x-steps\n  block_length_mm: 50\n")) << config;

  auto replay_with = [&](const std::string& from, const std::string& to) {
    std::string edited = config;
    edited.replace(edited.find(from), from.size(), to);
    std::ofstream(log / "config.yaml", std::ios::binary) << edited;
    return test::run_linefocus("replay logs/x-steps", dir.string());
  };
  // The sweep's speed is the procedure's: a different one commands X differently.
  const auto faster = replay_with("  sweep_speed_setting: 300\n", "  sweep_speed_setting: 310\n");
  EXPECT_EQ(faster.exit_code, 1) << faster.stdout_text << faster.stderr_text;
  EXPECT_TRUE(has(faster.stdout_text, "first divergence")) << faster.stdout_text;

  const auto unknown = replay_with("  tick_s: 0.02\n", "  tick_s: 0.02\n  tick_ms: 20\n");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_TRUE(has(unknown.stderr_text, "config.yaml:")) << unknown.stderr_text;
  EXPECT_TRUE(has(unknown.stderr_text, "procedure.tick_ms: unknown value")) << unknown.stderr_text;
  const auto fractional =
      replay_with("  sweep_speed_setting: 300\n", "  sweep_speed_setting: 300.5\n");
  EXPECT_EQ(fractional.exit_code, 2);
  EXPECT_TRUE(has(fractional.stderr_text, "procedure.sweep_speed_setting: expected a whole"))
      << fractional.stderr_text;
  const auto renamed = replay_with("  name: x-steps\n", "  name: y-steps\n");
  EXPECT_EQ(renamed.exit_code, 2);
  EXPECT_TRUE(has(renamed.stderr_text, "unknown procedure 'y-steps'")) << renamed.stderr_text;

  std::ofstream(log / "config.yaml", std::ios::binary) << config;
  const auto same = test::run_linefocus("replay logs/x-steps", dir.string());
  EXPECT_EQ(same.exit_code, 0) << same.stdout_text << same.stderr_text;
  const auto what_if =
      test::run_linefocus("replay logs/x-steps --set controller.refocus_period_mm=4", dir.string());
  EXPECT_EQ(what_if.exit_code, 2);
  EXPECT_TRUE(has(what_if.stderr_text, "records a calibration procedure")) << what_if.stderr_text;
}

TEST(CalibrateCli, FollowsTheTruthAndFlagsAStaleFile) {
  const fs::path dir = work_dir("calibrate-stale");
  const std::string file = (dir / "calibration.yaml").string();
  const auto cal = test::run_linefocus(
      "calibrate x-steps --length-mm 50 --set rig.x.counts_per_mm=700 --calibration " + file,
      dir.string());
  ASSERT_EQ(cal.exit_code, 0) << cal.stderr_text;
  EXPECT_TRUE(has(cal.stdout_text, "true 700.000")) << cal.stdout_text;
  // Scanning the thesis rig with a file measured on the 700 counts/mm twin.
  const auto scan = test::run_linefocus(
      "scan " + kLego + " --no-cube --calibration " + file + " --out run", dir.string());
  ASSERT_EQ(scan.exit_code, 0) << scan.stderr_text;
  EXPECT_TRUE(has(scan.stderr_text, "warning: calibration " + file +
                                        ": x_counts_per_mm was "
                                        "measured on rig"))
      << scan.stderr_text;
  EXPECT_TRUE(has(slurp(dir / "run" / "config.yaml"), "calibration_status: stale"));
}

TEST(CalibrateCli, AMissingDefaultFileWarnsAndUsesTheThesisValues) {
  const fs::path dir = work_dir("calibrate-missing");
  // The default file lives under $XDG_CONFIG_HOME: an empty one has none.
  const std::string file = (dir / "linefocus" / "calibration.yaml").string();
  const char* saved = std::getenv("XDG_CONFIG_HOME");
  const std::string before = saved ? saved : "";
  setenv("XDG_CONFIG_HOME", dir.c_str(), 1);
  const auto scan =
      test::run_linefocus("scan " + kLego + " --no-cube --out run", dir.string());
  if (saved) {
    setenv("XDG_CONFIG_HOME", before.c_str(), 1);
  } else {
    unsetenv("XDG_CONFIG_HOME");
  }
  ASSERT_EQ(scan.exit_code, 0) << scan.stderr_text;
  EXPECT_TRUE(
      has(scan.stderr_text, "warning: no calibration file " + file + ": using the thesis's values"))
      << scan.stderr_text;
  const std::string config = slurp(dir / "run" / "config.yaml");
  EXPECT_TRUE(has(config, "calibration_status: \"missing: the thesis's values\"")) << config;
  EXPECT_TRUE(has(config, "x_counts_per_mm: 631\n"));
}

TEST(CalibrateCli, AMissingNamedFileIsAUsageError) {
  const fs::path dir = work_dir("calibrate-missing-named");
  const std::string file = (dir / "nowhere.yaml").string();
  const auto scan = test::run_linefocus(
      "scan " + kLego + " --no-cube --calibration " + file + " --out run", dir.string());
  EXPECT_EQ(scan.exit_code, 2) << scan.stderr_text;
  EXPECT_TRUE(has(scan.stderr_text, "--calibration " + file + ": no such file")) << scan.stderr_text;
  EXPECT_FALSE(fs::exists(dir / "run"));
  EXPECT_FALSE(fs::exists(dir / "run.partial"));
}

TEST(CalibrateCli, BadInputIsAUsageError) {
  const fs::path dir = work_dir("calibrate-bad");
  const std::string file = (dir / "bad.yaml").string();
  { std::ofstream(file) << "x_counts_per_mm: {value: abc, uncertainty: 1}\n"; }
  const auto scan =
      test::run_linefocus("scan " + kLego + " --no-cube --calibration " + file, dir.string());
  EXPECT_EQ(scan.exit_code, 2);
  EXPECT_TRUE(has(scan.stderr_text, file + ":1: x_counts_per_mm.value: not a number"))
      << scan.stderr_text;
  for (const char* args : {"calibrate", "calibrate warp", "calibrate all scenes/flat.yaml",
                           "calibrate x-steps --length-mm -3"}) {
    const auto r = test::run_linefocus(args, dir.string());
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.stderr_text;
    EXPECT_EQ(r.stderr_text.find('\n'), r.stderr_text.size() - 1) << r.stderr_text;
  }
}

}  // namespace
}  // namespace lf

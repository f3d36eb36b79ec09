// Every number from every source goes through one validation: finite, in the range of its config
// key, pairs consistent. A bad one is exit code 2 with one line naming the file, the line and the
// key, before anything is written: the working directory holds only what the test put there.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "run_cli.h"

namespace lf {
namespace {

namespace fs = std::filesystem;

const std::string kFlat = std::string(LF_SOURCE_DIR) + "/scenes/flat.yaml";

// A calibration file as 'linefocus calibrate all' writes it (values from the twin, shortened).
const std::string kCalibration =
    "x_counts_per_mm: {value: 630.91, uncertainty: 0.38, method: m, date: d, rig: r}\n"   // 1
    "laser_offset_mm: {value: 13.653, uncertainty: 0.009, method: m, date: d, rig: r}\n"  // 2
    "laser_delay_s: {value: 0.0554, uncertainty: 0.0016, method: m, date: d, rig: r}\n"   // 3
    "laser_tilt_deg: {value: 14.957, uncertainty: 0.04, method: m, date: d, rig: r}\n"    // 4
    "z_counts_per_mm: {value: 1566.8, uncertainty: 2.4, method: m, date: d, rig: r}\n"    // 5
    "z_velocity:\n"                                                                       // 6
    "  method: m\n"                                                                       // 7
    "  date: d\n"                                                                         // 8
    "  rig: r\n"                                                                          // 9
    "  microstep_max_setting: 600\n"                                                      // 10
    "  speed_counts_per_s:\n"                                                             // 11
    "    100: {value: 1088.5, uncertainty: 0.04}\n"                                       // 12
    "    200: {value: 1979.6, uncertainty: 0.04}\n"                                       // 13
    "  accel_counts_per_s2: {value: 15609, uncertainty: 3.4}\n"                           // 14
    "  decel_counts_per_s2: {value: 31217, uncertainty: 6.1}\n"                           // 15
    "  latency_s: {value: 0.0044, uncertainty: 0.00003}\n"                                // 16
    "  pause_s: {value: 0.08, uncertainty: 0.001}\n";                                     // 17

std::string with_line(const std::string& text, int line, const std::string& replacement) {
  std::size_t start = 0;
  for (int i = 1; i < line; ++i) start = text.find('\n', start) + 1;
  const std::size_t end = text.find('\n', start);
  return text.substr(0, start) + replacement + text.substr(end);
}

class InputValidation : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(LF_BINARY_DIR) / "test-work" / "input-validation" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    written_.insert(name);
  }
  /// Exit 2, one line holding every part, and nothing in the directory but the test's files (no
  /// run folder, no .partial, no csv, no calibration file).
  void expect_refused(const std::string& args, std::initializer_list<std::string> parts) {
    const auto r = test::run_linefocus(args, dir_.string());
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.stdout_text << r.stderr_text;
    ASSERT_FALSE(r.stderr_text.empty()) << args;
    EXPECT_EQ(r.stderr_text.find('\n'), r.stderr_text.size() - 1) << r.stderr_text;
    for (const auto& part : parts) {
      EXPECT_NE(r.stderr_text.find(part), std::string::npos) << args << "\n" << r.stderr_text;
    }
    for (const auto& entry : fs::directory_iterator(dir_)) {
      const std::string name = entry.path().filename().string();
      EXPECT_TRUE(written_.count(name) || name == ".stdout" || name == ".stderr")
          << args << " left " << name;
    }
  }
  /// A scan of the flat scene with the calibration file cal.yaml holding `text`.
  void expect_calibration_refused(const std::string& text,
                                  std::initializer_list<std::string> parts) {
    write("cal.yaml", text);
    expect_refused("scan " + kFlat + " --no-cube --calibration cal.yaml --out run", parts);
  }
  fs::path dir_;
  std::set<std::string> written_;
};

TEST_F(InputValidation, TheCalibrationFileTemplateIsAccepted) {
  // The file the refusals below break one line of: a scan believes it (no warning but stale).
  write("cal.yaml", kCalibration);
  const auto r = test::run_linefocus("scan " + kFlat +
                                         " --no-cube --calibration cal.yaml "
                                         "--set controller.scan_length_mm=2 --out run",
                                     dir_.string());
  EXPECT_EQ(r.exit_code, 0) << r.stderr_text;
  std::ifstream config(dir_ / "run" / "config.yaml");
  std::stringstream ss;
  ss << config.rdbuf();
  EXPECT_NE(ss.str().find("laser_tilt_deg: 14.957\n"), std::string::npos) << ss.str();
}

TEST_F(InputValidation, CalibrationValuesGoThroughTheRangesOfTheirKeys) {
  // The same ranges as --set calibration.*: 'linefocus scan --help-keys'.
  for (const char* x : {".nan", "0", "1e-300", "1e9"}) {
    expect_calibration_refused(
        with_line(kCalibration, 1, std::string("x_counts_per_mm: {value: ") + x + "}"),
        {"cal.yaml:1: x_counts_per_mm.value:"});
  }
  expect_calibration_refused(
      with_line(kCalibration, 2, "laser_offset_mm: {value: 1e6}"),
      {"cal.yaml:2: laser_offset_mm.value: 1e+06: out of range", "calibration.laser_offset_mm"});
  expect_calibration_refused(with_line(kCalibration, 4, "laser_tilt_deg: {value: 90}"),
                             {"cal.yaml:4: laser_tilt_deg.value: 90: out of range, must be >= 0 "
                              "and <= 60"});
  expect_calibration_refused(with_line(kCalibration, 4, "laser_tilt_deg: {value: -3}"),
                             {"cal.yaml:4: laser_tilt_deg.value: -3: out of range"});
  expect_calibration_refused(with_line(kCalibration, 3, "laser_delay_s: {value: -0.01}"),
                             {"cal.yaml:3: laser_delay_s.value: -0.01: out of range"});
  expect_calibration_refused(with_line(kCalibration, 5, "z_counts_per_mm: {value: .nan}"),
                             {"cal.yaml:5: z_counts_per_mm.value: not a finite number"});
  expect_calibration_refused(with_line(kCalibration, 12, "    100: {value: -1088.5}"),
                             {"cal.yaml:12: z_velocity.speed_counts_per_s.100.value: -1088.5: "
                              "out of range",
                              "calibration.z_speed.setting_100_counts_per_s"});
  expect_calibration_refused(with_line(kCalibration, 14, "  accel_counts_per_s2: {value: -1}"),
                             {"cal.yaml:14: z_velocity.accel_counts_per_s2.value: -1: out of "
                              "range"});
  expect_calibration_refused(with_line(kCalibration, 16, "  latency_s: {value: -0.0044}"),
                             {"cal.yaml:16: z_velocity.latency_s.value: -0.0044: out of range"});
  expect_calibration_refused(with_line(kCalibration, 1,
                                       "x_counts_per_mm: {value: 631, "
                                       "uncertainty: .nan}"),
                             {"cal.yaml:1: x_counts_per_mm.uncertainty: not a finite number"});
}

TEST_F(InputValidation, CalibrationSpeedsMustRiseWithTheSetting) {
  expect_calibration_refused(with_line(kCalibration, 13, "    200: {value: 900}"),
                             {"cal.yaml:13: z_velocity.speed_counts_per_s.200.value:",
                              "calibration.z_speed.setting_200_counts_per_s (900) must be above "
                              "calibration.z_speed.setting_100_counts_per_s (1088.5)"});
}

TEST_F(InputValidation, YamlFilesRefuseQuotedNumbersDuplicateKeysAndASecondDocument) {
  expect_calibration_refused(with_line(kCalibration, 4, "laser_tilt_deg: {value: \"12.5\"}"),
                             {"cal.yaml:4: laser_tilt_deg.value: not a number: '12.5' is quoted"});
  expect_calibration_refused(kCalibration + "laser_tilt_deg: {value: 12.5}\n",
                             {"cal.yaml:18: laser_tilt_deg: duplicate key"});
  expect_calibration_refused(with_line(kCalibration, 4, "laser_tilt_deg: {value: 12, value: 13}"),
                             {"cal.yaml:4: laser_tilt_deg.value: duplicate key"});
  expect_calibration_refused(kCalibration + "---\nlaser_tilt_deg: {value: 12.5}\n",
                             {"cal.yaml:19: a second YAML document"});
  // A scene: the second document would be ignored.
  std::ifstream in(kFlat);
  std::stringstream flat;
  flat << in.rdbuf();
  write("two.yaml", flat.str() + "---\nscan: {start_x_mm: 0, length_mm: 5}\n");
  expect_refused("scan two.yaml --no-cube --out run", {"two.yaml:", "a second YAML document"});
}

TEST_F(InputValidation, TheRigFileRefusesQuotedAndInfiniteNumbers) {
  // Refused while the file is read, before any port is opened. A quoted port is text, as meant.
  write("rig.yaml", "laser:\n  port: \"/dev/null\"\nx:\n  counts_per_mm: \"631\"\n");
  expect_refused("rig --config rig.yaml scan --out run",
                 {"rig.yaml:4: x.counts_per_mm: not a number: '631' is quoted"});
  write("rig.yaml", "x:\n  counts_per_mm: inf\n");  // std::stod reads it
  expect_refused("rig --config rig.yaml scan --out run",
                 {"rig.yaml:2: x.counts_per_mm: expected a finite number"});
  write("rig.yaml", "x:\n  counts_per_mm: 631\n---\nx:\n  counts_per_mm: 1\n");
  expect_refused("rig --config rig.yaml scan --out run", {"rig.yaml:4: a second YAML document"});
}

TEST_F(InputValidation, KeysThatWouldNeverEndAreRefused) {
  // 1e-300 s between lines: the scan would write lines until the disk is full.
  expect_refused("scan " + kFlat +
                     " --no-cube --calibration none --out run "
                     "--set camera.frame_period_s=1e-300",
                 {"--set camera.frame_period_s=1e-300: out of range, must be >= 0.001"});
  expect_refused("scan " + kFlat +
                     " --no-cube --calibration none --out run "
                     "--set calibration.x_counts_per_mm=1e-300",
                 {"calibration.x_counts_per_mm=1e-300: out of range"});
}

TEST_F(InputValidation, PairsOfKeysAreCheckedAgainstEachOther) {
  const std::string scan = "scan " + kFlat + " --no-cube --calibration none --out run ";
  expect_refused(scan + "--set controller.z_low_counts=1100000",
                 {"controller.z_low_counts (1100000) must be below controller.z_high_counts "
                  "(1078050)"});
  expect_refused(scan + "--set controller.speed_setting_max=20",
                 {"controller.speed_setting_max (20) must not be below "
                  "controller.speed_setting_min (50)"});
  expect_refused(scan + "--set camera.wavelength_max_nm=300",
                 {"camera.wavelength_max_nm (300) must be above camera.wavelength_min_nm"});
  expect_refused(scan + "--set camera.bands=4 --set camera.band_binning=8",
                 {"camera.band_binning (8) must not exceed camera.bands (4)"});
  // The same check for a replayed run, a calibration and a sweep point.
  expect_refused("calibrate x-steps --no-save --set controller.speed_setting_min=2000",
                 {"controller.speed_setting_min=2000: out of range"});
  expect_refused(
      "calibrate x-steps --no-save --set controller.speed_setting_min=900 "
      "--set controller.speed_setting_max=800",
      {"controller.speed_setting_max (800) must not be below"});
  expect_refused("sweep " + kFlat + " --vary controller.z_high_counts=2000000,900001 --out sw",
                 {"--vary point controller.z_high_counts=900001:",
                  "controller.z_low_counts (921950) must be below controller.z_high_counts "
                  "(900001)"});
}

TEST_F(InputValidation, CalibrateChecksItsOptions) {
  // 1e308 mm would save 3e-304 counts/mm, which every later scan refuses.
  expect_refused("calibrate x-steps --length-mm 1e308 --calibration cal.yaml",
                 {"--length-mm 1e308: out of range, the block must be 5 to 400 mm long"});
  expect_refused("calibrate x-steps --length-mm 2 --calibration cal.yaml", {"--length-mm 2"});
  expect_refused("calibrate x-steps --length-mm nan --calibration cal.yaml", {"--length-mm nan"});
}

TEST_F(InputValidation, SweepRefusesListsItWouldDropOrRunEmpty) {
  const std::string sweep = "sweep " + kFlat + " --out sw ";
  expect_refused(sweep + "--vary controller.deadband_mm=1,2 --vary controller.deadband_mm=3",
                 {"--vary controller.deadband_mm is given twice"});
  expect_refused(sweep + "--vary controller.deadband_mm=1 --speeds ''",
                 {"--speeds '': give at least one speed"});
  expect_refused(sweep + "--vary controller.deadband_mm=1 --speeds normal,",
                 {"--speeds 'normal,': an empty speed name"});
  expect_refused(sweep + "--vary controller.deadband_mm=1 --speeds high,high",
                 {"high is listed twice"});
  for (const char* jobs : {"0", "-2", "two"}) {
    expect_refused(sweep + "--vary controller.deadband_mm=1 --jobs " + jobs,
                   {std::string("--jobs ") + jobs + ": must be a whole number >= 1"});
  }
  const auto help = test::run_linefocus("sweep --help", dir_.string());
  EXPECT_NE(help.stdout_text.find("a key given twice is"), std::string::npos) << help.stdout_text;
}

TEST_F(InputValidation, RigFaultTimesMustBeFiniteAndWithinARun) {
  for (const char* t : {"nan", "inf", "-1", "1e9"}) {
    expect_refused(
        std::string("rig --emulate scan --no-cube --fault laser-unplug:") + t + " --out run",
        {std::string("--fault laser-unplug:") + t +
         ": the time after ':' must be "
         "seconds from 0 to 1800"});
  }
}

}  // namespace
}  // namespace lf

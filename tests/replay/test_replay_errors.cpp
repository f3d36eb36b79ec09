// Bad replay input reaches the user as one line naming the file, the line and the problem, exit
// code 2; a run cut short is replayed up to its last complete record.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "replay_test_dir.h"
#include "run_cli.h"

namespace lf {
namespace {

namespace fs = std::filesystem;

class ReplayErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::fresh_test_dir();
    fs::copy(fs::path(LF_SOURCE_DIR) / "data" / "golden" / "flat-thesis-normal", dir_ / "run");
    events_ = test::slurp(dir_ / "run" / "events.jsonl");
    config_ = test::slurp(dir_ / "run" / "config.yaml");
  }
  void expect_input_error(const std::string& args, const std::string& must_mention) {
    const auto r = test::run_linefocus(args, dir_.string());
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.stdout_text << r.stderr_text;
    ASSERT_FALSE(r.stderr_text.empty());
    EXPECT_EQ(r.stderr_text.find('\n'), r.stderr_text.size() - 1) << r.stderr_text;
    EXPECT_NE(r.stderr_text.find(must_mention), std::string::npos) << r.stderr_text;
  }
  // The text with line `line` (1-based) replaced.
  static std::string with_line(const std::string& text, int line, const std::string& replacement) {
    std::size_t start = 0;
    for (int i = 1; i < line; ++i) start = text.find('\n', start) + 1;
    const std::size_t end = text.find('\n', start);
    return text.substr(0, start) + replacement + text.substr(end);
  }
  // config.yaml with the deadband line's value replaced by `value` (the line is the golden run's).
  std::string config_with_deadband(const std::string& value) const {
    std::string text = config_;
    const std::size_t at = text.find(kDeadband);
    if (at == std::string::npos) {
      ADD_FAILURE() << "no '" << kDeadband << "' in config.yaml";
    } else {
      text.replace(at, std::string(kDeadband).size(), "deadband_mm: " + value);
    }
    return text;
  }
  static constexpr const char* kDeadband = "deadband_mm: 0.5";
  fs::path dir_;
  std::string events_, config_;
};

TEST_F(ReplayErrors, AGarbledLineIsNamed) {
  test::write_file(dir_ / "run" / "events.jsonl",
                   with_line(events_, 10, "{\"n\":9,\"in\":{\"type\":\"axis\",\"ax"));
  expect_input_error("replay run", "run/events.jsonl:10: column");
}

TEST_F(ReplayErrors, AWrongValueIsNamed) {
  const std::size_t l = events_.find("\"pos\":");
  ASSERT_NE(l, std::string::npos);
  std::string bad = events_;
  bad.replace(l, 6, "\"pos\":\"x\",\"old\":");
  test::write_file(dir_ / "run" / "events.jsonl", bad);
  expect_input_error("replay run", "run/events.jsonl:1: in.pos: expected a whole number");
}

TEST_F(ReplayErrors, AStagePositionBeyond32BitsIsNamed) {
  // XIMC and Zaber report 32-bit positions; 2^31 is one count past what any of them can say.
  const std::size_t l = events_.find("\"pos\":");
  ASSERT_NE(l, std::string::npos);
  const std::size_t end = events_.find(',', l);
  for (const char* pos : {"2147483648", "-9223372036854775808"}) {
    std::string bad = events_;
    bad.replace(l, end - l, std::string("\"pos\":") + pos);
    test::write_file(dir_ / "run" / "events.jsonl", bad);
    expect_input_error("replay run", std::string("run/events.jsonl:1: in.pos: ") + pos +
                                         " counts is outside the 32-bit range");
  }
}

TEST_F(ReplayErrors, ATruncatedFinalRecordIsReportedAndTheRestReplayed) {
  const std::size_t n = test::count_lines(events_);
  test::write_file(dir_ / "run" / "events.jsonl", events_.substr(0, events_.size() - 30));
  const auto r = test::run_linefocus("replay run", dir_.string());
  EXPECT_EQ(r.exit_code, 0) << r.stdout_text << r.stderr_text;
  EXPECT_NE(r.stderr_text.find("events.jsonl:" + std::to_string(n) + ": truncated final record"),
            std::string::npos)
      << r.stderr_text;
  const std::string rest = std::to_string(n - 1);
  EXPECT_NE(r.stdout_text.find(rest + "/" + rest + " outputs identical"), std::string::npos)
      << r.stdout_text;
}

TEST_F(ReplayErrors, AChangedRecordIsTheFirstDivergence) {
  // A recorded output that the controller would not give: exit 1, the index and both outputs.
  const std::size_t at = events_.find("\"wake_at\":");
  ASSERT_NE(at, std::string::npos);
  std::string changed = events_;
  changed.replace(at, 10, "\"wake_at\":1");
  test::write_file(dir_ / "run" / "events.jsonl", changed);
  const auto r = test::run_linefocus("replay run", dir_.string());
  EXPECT_EQ(r.exit_code, 1) << r.stdout_text << r.stderr_text;
  EXPECT_NE(r.stdout_text.find("first divergence at input 3, t = 0.000000 s"), std::string::npos)
      << r.stdout_text;
  EXPECT_NE(r.stdout_text.find("expected  {\"state\":\"prerun\",\"wake_at\":1"), std::string::npos)
      << r.stdout_text;
}

TEST_F(ReplayErrors, AnUnknownConfigKeyIsNamedWithItsLine) {
  test::write_file(dir_ / "run" / "config.yaml", config_ + "colour_of_the_sky: 3\n");
  const int last_line = static_cast<int>(test::count_lines(config_)) + 1;
  expect_input_error("replay run",
                     "run/config.yaml:" + std::to_string(last_line) + ": colour_of_the_sky");
}

TEST_F(ReplayErrors, ABadConfigValueIsNamed) {
  test::write_file(dir_ / "run" / "config.yaml", config_with_deadband("lots"));
  expect_input_error("replay run", "controller.deadband_mm='lots': not a number");
  test::write_file(dir_ / "run" / "config.yaml", config_ + "speed: normal\n");
  expect_input_error("replay run", "speed: duplicate key");
}

TEST_F(ReplayErrors, UsageErrors) {
  expect_input_error("replay nowhere", "nowhere: neither a run folder");
  expect_input_error("replay run --fit", "--fit is for thesis logs");
  expect_input_error("replay run --colour", "unknown option --colour");
  expect_input_error("replay run --set controller.refocus_period=2", "controller.refocus_period");
  expect_input_error("replay --to-scene run", "--to-scene needs -o");
  expect_input_error("replay", "replay needs a run folder");
  expect_input_error(std::string("replay '") + LF_SOURCE_DIR + "/data/thesis-logs' --set a=1",
                     "--set is for run folders");
}

// The `"t":<ns>` of a record, and the record with it replaced.
std::int64_t time_in(const std::string& line) {
  const std::size_t at = line.find("\"t\":");
  return std::stoll(line.substr(at + 4));
}
std::string with_time(const std::string& line, std::int64_t t) {
  const std::size_t at = line.find("\"t\":") + 4;
  const std::size_t end = line.find_first_not_of("-0123456789", at);
  return line.substr(0, at) + std::to_string(t) + line.substr(end);
}
std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) out.push_back(l);
  return out;
}

TEST_F(ReplayErrors, TimeGoingBackwardsIsNamed) {
  // The second timer tick stamped before the first: the harness's clock never runs backwards.
  const auto lines = lines_of(events_);
  int first = 0, second = 0;
  for (int i = 0; i < static_cast<int>(lines.size()) && !second; ++i) {
    if (lines[i].find("\"type\":\"tick\"") == std::string::npos) continue;
    (first ? second : first) = i + 1;
  }
  ASSERT_GT(second, 0);
  const std::int64_t earlier = time_in(lines[first - 1]) - 1;
  test::write_file(dir_ / "run" / "events.jsonl",
                   with_line(events_, second, with_time(lines[second - 1], earlier)));
  expect_input_error("replay run", "run/events.jsonl:" + std::to_string(second) + ": in.t: ");
  expect_input_error("replay run", "is before the previous tick or operator request's");
  // INT64_MAX nanoseconds: 292 years after the run started.
  test::write_file(dir_ / "run" / "events.jsonl",
                   with_line(events_, second, with_time(lines[second - 1], INT64_MAX)));
  expect_input_error("replay run", "run/events.jsonl:" + std::to_string(second) +
                                       ": in.t: 9223372036.85 s is not a time of a run");
}

TEST_F(ReplayErrors, ALaserSampleMeasuredAfterItArrivedIsNamed) {
  const auto lines = lines_of(events_);
  int laser = 0;
  for (int i = 0; i < static_cast<int>(lines.size()) && !laser; ++i) {
    if (lines[i].find("\"status\":\"valid\"") != std::string::npos) laser = i + 1;
  }
  ASSERT_GT(laser, 0);
  const std::string& l = lines[laser - 1];
  test::write_file(dir_ / "run" / "events.jsonl",
                   with_line(events_, laser, with_time(l, time_in(l) + 1000000)));
  expect_input_error("replay run", "run/events.jsonl:" + std::to_string(laser) + ": in.t: ");
  expect_input_error("replay run", "after the sample arrived");
}

TEST_F(ReplayErrors, AQuotedNumberOrASecondDocumentInTheConfigIsNamed) {
  test::write_file(dir_ / "run" / "config.yaml", config_with_deadband("\"0.5\""));
  const std::string before = config_.substr(0, config_.find(kDeadband));
  const int line = static_cast<int>(test::count_lines(before)) + 1;
  expect_input_error("replay run", "run/config.yaml:" + std::to_string(line) +
                                       ": controller.deadband_mm: not a number: '0.5' is quoted");
  test::write_file(dir_ / "run" / "config.yaml", config_ + "---\nspeed: high\n");
  const int second = static_cast<int>(test::count_lines(config_)) + 2;
  expect_input_error("replay run",
                     "run/config.yaml:" + std::to_string(second) + ": a second YAML document");
}

TEST_F(ReplayErrors, ConfigKeysThatContradictEachOtherAreNamed) {
  expect_input_error("replay run --set controller.z_low_counts=2000000",
                     "run/config.yaml with --set: controller.z_low_counts (2000000) must be below");
  std::string low = config_;
  const std::size_t at = low.find("z_low_counts: ");
  ASSERT_NE(at, std::string::npos);
  low = low.substr(0, at + 14) + "9" + low.substr(at + 14);  // 9921950 > z_high_counts
  test::write_file(dir_ / "run" / "config.yaml", low);
  expect_input_error("replay run", "run/config.yaml: controller.z_low_counts (9");
}

TEST_F(ReplayErrors, ToSceneRefusesARunWhoseSceneWouldNotLoad) {
  // A valid laser reading of 1e300 mm half-way through the scan: no scene holds that height.
  // Nothing is written.
  const auto lines = lines_of(events_);
  int laser = 0;
  for (int i = static_cast<int>(lines.size()) / 2; i < static_cast<int>(lines.size()); ++i) {
    if (lines[i].find("\"status\":\"valid\"") != std::string::npos) {
      laser = i + 1;
      break;
    }
  }
  ASSERT_GT(laser, 0);
  std::string l = lines[laser - 1];
  const std::size_t at = l.find("\"mm\":") + 5;
  l.replace(at, l.find(',', at) - at, "1e300");
  test::write_file(dir_ / "run" / "events.jsonl", with_line(events_, laser, l));
  expect_input_error("replay --to-scene run -o out/scene.yaml",
                     "run: the scene rebuilt from this run would not load");
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

class ThesisLogErrors : public ReplayErrors {
 protected:
  void SetUp() override {
    ReplayErrors::SetUp();
    fs::create_directories(dir_ / "logs");
    for (const char* f : {"arm_normal_calibration.csv", "arm_normal_refocus.csv"}) {
      fs::copy(fs::path(LF_SOURCE_DIR) / "data" / "thesis-logs" / f, dir_ / "logs" / f);
    }
    calibration_ = test::slurp(dir_ / "logs" / "arm_normal_calibration.csv");
    refocus_ = test::slurp(dir_ / "logs" / "arm_normal_refocus.csv");
  }
  void write_calibration(const std::string& text) {
    test::write_file(dir_ / "logs" / "arm_normal_calibration.csv", text);
  }
  std::string calibration_, refocus_;
};

TEST_F(ThesisLogErrors, ValuesOutsideWhatTheRigCanLogAreNamed) {
  // Row 2 (line 3): 2,173.846,1015644,2326,
  ASSERT_NE(calibration_.find("\n2,173.846,1015644,2326,"), std::string::npos);
  write_calibration(with_line(calibration_, 3, "2,173.846,1015644,-1,"));
  expect_input_error("replay logs",
                     "logs/arm_normal_calibration.csv:3: raw_count: -1 is out of "
                     "range, must be 40 to 4055");
  write_calibration(with_line(calibration_, 3, "2,173.846,-1015644,2326,"));
  expect_input_error("replay logs", "logs/arm_normal_calibration.csv:3: zstage_steps: -1015644");
  // The printed distance is the raw count's: 173.9 is no count's.
  write_calibration(with_line(calibration_, 3, "2,173.9,1015644,2326,"));
  expect_input_error("replay logs",
                     "logs/arm_normal_calibration.csv:3: displacement_mm: 173.9 "
                     "is not the distance of raw_count 2326");
  write_calibration(with_line(calibration_, 3, "5,173.846,1015644,2326,"));
  expect_input_error("replay logs", "logs/arm_normal_calibration.csv:3: index: 5 after 1");
}

TEST_F(ThesisLogErrors, AHeaderOnlyFileIsAnErrorWhicheverItIs) {
  const std::string header = refocus_.substr(0, refocus_.find('\n') + 1);
  test::write_file(dir_ / "logs" / "arm_normal_refocus.csv", header);
  expect_input_error("replay logs", "logs/arm_normal_refocus.csv: no rows");
  test::write_file(dir_ / "logs" / "arm_normal_refocus.csv", refocus_);
  write_calibration(calibration_.substr(0, calibration_.find('\n') + 1));
  expect_input_error("replay logs", "logs/arm_normal_calibration.csv: no rows");
}

TEST_F(ThesisLogErrors, TooFewReadingsForStepsPerMmAreSaidSo) {
  const auto lines = lines_of(calibration_);
  write_calibration(lines[0] + "\n" + lines[1] + "\n");
  expect_input_error("replay logs",
                     "logs/arm_normal_calibration.csv: a single row: the "
                     "pre-run's Z steps per mm need at least two");
  // Two rows, the second above the first: the thesis stores only the first, and has no
  // steps per mm of its own (its -1).
  write_calibration(lines[0] + "\n1,173.846,1015644,2326,\n2,174.095,1015291,2331,\n");
  const auto r = test::run_linefocus("replay logs", dir_.string());
  EXPECT_EQ(r.exit_code, 0) << r.stdout_text << r.stderr_text;
  EXPECT_NE(r.stdout_text.find("its own rows give none: 1 of its 2 readings stored"),
            std::string::npos)
      << r.stdout_text;
  EXPECT_EQ(r.stdout_text.find("give -1"), std::string::npos) << r.stdout_text;
  EXPECT_NE(r.stdout_text.find("arm_normal             -        none "), std::string::npos)
      << r.stdout_text;
}

TEST_F(ThesisLogErrors, AByteOrderMarkIsNotPartOfTheHeader) {
  const auto plain = test::run_linefocus("replay logs", dir_.string());
  ASSERT_EQ(plain.exit_code, 0) << plain.stderr_text;
  write_calibration("\xEF\xBB\xBF" + calibration_);
  test::write_file(dir_ / "logs" / "arm_normal_refocus.csv", "\xEF\xBB\xBF" + refocus_);
  const auto bom = test::run_linefocus("replay logs", dir_.string());
  EXPECT_EQ(bom.exit_code, 0) << bom.stderr_text;
  EXPECT_EQ(bom.stdout_text, plain.stdout_text);
}

}  // namespace
}  // namespace lf

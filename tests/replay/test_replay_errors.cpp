// Bad replay input reaches the user as one line naming the file, the line and the problem, exit
// code 2; a run cut short is replayed up to its last complete record.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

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
  std::string bad = config_;
  const std::size_t at = bad.find("deadband_mm: 0.5");
  ASSERT_NE(at, std::string::npos);
  bad.replace(at, 16, "deadband_mm: lots");
  test::write_file(dir_ / "run" / "config.yaml", bad);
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

}  // namespace
}  // namespace lf

// Bad input reaches the user as one line naming the problem, exit code 2, and no run folder that
// looks complete.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "run_cli.h"

namespace lf {
namespace {

namespace fs = std::filesystem;

class CliErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(LF_BINARY_DIR) / "test-work" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void expect_input_error(const std::string& args, const std::string& must_mention) {
    const auto r = test::run_linefocus(args + " --out run", dir_.string());
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.stderr_text;
    // One line, naming the problem.
    ASSERT_FALSE(r.stderr_text.empty());
    EXPECT_EQ(r.stderr_text.find('\n'), r.stderr_text.size() - 1) << r.stderr_text;
    EXPECT_NE(r.stderr_text.find(must_mention), std::string::npos) << r.stderr_text;
    EXPECT_FALSE(fs::exists(dir_ / "run" / "metrics.yaml"));
    EXPECT_FALSE(fs::exists(dir_ / "run"));
    EXPECT_FALSE(fs::exists(dir_ / "run.partial"));
  }
  void write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
  }
  fs::path dir_;
};

TEST_F(CliErrors, MissingSceneFile) { expect_input_error("scan nosuch.yaml", "nosuch.yaml"); }

TEST_F(CliErrors, MalformedYaml) {
  write("bad.yaml", "description: [unclosed\nheight: {\n");
  expect_input_error("scan bad.yaml", "bad.yaml");
}

TEST_F(CliErrors, UnknownKeyInScene) {
  std::ifstream in(std::string(LF_SOURCE_DIR) + "/scenes/flat.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  write("extra.yaml", ss.str() + "colour_of_the_sky: blue\n");
  expect_input_error("scan extra.yaml", "colour_of_the_sky");
}

TEST_F(CliErrors, UnknownSpeed) { expect_input_error("scan --speed fast --no-cube", "fast"); }

TEST_F(CliErrors, UnknownSetKey) {
  expect_input_error("scan --no-cube --set controller.refocus_period=2", "controller.refocus_period");
}

TEST_F(CliErrors, OutOfRangeSetValue) {
  expect_input_error("scan --no-cube --set controller.refocus_period_mm=-1",
                     "controller.refocus_period_mm");
}

TEST_F(CliErrors, NotANumber) {
  expect_input_error("scan --no-cube --set controller.deadband_mm=abc", "not a number");
}

TEST_F(CliErrors, UnknownController) {
  expect_input_error("scan --no-cube --controller clairvoyant", "clairvoyant");
}

TEST_F(CliErrors, TheOraclesNeedTheSimulator) {
  // Both read the twin's ground truth, which a real rig has not.
  expect_input_error("rig --emulate scan --controller oracle", "simulator's ground truth");
  expect_input_error("rig --emulate scan --controller oracle-lookahead", "oracle-lookahead");
  // And the vibration rule is theirs, not a policy's.
  expect_input_error("scan --no-cube --controller planned --no-vibration-artifacts", "oracles");
}

TEST_F(CliErrors, AnUnknownControllerListsEveryOneTheSimulatorRuns) {
  // The oracles are not controller policies, but a scan runs them all the same.
  expect_input_error("scan --no-cube --controller plannned", "plannned");
  expect_input_error("scan --no-cube --controller plannned", "pause-and-adjust, oracle, oracle-");
}

TEST_F(CliErrors, UnknownCommandAndOption) {
  auto r = test::run_linefocus("frobnicate", dir_.string());
  EXPECT_EQ(r.exit_code, 2);
  r = test::run_linefocus("scan --colour", dir_.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.stderr_text.find("--colour"), std::string::npos);
}

TEST_F(CliErrors, HelpExplainsEveryOption) {
  const auto r = test::run_linefocus("scan --help", dir_.string());
  EXPECT_EQ(r.exit_code, 0);
  for (const char* opt : {"--controller", "--speed", "--seed", "--set", "--out", "--no-cube"}) {
    EXPECT_NE(r.stdout_text.find(opt), std::string::npos) << opt;
  }
}

}  // namespace
}  // namespace lf

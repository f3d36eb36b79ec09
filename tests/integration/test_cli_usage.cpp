// Every command's usage errors are one line on stderr naming the option and the value, exit code
// 2, and nothing written; every command's --help starts with an example and explains itself.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "run_cli.h"

namespace lf {
namespace {

namespace fs = std::filesystem;

const std::string kFlat = std::string(LF_SOURCE_DIR) + "/scenes/flat.yaml";

// Each command as typed before its options, and the words its examples start with.
const std::vector<std::string> kCommands = {
    "scan",  "compare", "sweep", "regress",  "fidelity", "calibrate",     "replay",
    "focus", "passive", "rig",   "rig scan", "rig jog",  "rig cube-lines"};

class CliUsage : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(LF_BINARY_DIR) / "test-work" / "cli-usage" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  /// Exit 2, one line on stderr holding every part, nothing on stdout and nothing written.
  void expect_usage_error(const std::string& args, std::initializer_list<std::string> parts) {
    const auto r = test::run_linefocus(args, dir_.string());
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.stdout_text << r.stderr_text;
    ASSERT_FALSE(r.stderr_text.empty()) << args;
    EXPECT_EQ(r.stderr_text.find('\n'), r.stderr_text.size() - 1) << args << "\n" << r.stderr_text;
    EXPECT_EQ(r.stderr_text.rfind("linefocus: error: ", 0), 0u) << r.stderr_text;
    for (const auto& part : parts) {
      EXPECT_NE(r.stderr_text.find(part), std::string::npos) << args << "\n" << r.stderr_text;
    }
    EXPECT_TRUE(r.stdout_text.empty()) << args << "\n" << r.stdout_text;
    for (const auto& entry : fs::directory_iterator(dir_)) {
      const std::string name = entry.path().filename().string();
      EXPECT_TRUE(name == ".stdout" || name == ".stderr") << args << " left " << name;
    }
  }
  fs::path dir_;
};

TEST_F(CliUsage, AnUnknownOptionIsNamedByEveryCommand) {
  for (const std::string& command : std::vector<std::string>{
           "scan", "compare " + kFlat, "sweep " + kFlat, "regress", "fidelity", "calibrate x-steps",
           "replay run", "focus", "passive " + kFlat, "rig --emulate scan",
           "rig --emulate jog z --by 1", "rig cube-lines run"}) {
    expect_usage_error(command + " --colour red", {"unknown option --colour"});
  }
  expect_usage_error("--colour", {"unknown option --colour"});
  expect_usage_error("rig --colour scan", {"unknown option --colour"});
  // The same with the value joined on: it is the option that is unknown.
  expect_usage_error("scan --colour=red", {"unknown option --colour=red"});
}

TEST_F(CliUsage, AnUnknownCommandOrAnArgumentTooManyIsNamed) {
  expect_usage_error("frobnicate", {"unknown command 'frobnicate'"});
  expect_usage_error("rig --emulate frobnicate", {"rig: unknown command 'frobnicate'"});
  expect_usage_error("scan " + kFlat + " " + kFlat + " --no-cube",
                     {"unexpected argument " + kFlat, "linefocus scan [SCENE.yaml]"});
  expect_usage_error("fidelity extra", {"unexpected argument extra"});
}

TEST_F(CliUsage, ACommandOfManyScenesTakesEveryOne) {
  // Scenes before and after the options: each one is swept (the default point and 0.25 mm).
  const std::string lego = std::string(LF_SOURCE_DIR) + "/scenes/lego.yaml";
  const auto r = test::run_linefocus(
      "sweep " + kFlat + " --vary controller.deadband_mm=0.25 " + lego + " --out sw",
      dir_.string());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  EXPECT_NE(r.stdout_text.find("sweep: 4 runs"), std::string::npos) << r.stdout_text;
  EXPECT_NE(r.stdout_text.find("  flat normal:"), std::string::npos) << r.stdout_text;
  EXPECT_NE(r.stdout_text.find("  lego normal:"), std::string::npos) << r.stdout_text;
  fs::remove_all(dir_ / "sw");
  expect_usage_error("compare " + kFlat + " " + lego + " missing.yaml",
                     {"scene missing.yaml: no such file"});
}

TEST_F(CliUsage, EverySeedParsesTheSameWay) {
  for (const std::string& command :
       std::vector<std::string>{"scan --no-cube", "calibrate x-steps --no-save", "focus",
                                "passive " + kFlat, "rig --emulate scan --no-cube"}) {
    for (const char* seed : {"abc", "-3", "1.5", "1e3", "", "99999999999999999999999"}) {
      expect_usage_error(command + " --seed '" + seed + "'",
                         {std::string("--seed ") + seed + ": not a non-negative whole number"});
    }
  }
}

TEST_F(CliUsage, AMissingValueIsNamed) {
  expect_usage_error("scan --no-cube --seed", {"--seed: missing value"});
  expect_usage_error("compare " + kFlat + " --jobs", {"--jobs: missing value"});
  expect_usage_error("replay run -o", {"--out: missing value"});
  expect_usage_error("rig --emulate jog z --by", {"--by: missing value"});
}

TEST_F(CliUsage, NumbersOutOfRangeAreNamedWithTheirValue) {
  expect_usage_error("compare " + kFlat + " --jobs 0", {"--jobs 0: must be a whole number"});
  expect_usage_error("sweep " + kFlat + " --vary controller.deadband_mm=1 --jobs 0",
                     {"--jobs 0: must be a whole number >= 1"});
  expect_usage_error("regress --jobs 0", {"--jobs 0: must be a whole number >= 1"});
  expect_usage_error("regress --jobs two", {"--jobs two: must be a whole number >= 1"});
  expect_usage_error("compare " + kFlat + " --seeds 1001",
                     {"--seeds 1001: must be a whole number"});
  expect_usage_error("focus --lines 2", {"--lines 2: must be a whole number from 3 to 1000"});
  expect_usage_error("passive " + kFlat + " --lines 1.5", {"--lines 1.5"});
  expect_usage_error("passive " + kFlat + " --band 0", {"--band 0"});
  expect_usage_error("focus --pick abc", {"--pick abc: not a number"});
  expect_usage_error("sweep " + kFlat + " --vary controller.deadband_mm=1 --metric sharpness",
                     {"--metric sharpness: unknown metric", "in_dof_track"});
}

TEST_F(CliUsage, AFileNamedOnTheCommandLineMustExist) {
  for (const char* command : {"scan --no-cube", "rig --emulate scan --no-cube"}) {
    expect_usage_error(std::string(command) + " --calibration missing.yaml",
                       {"--calibration missing.yaml: no such file"});
  }
  expect_usage_error("compare " + kFlat + " --calibration missing.yaml",
                     {"--calibration missing.yaml: no such file"});
  for (const char* command : {"scan", "compare", "sweep", "focus", "passive", "calibrate tilt"}) {
    expect_usage_error(std::string(command) + " missing.yaml", {"missing.yaml: no such file"});
  }
  expect_usage_error("rig --config missing.yaml --emulate scan",
                     {"--config missing.yaml: no such file"});
  expect_usage_error("fidelity --scenes missing", {"--scenes missing: no such directory"});
}

TEST_F(CliUsage, EveryHelpStartsWithAnExampleAndFitsTheTerminal) {
  for (const std::string& command : kCommands) {
    const auto r = test::run_linefocus(command + " --help", dir_.string());
    EXPECT_EQ(r.exit_code, 0) << command << "\n" << r.stderr_text;
    EXPECT_TRUE(r.stderr_text.empty()) << command << "\n" << r.stderr_text;
    // "linefocus rig --emulate scan ..." is an example of `rig scan`.
    std::istringstream lines(r.stdout_text);
    std::string first;
    std::getline(lines, first);
    EXPECT_EQ(first.rfind("linefocus " + command.substr(0, command.find(' ')) + " ", 0), 0u)
        << command << " --help starts with: " << first;
    EXPECT_NE(first.find(command.substr(command.rfind(' ') + 1)), std::string::npos) << first;
    EXPECT_NE(r.stdout_text.find("usage: linefocus " + command.substr(0, command.find(' '))),
              std::string::npos)
        << command << "\n"
        << r.stdout_text;
    EXPECT_NE(r.stdout_text.find("-h, --help"), std::string::npos) << command;
    for (std::string line; std::getline(lines, line);) {
      EXPECT_LE(line.size(), 100u) << command << ": " << line;
    }
  }
  EXPECT_EQ(test::run_linefocus("rig scan -h", dir_.string()).exit_code, 0);
}

TEST_F(CliUsage, TheHelpListsEveryCommandOnOneLine) {
  const auto r = test::run_linefocus("--help", dir_.string());
  EXPECT_EQ(r.exit_code, 0);
  const std::string& help = r.stdout_text;
  const std::size_t list = help.find("\ncommands:\n");
  ASSERT_NE(list, std::string::npos) << help;
  std::istringstream lines(help.substr(list + 11));
  std::vector<std::string> listed;
  for (std::string line; std::getline(lines, line) && !line.empty();) {
    ASSERT_EQ(line.rfind("  ", 0), 0u) << "not a command's line of its own: " << line;
    ASSERT_NE(line[2], ' ') << "a command's second line: " << line;
    listed.push_back(line.substr(2, line.find_first_of(" ", 2) - 2));
  }
  EXPECT_EQ(listed, (std::vector<std::string>{"scan", "compare", "sweep", "regress", "fidelity",
                                              "calibrate", "replay", "focus", "passive", "rig"}));
  EXPECT_EQ(test::run_linefocus("help", dir_.string()).stdout_text, help);
  // No command at all: the same help, as a usage error.
  const auto none = test::run_linefocus("", dir_.string());
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_EQ(none.stdout_text, help);
  EXPECT_EQ(test::run_linefocus("--version", dir_.string()).stdout_text, "linefocus 0.1.0\n");
}

TEST_F(CliUsage, TheHelpSaysWhatTheDefaultsAndNamesAre) {
  // focus sweeps a wider window than the thesis's, which passive keeps: each says its own.
  const auto focus = test::run_linefocus("focus --help", dir_.string());
  EXPECT_NE(focus.stdout_text.find("(default 400:1200)"), std::string::npos) << focus.stdout_text;
  EXPECT_EQ(focus.stdout_text.find("700:900"), std::string::npos) << focus.stdout_text;
  const auto passive = test::run_linefocus("passive --help", dir_.string());
  EXPECT_NE(passive.stdout_text.find("(default 700:900)"), std::string::npos)
      << passive.stdout_text;
  // --metric lists the metrics it takes.
  const auto sweep = test::run_linefocus("sweep --help", dir_.string());
  for (const char* metric : {"in_dof_track", "rms_defocus_mm", "sharpness_ratio", "pause_time_s"}) {
    EXPECT_NE(sweep.stdout_text.find(metric), std::string::npos) << metric;
  }
  const auto scan = test::run_linefocus("scan --help", dir_.string());
  for (const char* shown : {"(default thesis)", "(default normal)", "(default 1)", "--help-keys",
                            "--initial-focus", "--plots", "--calibration FILE", "--force"}) {
    EXPECT_NE(scan.stdout_text.find(shown), std::string::npos) << shown;
  }
}

}  // namespace
}  // namespace lf

// The config keys as the user meets them: --help-keys lists exactly the keys config.yaml records,
// in the same order, and every one of them takes, through --set, the value config.yaml wrote.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "run_cli.h"

namespace lf {
namespace {

namespace fs = std::filesystem;

const std::string kFlat = std::string(LF_SOURCE_DIR) + "/scenes/flat.yaml";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The dotted keys config.yaml nests ("camera:" then "  pixels: 1600" is camera.pixels) with their
/// values, in file order; the top-level scalars (scene, speed, ...) are not keys --set takes.
std::vector<std::pair<std::string, std::string>> nested_values(const std::string& yaml) {
  std::vector<std::pair<std::string, std::string>> out;
  std::vector<std::string> path;  // the maps the line is in
  std::istringstream in(yaml);
  for (std::string line; std::getline(in, line);) {
    const auto indent = line.find_first_not_of(' ');
    const auto colon = line.find(':');
    if (indent == std::string::npos || colon == std::string::npos) continue;
    path.resize(indent / 2);
    const std::string name = line.substr(indent, colon - indent);
    const std::string value = colon + 1 < line.size() ? line.substr(colon + 2) : "";
    if (value.empty()) {
      path.push_back(name);
      continue;
    }
    if (path.empty()) continue;
    std::string key;
    for (const auto& p : path) key += p + ".";
    out.emplace_back(key + name, value);
  }
  return out;
}

/// The keys --help-keys lists with a numeric range ("camera.pixels  (>= 1, <= 16384)  ...").
std::vector<std::string> help_keys(const std::string& text) {
  std::vector<std::string> keys;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const auto gap = line.find("  (>");
    if (gap != std::string::npos) keys.push_back(line.substr(0, gap));
  }
  return keys;
}

class ConfigKeys : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(LF_BINARY_DIR) / "test-work" / "config-keys" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  /// config.yaml of a flat-scene scan with extra arguments.
  std::string scan_config(const std::string& name, const std::string& args) {
    const auto r = test::run_linefocus(
        "scan " + kFlat + " --no-cube --calibration none --out " + name + " " + args,
        dir_.string());
    EXPECT_EQ(r.exit_code, 0) << r.stderr_text;
    return slurp(dir_ / name / "config.yaml");
  }
  fs::path dir_;
};

TEST_F(ConfigKeys, HelpKeysListsTheKeysConfigYamlRecordsInItsOrder) {
  const auto r = test::run_linefocus("scan --help-keys", dir_.string());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  const auto listed = help_keys(r.stdout_text);
  std::vector<std::string> recorded;
  for (const auto& [key, value] : nested_values(scan_config("run", ""))) recorded.push_back(key);
  ASSERT_GT(listed.size(), 100u) << r.stdout_text;
  EXPECT_EQ(listed, recorded);
  // The keys built from parts: both stages' and every Z speed setting's.
  for (const char* key : {"rig.x.counts_per_mm", "rig.z.microstep_max_setting",
                          "calibration.z_speed.setting_100_counts_per_s",
                          "calibration.z_speed.setting_1000_counts_per_s"}) {
    EXPECT_NE(std::find(listed.begin(), listed.end(), key), listed.end()) << key;
  }
}

TEST_F(ConfigKeys, EveryKeyTakesTheValueConfigYamlWroteForIt) {
  const std::string first = scan_config("first", "");
  std::string sets;
  for (const auto& [key, value] : nested_values(first)) sets += " --set " + key + "=" + value;
  EXPECT_EQ(scan_config("again", sets), first);
}

}  // namespace
}  // namespace lf

// The run folder: files present, cube consistent with its header, byte-identical reruns.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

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

TEST(RunFolder, SameSeedGivesByteIdenticalOutputs) {
  const auto dir = work_dir("determinism");
  for (const char* out : {"a", "b"}) {
    const auto r = test::run_linefocus(
        std::string("scan ") + LF_SOURCE_DIR + "/scenes/lego.yaml --no-cube --seed 3 --out " + out,
        dir.string());
    ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  }
  for (const char* f : {"lines.csv", "refocus.csv", "metrics.yaml", "events.jsonl", "prerun.yaml",
                        "config.yaml"}) {
    const std::string a = slurp(dir / "a" / f), b = slurp(dir / "b" / f);
    EXPECT_FALSE(a.empty()) << f;
    EXPECT_EQ(a, b) << f << " differs between two runs with the same seed";
  }
}

std::map<std::string, std::string> parse_envi_header(const std::string& text) {
  std::map<std::string, std::string> kv;
  std::istringstream in(text);
  std::string line, pending_key, pending;
  while (std::getline(in, line)) {
    if (!pending_key.empty()) {
      pending += line;
      if (line.find('}') != std::string::npos) {
        kv[pending_key] = pending;
        pending_key.clear();
      }
      continue;
    }
    const auto eq = line.find('=');
    if (eq == std::string::npos) continue;
    auto trim = [](std::string s) {
      s.erase(0, s.find_first_not_of(" \t"));
      s.erase(s.find_last_not_of(" \t\r") + 1);
      return s;
    };
    const std::string key = trim(line.substr(0, eq)), value = trim(line.substr(eq + 1));
    if (value.find('{') != std::string::npos && value.find('}') == std::string::npos) {
      pending_key = key;
      pending = value;
    } else {
      kv[key] = value;
    }
  }
  return kv;
}

TEST(RunFolder, CubeMatchesItsHeaderAndHasContent) {
  const auto dir = work_dir("cube");
  const auto r = test::run_linefocus(std::string("scan ") + LF_SOURCE_DIR +
                                         "/scenes/lego.yaml --set camera.pixels=160 "
                                         "--set camera.bands=12 --out run",
                                     dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  const fs::path run = dir / "run";
  for (const char* f : {"config.yaml", "events.jsonl", "lines.csv", "refocus.csv", "prerun.yaml",
                        "metrics.yaml", "cube.hdr", "cube.raw", "quicklook.png"}) {
    EXPECT_TRUE(fs::exists(run / f)) << f;
  }
  EXPECT_FALSE(fs::exists(dir / "run.partial"));
  const auto hdr = parse_envi_header(slurp(run / "cube.hdr"));
  ASSERT_EQ(hdr.at("samples"), "160");
  ASSERT_EQ(hdr.at("bands"), "12");
  EXPECT_EQ(hdr.at("interleave"), "bil");
  EXPECT_EQ(hdr.at("data type"), "12");
  const long lines = std::stol(hdr.at("lines"));
  // One cube line per lines.csv row.
  const std::string csv = slurp(run / "lines.csv");
  const long csv_rows = static_cast<long>(std::count(csv.begin(), csv.end(), '\n')) - 1;
  EXPECT_EQ(lines, csv_rows);
  const std::string raw = slurp(run / "cube.raw");
  ASSERT_EQ(raw.size(), static_cast<std::size_t>(lines) * 160 * 12 * 2);
  std::uint16_t lo = 65535, hi = 0;
  for (std::size_t i = 0; i + 1 < raw.size(); i += 2) {
    const auto v = static_cast<std::uint16_t>(static_cast<unsigned char>(raw[i]) |
                                              (static_cast<unsigned char>(raw[i + 1]) << 8));
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  EXPECT_LT(lo + 100, hi) << "cube values are (nearly) constant";
}

// One default for every scan, a scene file's as the built-in run's: 40 of the 160 bands, unless
// --set camera.bands says otherwise, and a note on stderr that says so.
TEST(RunFolder, EveryScanRendersFortyBandsUnlessToldOtherwise) {
  const auto dir = work_dir("bands");
  const std::string scan = std::string("scan ") + LF_SOURCE_DIR +
                           "/scenes/flat.yaml --set camera.pixels=64 --calibration none ";
  auto r = test::run_linefocus(scan + "--out forty", dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  EXPECT_EQ(parse_envi_header(slurp(dir / "forty" / "cube.hdr")).at("bands"), "40");
  EXPECT_NE(r.stderr_text.find("40 of the camera's 160 bands"), std::string::npos)
      << r.stderr_text;
  r = test::run_linefocus(scan + "--set camera.bands=160 --out all", dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  EXPECT_EQ(parse_envi_header(slurp(dir / "all" / "cube.hdr")).at("bands"), "160");
  EXPECT_EQ(r.stderr_text.find("of the camera's 160 bands"), std::string::npos) << r.stderr_text;
}

// The twin's X travel ends 245 mm from the start in the scan's direction (rig_config.cpp), where
// its limit switch closes: a 300 mm scan ends there at once, named, with the partial run kept,
// instead of standing at the switch until the simulation's time limit.
TEST(RunFolder, AScanLongerThanTheXTravelEndsAtTheLimitSwitch) {
  const auto dir = work_dir("x-limit");
  const auto r = test::run_linefocus(std::string("scan ") + LF_SOURCE_DIR +
                                         "/scenes/flat.yaml --no-cube "
                                         "--set controller.scan_length_mm=300 --out run",
                                     dir.string());
  EXPECT_EQ(r.exit_code, 1) << r.stderr_text;
  EXPECT_NE(r.stderr_text.find("X reached its limit switch at the low-count end"),
            std::string::npos)
      << r.stderr_text;
  EXPECT_NE(r.stderr_text.find("245."), std::string::npos) << r.stderr_text;
  EXPECT_EQ(r.stderr_text.find("time limit"), std::string::npos) << r.stderr_text;
  EXPECT_TRUE(fs::exists(dir / "run.partial" / "events.jsonl"));
  EXPECT_FALSE(fs::exists(dir / "run"));
}

}  // namespace
}  // namespace lf

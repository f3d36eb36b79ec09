// Sweeps and regression runs through the command line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "run_cli.h"

namespace lf {
namespace {

namespace fs = std::filesystem;

fs::path work_dir(const std::string& name) {
  const fs::path d = fs::path(LF_BINARY_DIR) / "test-work" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const std::string kLego = std::string(LF_SOURCE_DIR) + "/scenes/lego.yaml";

TEST(Sweep, SameCommandSameFile) {
  const auto dir = work_dir("sweep-determinism");
  const std::string cmd = "sweep " + kLego +
                          " --vary controller.refocus_period_mm=2,3 --vary "
                          "controller.deadband_mm=0.25 --speeds normal,high --seeds 2 --out ";
  for (const char* out : {"a", "b"}) {
    const auto r = test::run_linefocus(cmd + out, dir.string());
    ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
    EXPECT_NE(r.stdout_text.find("lego normal:"), std::string::npos) << r.stdout_text;
  }
  const std::string a = slurp(dir / "a" / "sweep.csv");
  EXPECT_EQ(a, slurp(dir / "b" / "sweep.csv"));
  // Header plus (2 grid points + the default point) x 2 speeds.
  EXPECT_EQ(std::count(a.begin(), a.end(), '\n'), 1 + 3 * 2);
}

TEST(Sweep, BadVaryIsAnInputError) {
  const auto dir = work_dir("sweep-errors");
  const std::pair<const char*, const char*> cases[] = {
      {"controller.refocus_period=1:2:0.5", "controller.refocus_period"},
      {"controller.refocus_period_mm=3:1:0.5", "empty range"},
      {"controller.refocus_period_mm=1:3:0", "step"},
      {"controller.refocus_period_mm=1,two", "not a number"},
      {"controller.refocus_period_mm=-1,2", "out of range"},
  };
  for (const auto& [vary, mention] : cases) {
    const auto r = test::run_linefocus("sweep " + kLego + " --vary " + vary, dir.string());
    EXPECT_EQ(r.exit_code, 2) << vary;
    EXPECT_NE(r.stderr_text.find(mention), std::string::npos) << vary << ": " << r.stderr_text;
    EXPECT_EQ(r.stderr_text.find('\n'), r.stderr_text.size() - 1) << r.stderr_text;
  }
}

TEST(Regress, TenTimesTheLaserNoiseRegresses) {
  const auto dir = work_dir("regress-noise");
  const auto r = test::run_linefocus("regress --set rig.laser.noise_mm=0.9 --set "
                                     "rig.laser.correlated_noise_mm=0.25",
                                     dir.string());
  EXPECT_EQ(r.exit_code, 1) << r.stdout_text << r.stderr_text;
  EXPECT_NE(r.stdout_text.find("REGRESSED"), std::string::npos);
  EXPECT_NE(r.stdout_text.find("regressed beyond tolerance"), std::string::npos);
}

}  // namespace
}  // namespace lf

// `linefocus focus` and `linefocus passive` end to end on the twin: the initial focus sweep ends
// near the true focus from either side; the passive measures show the thesis's three findings
// (section 4.2.1): they fall with defocus on tilted wood, spread on flat wood in the order of
// docs/fidelity.md F11, and jump on a contrast change more than the whole tilt moves them.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <regex>
#include <string>
#include <vector>

#include "csv_table.h"
#include "run_cli.h"

namespace lf {
namespace {

namespace fs = std::filesystem;

std::string scene(const std::string& name) {
  // Built from a std::string: "'" + std::string(...) makes GCC 12 warn falsely (-Wrestrict).
  return std::string(1, '\'') + LF_SOURCE_DIR + "/scenes/" + name + "'";
}

fs::path work_dir(const std::string& name) {
  const fs::path dir = fs::path(LF_BINARY_DIR) / "test-work" / ("focus-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// "focal plane  +5.000 mm from true focus at the start, +0.013 mm at the end"
double final_error_mm(const std::string& out) {
  const std::regex re(R"(start, ([-+0-9.]+) mm at the end)");
  std::smatch m;
  if (!std::regex_search(out, m, re)) return std::numeric_limits<double>::infinity();
  return std::stod(m[1]);
}

TEST(InitialFocus, EndsWithinTwoTenthsOfAMillimetreOfFocusFromAboveAndBelow) {
  const fs::path dir = work_dir("sweep");
  for (const std::string s : {"flat.yaml", "tilted_wood.yaml"}) {
    for (const double start_mm : {5.0, -5.0}) {
      const auto r = test::run_linefocus("focus " + scene(s) + " --set rig.focus_offset_mm=" +
                                             std::to_string(start_mm) + " --out curve.csv",
                                         dir.string());
      ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
      const double e = final_error_mm(r.stdout_text);
      EXPECT_LE(std::abs(e), 0.2) << s << " from " << start_mm << " mm:\n" << r.stdout_text;
      // The curve is written: coarse then fine points, truth columns included.
      const auto t = test::read_csv((dir / "curve.csv").string());
      ASSERT_GT(t.rows.size(), 40u);
      EXPECT_EQ(t.rows.front().at("phase"), "coarse");
      EXPECT_EQ(t.rows.back().at("phase"), "fine");
    }
  }
}

TEST(InitialFocus, PickOverridesThePeak) {
  const fs::path dir = work_dir("pick");
  const auto r = test::run_linefocus(
      "focus " + scene("tilted_wood.yaml") + " --set rig.focus_offset_mm=3 --pick -1.0",
      dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  // 1 mm down from 3 mm above focus: 2 mm above (the stage's counts/mm belief is 0.4 % off).
  EXPECT_NEAR(final_error_mm(r.stdout_text), 2.0, 0.05) << r.stdout_text;
  EXPECT_TRUE(fs::exists(dir / "focus_curve.csv"));
}

TEST(InitialFocus, TheSweepLeavesARunFolderThatReplays) {
  const fs::path dir = work_dir("log");
  const auto r = test::run_linefocus(
      "focus " + scene("flat.yaml") + " --set rig.focus_offset_mm=2 --log sweep", dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  std::ifstream in(dir / "sweep" / "events.jsonl");
  std::string line;
  int records = 0, windows = 0;
  while (std::getline(in, line)) {
    ++records;
    windows += line.find("\"type\":\"camera_window\"") != std::string::npos;
  }
  // One camera window per height measured, as the curve has them.
  const auto curve = test::read_csv((dir / "focus_curve.csv").string());
  EXPECT_EQ(windows, static_cast<int>(curve.rows.size()));
  const auto replay = test::run_linefocus("replay sweep", dir.string());
  ASSERT_EQ(replay.exit_code, 0) << replay.stdout_text << replay.stderr_text;
  const std::string n = std::to_string(records);
  EXPECT_NE(replay.stdout_text.find(n + "/" + n + " outputs identical"), std::string::npos)
      << replay.stdout_text;
  EXPECT_NE(replay.stdout_text.find("focus calibration procedure"), std::string::npos);
}

TEST(InitialFocus, AScanFocusesFirstOnTheSameTwinAndBothLogsReplay) {
  const fs::path dir = work_dir("scan");
  const auto r = test::run_linefocus("scan " + scene("flat.yaml") +
                                         " --no-cube --initial-focus --set rig.focus_offset_mm=4 "
                                         "--set controller.scan_length_mm=20 --out run",
                                     dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.stdout_text << r.stderr_text;
  // "focal plane +0.050 mm from the surface, was +4.000 (truth, sim only)": the sweep moved Z,
  // and the scan started there (its config still says where the camera started).
  const std::regex re(R"(focal plane ([-+0-9.]+) mm from the surface, was \+4\.000)");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.stdout_text, m, re)) << r.stdout_text;
  EXPECT_LE(std::abs(std::stod(m[1])), 0.2) << r.stdout_text;
  // Started 4 mm above the table, out of the 2.5 mm depth of field, the flat scan is in focus.
  EXPECT_NE(r.stdout_text.find("in DOF       track 100.0 %"), std::string::npos) << r.stdout_text;
  for (const char* log : {"run", "run/focus"}) {
    const auto replay = test::run_linefocus(std::string("replay ") + log, dir.string());
    ASSERT_EQ(replay.exit_code, 0) << log << "\n" << replay.stdout_text << replay.stderr_text;
    EXPECT_NE(replay.stdout_text.find("outputs identical"), std::string::npos);
  }
}

// Columns of passive.csv by name, NaN rows (window not yet full) dropped.
struct Passive {
  test::CsvTable table;
  std::vector<double> column(const std::string& name) const {
    std::vector<double> out;
    for (const auto& row : table.rows) {
      const double v = std::stod(row.at(name));
      if (!std::isnan(v)) out.push_back(v);
    }
    return out;
  }
  double spread(const std::string& name) const {  // min / max, the thesis's figure 15 number
    const auto v = column(name);
    double lo = v.front(), hi = v.front();
    for (double x : v) {
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
    return lo / hi;
  }
  std::vector<std::string> measures() const {
    std::vector<std::string> out;
    for (const auto& h : table.header) {
      if (h != "line" && h != "x_mm" && h != "surface_mm" && h != "defocus_mm") out.push_back(h);
    }
    return out;
  }
};

Passive run_passive(const std::string& scene_file, const std::string& extra) {
  const fs::path dir = work_dir("passive-" + scene_file + (extra.empty() ? "" : "-compat"));
  const auto r =
      test::run_linefocus("passive " + scene(scene_file) + " --out out " + extra, dir.string());
  EXPECT_EQ(r.exit_code, 0) << r.stderr_text;
  return Passive{test::read_csv((dir / "out" / "passive.csv").string())};
}

double mean(const std::vector<double>& v, std::size_t from, std::size_t to) {
  double s = 0;
  for (std::size_t i = from; i < to; ++i) s += v[i];
  return s / static_cast<double>(to - from);
}

TEST(PassiveFocus, EveryMeasureFallsWithDefocusOnTiltedWood) {
  const Passive p = run_passive("tilted_wood.yaml", "");
  ASSERT_EQ(p.measures().size(), 7u);
  const auto defocus = p.column("defocus_mm");
  for (const auto& m : p.measures()) {
    const auto v = p.column(m);
    ASSERT_GT(v.size(), 600u);
    // The first 50 windows (in focus) against the last 50 (7-8 mm out of focus): normalized
    // variance, mostly the texture's coarse contrast, loses least (about 20 %).
    EXPECT_GT(mean(v, 0, 50), 1.1 * mean(v, v.size() - 50, v.size())) << m;
    // And along the way, not only at the ends: correlated against |defocus| (the first
    // window_lines - 1 rows have no value, so line the two columns up from the end).
    const std::size_t n = v.size(), off = defocus.size() - n;
    double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double x = std::abs(defocus[off + i]), y = v[i];
      sx += x, sy += y, sxx += x * x, syy += y * y, sxy += x * y;
    }
    const double nn = static_cast<double>(n);
    const double corr = (sxy - sx * sy / nn) / std::sqrt((sxx - sx * sx / nn) * (syy - sy * sy / nn));
    EXPECT_LT(corr, -0.5) << m;
  }
}

TEST(PassiveFocus, FlatWoodSpreadsInTheOrderOfF11) {
  // docs/fidelity.md F11: the thesis's prototype (its window and its measures, defects included)
  // varies on flat, in-focus wood with min/max about 30 % (1D), 45 % (Laplacian), 70 % (DWT).
  const Passive p = run_passive("wood_flat.yaml", "--thesis-compat --lines 21 --window 749:950");
  const double g = p.spread("gradient-compat"), l = p.spread("laplacian-compat"),
               d = p.spread("dwt-compat");
  EXPECT_LT(g, l);
  EXPECT_LT(l, d);
  EXPECT_LT(d, 0.95);  // none of them is anywhere near constant
}

TEST(PassiveFocus, APatchMovesEveryMeasureMoreThanTheWholeTilt) {
  const Passive tilt = run_passive("tilted_wood.yaml", "");
  const Passive patch = run_passive("wood_patch.yaml", "");
  for (const auto& m : patch.measures()) {
    EXPECT_LT(patch.spread(m), tilt.spread(m)) << m;
  }
}

}  // namespace
}  // namespace lf

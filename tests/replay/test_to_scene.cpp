// `replay --to-scene`: a simulated LEGO run's laser samples and stage positions rebuilt into a
// scene whose steps match scenes/lego.yaml's 9 and 18 mm, and which scans again.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "lf/sim/scene.h"
#include "replay_test_dir.h"
#include "run_cli.h"

namespace lf {
namespace {

namespace fs = std::filesystem;

double median_height_mm(const sim::Scene& s, double x0_mm, double x1_mm) {
  std::vector<double> h;
  for (double x = x0_mm; x <= x1_mm; x += 0.1) h.push_back(s.height_mm(x, 0.0));
  std::sort(h.begin(), h.end());
  return h[h.size() / 2];
}

TEST(ToScene, RebuildsTheLegoStepsWithinHalfAMillimetre) {
  const fs::path dir = test::fresh_test_dir();
  const std::string lego = std::string("'") + LF_SOURCE_DIR + "/scenes/lego.yaml'";
  auto r = test::run_linefocus("scan " + lego + " --no-cube --out run", dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  r = test::run_linefocus("replay --to-scene run -o scenes/lego_rebuilt.yaml", dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.stdout_text << r.stderr_text;

  const sim::Scene s = sim::load_scene((dir / "scenes" / "lego_rebuilt.yaml").string());
  // scenes/lego.yaml: the table, then steps of 9 mm (x 15-31) and 18 mm (x 31-63) on the track
  // (which runs between the studs). Plateaus sampled clear of the edges.
  const double table_mm = median_height_mm(s, 2, 12);
  EXPECT_NEAR(median_height_mm(s, 18, 28) - table_mm, 9.0, 0.5);
  EXPECT_NEAR(median_height_mm(s, 36, 60) - table_mm, 18.0, 0.5);
  EXPECT_NEAR(median_height_mm(s, 66, 76) - table_mm, 0.0, 0.5);

  // The rebuilt object scans again in closed loop.
  r = test::run_linefocus("scan scenes/lego_rebuilt.yaml --no-cube --out rescan", dir.string());
  EXPECT_EQ(r.exit_code, 0) << r.stdout_text << r.stderr_text;
}

TEST(ToScene, NeedsARunFolder) {
  const fs::path dir = test::fresh_test_dir();
  const auto r = test::run_linefocus("replay --to-scene nowhere -o x.yaml", dir.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.stderr_text.find("nowhere: --to-scene needs a run folder"), std::string::npos)
      << r.stderr_text;
}

}  // namespace
}  // namespace lf

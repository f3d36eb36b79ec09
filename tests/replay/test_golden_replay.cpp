// Replay of our own runs: the golden logs and fresh simulated runs give identical outputs; a
// changed parameter gives a what-if report.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>
#include <vector>

#include "lf/core/scan_controller.h"
#include "lf/log/event_log_reader.h"
#include "lf/runtime/replay_harness.h"
#include "lf/runtime/session.h"
#include "lf/sim/scene.h"
#include "recorded_run.h"
#include "replay_test_dir.h"
#include "run_cli.h"

namespace lf {
namespace {

namespace fs = std::filesystem;

TEST(GoldenReplay, EveryGoldenLogReplaysIdentically) {
  const fs::path dir = test::fresh_test_dir();
  int runs = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(LF_SOURCE_DIR) / "data" / "golden")) {
    if (!entry.is_directory()) continue;
    ++runs;
    const std::size_t n = test::count_lines(test::slurp(entry.path() / "events.jsonl"));
    ASSERT_GT(n, 100u) << entry.path();
    const auto r = test::run_linefocus("replay '" + entry.path().string() + "'", dir.string());
    EXPECT_EQ(r.exit_code, 0) << entry.path() << "\n" << r.stdout_text << r.stderr_text;
    const std::string expected = std::to_string(n) + "/" + std::to_string(n) + " outputs identical";
    EXPECT_NE(r.stdout_text.find(expected), std::string::npos) << r.stdout_text;
  }
  EXPECT_GE(runs, 5);
}

// The invariant in process, for every policy: record a run, replay it, nothing differs.
TEST(GoldenReplay, ASimulatedRunReplaysIdenticallyInProcess) {
  const sim::Scene scene = sim::load_scene(std::string(LF_SOURCE_DIR) + "/scenes/lego.yaml");
  for (FocusPolicy policy : {FocusPolicy::kNone, FocusPolicy::kThesis, FocusPolicy::kThesisCompat,
                             FocusPolicy::kPlanned, FocusPolicy::kPauseAndAdjust}) {
    ControllerConfig config;
    config.policy = policy;
    config.scan_length_mm = 30;  // over the first step
    const std::vector<EventRecord> records = test::record_sim_run(scene, config);
    const ReplayResult r = replay_events(config, records);
    EXPECT_EQ(r.dispatched, records.size());
    EXPECT_EQ(r.identical, records.size()) << to_string(policy);
    EXPECT_FALSE(r.first_divergence) << to_string(policy);
    // A different config diverges, and the divergence says where: the thesis policies refocus
    // every 2 mm instead of 5, the planned ones see twice the depth of field and leave the step
    // later.
    const bool planned =
        policy == FocusPolicy::kPlanned || policy == FocusPolicy::kPauseAndAdjust;
    if (planned) {
      config.dof_mm *= 2.0;
    } else {
      config.refocus_period_mm = 2;
    }
    const ReplayResult changed = replay_events(config, records);
    if (policy != FocusPolicy::kNone) {
      ASSERT_TRUE(changed.first_divergence) << to_string(policy);
      EXPECT_LT(changed.identical, records.size());
      EXPECT_EQ(changed.first_divergence->expected,
                records[changed.first_divergence->index].output);
    }
  }
}

TEST(GoldenReplay, AFreshRunReplaysIdenticallyAndAWhatIfDiverges) {
  const fs::path dir = test::fresh_test_dir();
  const std::string scene = std::string("'") + LF_SOURCE_DIR + "/scenes/lego.yaml'";
  auto r = test::run_linefocus("scan " + scene + " --no-cube --out run", dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  const std::size_t n = test::count_lines(test::slurp(dir / "run" / "events.jsonl"));

  r = test::run_linefocus("replay run", dir.string());
  EXPECT_EQ(r.exit_code, 0) << r.stdout_text << r.stderr_text;
  EXPECT_NE(r.stdout_text.find(std::to_string(n) + "/" + std::to_string(n) + " outputs identical"),
            std::string::npos)
      << r.stdout_text;

  r = test::run_linefocus("replay run --set controller.refocus_period_mm=2 -o whatif.yaml",
                          dir.string());
  EXPECT_EQ(r.exit_code, 0) << r.stdout_text << r.stderr_text;
  EXPECT_NE(r.stdout_text.find("first divergence at input"), std::string::npos) << r.stdout_text;
  const YAML::Node y = YAML::LoadFile((dir / "whatif.yaml").string());
  EXPECT_EQ(y["outputs"].as<std::size_t>(), n);
  EXPECT_LT(y["identical"].as<std::size_t>(), n);
  ASSERT_TRUE(y["first_divergence"]);
  EXPECT_GT(y["adjustments_replayed"].as<int>(), y["adjustments_recorded"].as<int>());
  EXPECT_GT(y["z_target_differences"]["differing"].as<int>(), 0);
}

}  // namespace
}  // namespace lf

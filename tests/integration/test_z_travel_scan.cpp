// A simulated scan whose surface needs Z past controller.z_low_counts: the lego scene with the
// travel's upper end at 990000 counts, where the thesis policies aimed at 971858. Every Z move
// the run logged stays inside, and the clamp is logged and warned about once.
#include <gtest/gtest.h>

#include <string>

#include "lf/log/event_log_reader.h"
#include "run_cli.h"
#include "scratch_dir.h"

namespace lf {
namespace {

constexpr std::int64_t kZLowCounts = 990000;

TEST(ZTravelScan, NoPolicyMovesZPastTheTravelOnLego) {
  const test::ScratchDir dir("z_travel_scan");
  const std::string scene = std::string("'") + LF_SOURCE_DIR + "/scenes/lego.yaml'";
  for (const std::string policy : {"thesis", "thesis-compat", "planned"}) {
    const auto r = test::run_linefocus(
        "scan " + scene + " --no-cube --controller " + policy +
            " --set controller.z_low_counts=" + std::to_string(kZLowCounts) + " --out " + policy,
        (dir / "").string());
    ASSERT_EQ(r.exit_code, 0) << policy << "\n" << r.stderr_text;
    const EventLog log = read_event_log((dir / policy / "events.jsonl").string());
    int z_moves = 0, clamps = 0;
    std::int64_t lowest = 0;
    for (const EventRecord& rec : log.records) {
      for (const Command& c : rec.output.commands) {
        const auto* a = std::get_if<AxisCommand>(&c);
        if (!a || a->axis != AxisId::kZ || a->kind != AxisCommand::Kind::kMoveAbsolute) continue;
        EXPECT_GE(a->value, kZLowCounts) << policy << " at input " << rec.index;
        lowest = z_moves++ ? std::min(lowest, a->value) : a->value;
      }
      for (const Diagnostic& d : rec.output.diagnostics) {
        if (d.name != "z_clamped") continue;
        ++clamps;
        EXPECT_LT(*d.value("requested_counts"), static_cast<double>(kZLowCounts)) << policy;
        EXPECT_EQ(d.value("z_counts"), static_cast<double>(kZLowCounts)) << policy;
      }
    }
    EXPECT_GT(z_moves, 3) << policy;
    if (policy == "planned") {
      // It plans inside the travel and says so in its own words; nothing needed clamping.
      EXPECT_EQ(clamps, 0);
      continue;
    }
    // The thesis policies went to the travel's end, once clamped, and the operator was told.
    EXPECT_EQ(lowest, kZLowCounts) << policy;
    EXPECT_GE(clamps, 1) << policy;
    const std::string warning = "is outside the travel 990000..";
    const auto first = r.stderr_text.find(warning);
    EXPECT_NE(first, std::string::npos) << policy << "\n" << r.stderr_text;
    EXPECT_EQ(r.stderr_text.find(warning, first + 1), std::string::npos) << r.stderr_text;
  }
}

}  // namespace
}  // namespace lf

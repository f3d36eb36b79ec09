// A run whose texts hold what a JSON writer must escape (line breaks, tabs, quotes, backslashes,
// other control characters, UTF-8) is logged one line per record, reads back byte for byte and
// replays identically: the texts are part of the outputs a replay compares.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "lf/core/scan_controller.h"
#include "lf/log/event_format.h"
#include "lf/log/event_log_reader.h"
#include "lf/log/event_log_writer.h"
#include "lf/runtime/session.h"
#include "lf/sim/scene.h"
#include "lf/sim/sim_harness.h"
#include "scratch_dir.h"

namespace lf {
namespace {

const std::string kText =
    "Z could not follow:\nstep at 12.5 mm\tcleared \"in time\" C:\\path 5 \xC2\xB5m "
    "\xC3\xA9t\xC3\xA9 "
    "\xE6\x97\xA5\xE6\x9C\xAC \xF0\x9F\x98\x80 \x01\x1f\x7f\r\n\b\f/ end";

// The scan controller, its texts made awkward: a note with kText (and a value key with a line
// break) beside every output that has diagnostics, and kText in the reason the run ends with. As
// deterministic as the controller it wraps, so a replay must give every output back.
class AwkwardTexts final : public Controller {
 public:
  explicit AwkwardTexts(const ControllerConfig& config) : inner_(config) {}
  Output handle(const Input& input) override {
    Output out = inner_.handle(input);
    if (!out.diagnostics.empty()) {
      out.diagnostics.push_back(
          make_diagnostic("note\n2", time_of(input), {{"count\tof \"lines\"", 1.0}}, kText));
    }
    if (out.end) out.end->reason += "\n" + kText;
    return out;
  }
  ControllerState state() const override { return inner_.state(); }
  std::optional<std::pair<std::int64_t, std::int64_t>> z_command_range() const override {
    return inner_.z_command_range();
  }

 private:
  ScanController inner_;
};

TEST(LogStringsReplay, ARunWithControlCharactersAndUtf8InItsTextsReplaysIdentically) {
  const test::ScratchDir dir("log_strings_replay");
  const std::string path = (dir / "events.jsonl").string();
  const sim::Scene scene = sim::load_scene(std::string(LF_SOURCE_DIR) + "/scenes/lego.yaml");
  ControllerConfig config;
  config.policy = FocusPolicy::kThesis;
  config.scan_length_mm = 30;  // over the first step
  {
    sim::SimParams params;
    params.render_cube = false;
    AwkwardTexts controller(config);
    EventLogWriter writer(path);
    Session session(controller, &writer);
    sim::SimHarness(scene, sim::RigConfig{}, params).run(session, nullptr);
    writer.flush();
  }
  std::ifstream file(path, std::ios::binary);
  std::stringstream bytes;
  bytes << file.rdbuf();
  const std::string text = bytes.str();

  const EventLog log = read_event_log(path);
  ASSERT_GT(log.records.size(), 500u);
  EXPECT_FALSE(log.truncated_final_record);
  // One line per record: every line break in a text is escaped.
  EXPECT_EQ(static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')),
            log.records.size());

  // The texts come back byte for byte, and the log written again is the same file.
  std::size_t notes = 0;
  bool ended = false;
  std::string again;
  for (const EventRecord& r : log.records) {
    for (const Diagnostic& d : r.output.diagnostics) {
      if (d.name != "note\n2") continue;
      ++notes;
      EXPECT_EQ(d.text, kText);
      ASSERT_EQ(d.values.size(), 2u);
      EXPECT_EQ(d.values[1].first, "count\tof \"lines\"");
    }
    if (r.output.end) {
      ended = true;
      EXPECT_NE(r.output.end->reason.find("\n" + kText), std::string::npos);
    }
    again += to_json_record(r.index, r.input, r.output) + "\n";
  }
  EXPECT_GE(notes, 3u);
  EXPECT_TRUE(ended);
  EXPECT_EQ(again, text);

  // Replayed through a fresh controller, every output is the one logged, texts included.
  AwkwardTexts fresh(config);
  Session replay(fresh, nullptr);
  std::size_t identical = 0;
  std::optional<std::size_t> first_divergence;
  for (const EventRecord& r : log.records) {
    if (replay.dispatch(r.input) == r.output) {
      ++identical;
    } else if (!first_divergence) {
      first_divergence = r.index;
    }
  }
  EXPECT_EQ(identical, log.records.size()) << "first divergence at input " << *first_divergence;
}

}  // namespace
}  // namespace lf

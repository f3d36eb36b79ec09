// The event log reader against the writer: every Input variant and Output field formats, parses
// back bit for bit and formats to the same text; the checked-in logs write back unchanged. Bad
// and unusual input: test_event_log_reader_errors.cpp.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "lf/core/input_error.h"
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

Time ns(std::int64_t v) { return Time(Duration(v)); }

// Doubles whose shortest text is unusual: exponents, negative zero, many digits, extremes.
const double kAwkward[] = {0.1,
                           -0.0,
                           1e-300,
                           123456.78901234567,
                           170.0109863281250,
                           5e-324,
                           1e300,
                           -2.5,
                           std::numeric_limits<double>::max(),
                           1.0 / 3.0};

std::vector<Input> every_input() {
  std::vector<Input> in;
  AxisState x{AxisId::kX, 1000000, true, false, true, false, ns(123456789)};
  AxisState z{AxisId::kZ, -42, false, true, false, true, ns(-5)};
  in.emplace_back(x);
  in.emplace_back(z);
  for (double d : kAwkward) {
    in.emplace_back(DisplacementSample{d, DistanceStatus::kValid, ns(100000000), ns(102000000)});
  }
  in.emplace_back(DisplacementSample{0.0, DistanceStatus::kNoTarget, ns(1), ns(2)});
  in.emplace_back(DisplacementSample{0.0, DistanceStatus::kSaturated, ns(3), ns(4)});
  in.emplace_back(DisplacementSample{0.0, DistanceStatus::kError, ns(5), ns(6)});
  in.emplace_back(
      ZRequest{ZRequest::Kind::kSetSpeed, 1000, ns(std::numeric_limits<std::int64_t>::max())});
  in.emplace_back(ZRequest{ZRequest::Kind::kMoveAbsolute, -1277, ns(8)});
  in.emplace_back(TimerTick{ns(std::numeric_limits<std::int64_t>::min())});
  in.emplace_back(
      CameraWindow{std::vector<double>(std::begin(kAwkward), std::end(kAwkward)), 7, ns(9)});
  in.emplace_back(CameraWindow{{}, 1, ns(10)});
  in.emplace_back(OperatorRequest{OperatorRequest::Kind::kStartScan, ns(0)});
  in.emplace_back(OperatorRequest{OperatorRequest::Kind::kStop, ns(7)});
  return in;
}

std::vector<Output> every_output() {
  std::vector<Output> out;
  for (int s = 0; s <= 4; ++s) {
    Output o;
    o.state = static_cast<ControllerState>(s);
    out.push_back(o);
  }
  Output o;
  o.state = ControllerState::kScanning;
  o.wake_at = ns(200000000);
  o.commands = {set_speed(AxisId::kZ, 1000),
                move_absolute(AxisId::kZ, -1008000),
                AxisCommand{AxisId::kX, AxisCommand::Kind::kMoveRelative, 5},
                stop_axis(AxisId::kX),
                CameraCommand{CameraCommand::Kind::kStart},
                CameraCommand{CameraCommand::Kind::kStop},
                CameraCommand{CameraCommand::Kind::kCaptureWindow, 40}};
  Diagnostic refocus;
  refocus.name = "refocus";
  for (double d : kAwkward) {
    // Appended piece by piece: "v" + std::to_string(..) makes GCC 12 warn falsely (-Wrestrict).
    std::string key = "v";
    key += std::to_string(refocus.values.size());
    refocus.values.emplace_back(key, d);
  }
  refocus.values.emplace_back("text", 3.0);  // a value may be called text; the text is a string
  refocus.text = "quote \" and backslash \\ inside";
  Diagnostic bare;
  bare.name = "phase";
  o.diagnostics = {refocus, bare};
  out.push_back(o);
  o.end = RunEnd{RunEnd::Kind::kFault, "a stage reported a fault"};
  out.push_back(o);
  Output ended;
  ended.state = ControllerState::kDone;
  ended.end = RunEnd{RunEnd::Kind::kDone, ""};
  out.push_back(ended);
  return out;
}

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

// operator== says -0.0 == 0.0; the bits must match as well.
void expect_same_bits(const Input& a, const Input& b) {
  if (const auto* da = std::get_if<DisplacementSample>(&a)) {
    EXPECT_TRUE(same_bits(da->distance_mm, std::get<DisplacementSample>(b).distance_mm));
  }
}

TEST(EventLogReader, EveryInputAndOutputRoundTripsExactly) {
  const auto inputs = every_input();
  const auto outputs = every_output();
  std::uint64_t n = 0;
  for (const auto& in : inputs) {
    for (const auto& out : outputs) {
      const std::string text = to_json_record(n, in, out);
      const EventRecord r = parse_event_record(text);
      EXPECT_EQ(r.index, n);
      EXPECT_EQ(r.input, in) << text;
      expect_same_bits(r.input, in);
      EXPECT_EQ(r.output, out) << text;
      for (std::size_t d = 0; d < out.diagnostics.size(); ++d) {
        for (std::size_t v = 0; v < out.diagnostics[d].values.size(); ++v) {
          EXPECT_TRUE(same_bits(r.output.diagnostics[d].values[v].second,
                                out.diagnostics[d].values[v].second));
        }
      }
      EXPECT_EQ(to_json_record(r.index, r.input, r.output), text);
      ++n;
    }
  }
}

TEST(EventLogReader, TheTypedResultsAreLoggedAsThePreRunAndEndRecords) {
  const Input tick = TimerTick{ns(12500000000)};
  Output o;
  o.diagnostics = {make_warning(ns(12500000000), {}, "spot on an edge")};
  o.prerun = PreRunSummary{ns(12500000000), 1555.5, 0.25, 1323.0625, 170.01, 0.0305};
  o.end = RunEnd{RunEnd::Kind::kFault, "stopped"};
  const std::string text = to_json_record(3, tick, o);
  EXPECT_NE(text.find(R"("diagnostics":[{"name":"warning","t_s":12.5,"text":"spot on an )"
                      R"(edge"},{"name":"prerun","t_s":12.5,"z_steps_per_mm":1555.5,)"
                      R"("z_steps_per_mm_stderr":0.25,"x_counts_per_s":1323.0625,)"
                      R"("reference_distance_mm":170.01,"reference_footprint_bias_mm":0.0305},)"
                      R"({"name":"fault","text":"stopped"}])"),
            std::string::npos)
      << text;
  EXPECT_EQ(parse_event_record(text).output, o);

  o.prerun->reference_footprint_bias_mm.reset();
  o.end.reset();
  const std::string unsurveyed = to_json_record(3, tick, o);
  EXPECT_EQ(unsurveyed.find("reference_footprint_bias_mm"), std::string::npos) << unsurveyed;
  EXPECT_EQ(parse_event_record(unsurveyed).output, o);
}

TEST(EventLogReader, TheScanEventsComeBackTyped) {
  Output o;
  o.diagnostics = {make_refocus(RefocusEvent{1.5, 3.25, -0.125, 420, -1008000, std::nullopt}),
                   make_refocus(RefocusEvent{2.5, 6.5, 0.5, 50, 1000, 66}, "thesis-compat"),
                   make_pause(PauseEvent{4.0, 20.5, 21.0, 1.75}, "X resumed after adjusting Z"),
                   make_z_clamped(ns(5000000000), {{"z_counts", 7.0}}, "clamped"),
                   make_warning(ns(6000000000), {}, "look out")};
  const std::string text = to_json_record(0, Input{TimerTick{ns(6000000000)}}, o);
  EXPECT_NE(text.find(R"({"name":"refocus","t_s":2.5,"x_mm":6.5,"adjust_mm":0.5,)"
                      R"("speed_setting":50,"velocity_printed":66,"target_counts":1000,)"
                      R"("text":"thesis-compat"})"),
            std::string::npos)
      << text;
  const Output back = parse_event_record(text).output;
  EXPECT_EQ(back, o);
  ASSERT_TRUE(back.diagnostics[0].refocus());
  EXPECT_EQ(back.diagnostics[0].refocus()->target_counts, -1008000);
  EXPECT_EQ(back.diagnostics[2].pause()->duration_s, 1.75);
  EXPECT_TRUE(back.diagnostics[3].z_clamp());
  EXPECT_EQ(back.diagnostics[4].warning()->t_s, 6.0);

  // A refocus record of a shape no make_refocus writes is a plain diagnostic.
  Output odd;
  odd.diagnostics = {Diagnostic{"refocus", {{"t_s", 1.0}, {"speed_setting", 2.5}}, "", {}}};
  const Output odd_back = parse_event_record(to_json_record(0, Input{TimerTick{}}, odd)).output;
  EXPECT_EQ(odd_back, odd);
  EXPECT_FALSE(odd_back.diagnostics[0].refocus());
}

TEST(EventLogReader, APreRunRecordOfAnotherTimeStaysADiagnostic) {
  // Written for an input of another time, it is not what the controller writes: kept as it is.
  Output o;
  o.prerun = PreRunSummary{ns(1000), 1555.0, 0.0, 1323.0, 170.0, std::nullopt};
  const std::string text = to_json_record(0, Input{TimerTick{ns(2000)}}, o);
  const EventRecord r = parse_event_record(text);
  EXPECT_FALSE(r.output.prerun);
  ASSERT_EQ(r.output.diagnostics.size(), 1u);
  EXPECT_EQ(r.output.diagnostics[0].name, "prerun");
  EXPECT_EQ(to_json_record(0, r.input, r.output), text);
}

TEST(EventLogReader, NonFiniteValuesComeBackAsNull) {
  // The writer has no text for NaN or infinity; null reads back as NaN and formats as null again.
  Output o;
  Diagnostic d;
  d.name = "x";
  d.values = {{"inf", std::numeric_limits<double>::infinity()}};
  o.diagnostics = {d};
  const std::string text = to_json_record(0, Input{TimerTick{}}, o);
  const EventRecord r = parse_event_record(text);
  EXPECT_TRUE(std::isnan(r.output.diagnostics[0].values[0].second));
  EXPECT_EQ(to_json_record(0, r.input, r.output), text);
}

// Every line of a real simulated run, through the writer's own sink path.
TEST(EventLogReader, ASimulatedRunRoundTripsLineByLine) {
  struct Lines final : EventSink {
    std::vector<std::string> lines;
    void record(const Input& in, const Output& out) override {
      lines.push_back(to_json_record(lines.size(), in, out));
    }
  } sink;
  const sim::Scene scene = sim::load_scene(std::string(LF_SOURCE_DIR) + "/scenes/lego.yaml");
  ControllerConfig config;
  config.policy = FocusPolicy::kThesisCompat;
  config.scan_length_mm = 20;
  sim::SimParams params;
  params.render_cube = false;
  ScanController controller(config);
  Session session(controller, &sink);
  sim::SimHarness(scene, sim::RigConfig{}, params).run(session, nullptr);
  ASSERT_GT(sink.lines.size(), 500u);
  std::string text;
  for (const auto& l : sink.lines) text += l + "\n";
  const EventLog log = parse_event_log(text, "sim");
  ASSERT_EQ(log.records.size(), sink.lines.size());
  EXPECT_FALSE(log.truncated_final_record);
  for (std::size_t i = 0; i < sink.lines.size(); ++i) {
    const auto& r = log.records[i];
    ASSERT_EQ(to_json_record(r.index, r.input, r.output), sink.lines[i]) << "line " << i + 1;
  }
}

// The checked-in logs, written by the writer of their day, read and write back to the same bytes:
// logs written before and after a change to the writer compare equal.
TEST(EventLogReader, EveryCheckedInLogWritesBackByteForByte) {
  int logs = 0;
  const std::filesystem::path golden = std::filesystem::path(LF_SOURCE_DIR) / "data" / "golden";
  for (const auto& entry : std::filesystem::directory_iterator(golden)) {
    const std::filesystem::path path = entry.path() / "events.jsonl";
    if (!std::filesystem::exists(path)) continue;
    ++logs;
    std::ifstream f(path, std::ios::binary);
    std::stringstream bytes;
    bytes << f.rdbuf();
    const EventLog log = read_event_log(path.string());
    ASSERT_GT(log.records.size(), 100u) << path;
    EXPECT_FALSE(log.truncated_final_record) << path;
    std::string again;
    for (const auto& r : log.records) again += to_json_record(r.index, r.input, r.output) + "\n";
    EXPECT_EQ(again, bytes.str()) << path;
  }
  EXPECT_GE(logs, 3);
}

}  // namespace
}  // namespace lf

// The event log reader against the writer: every Input variant and Output field formats, parses
// back bit for bit and formats to the same text, strings of any bytes included; the checked-in
// logs write back unchanged; bad lines are errors that name the line and the field.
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

std::string three_lines() {
  std::string text;
  for (std::uint64_t n = 0; n < 3; ++n) {
    text += to_json_record(n, Input{TimerTick{ns(static_cast<std::int64_t>(n) * 100000000)}},
                           Output{}) +
            "\n";
  }
  return text;
}

void expect_error(const std::string& text, const std::string& must_mention) {
  try {
    parse_event_log(text, "events.jsonl");
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(must_mention), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

TEST(EventLogReader, ErrorsNameTheLineAndTheProblem) {
  const std::string good = three_lines();
  const auto second = good.find('\n') + 1;
  const auto third = good.find('\n', second) + 1;
  auto with_second = [&](const std::string& line) {
    return good.substr(0, second) + line + "\n" + good.substr(third);
  };
  expect_error(with_second("{\"n\":1,\"in\":{\"type\":\"tick\",\"t\":1"), "events.jsonl:2: column");
  expect_error(
      with_second(
          "{\"n\":1,\"in\":{\"type\":\"tick\",\"t\":\"soon\"},\"out\":{\"state\":\"idle\"}}"),
      "events.jsonl:2: in.t: expected a whole number");
  expect_error(
      with_second(
          "{\"n\":1,\"in\":{\"type\":\"tick\",\"t\":1,\"colour\":2},\"out\":{\"state\":\"idle\"}}"),
      "events.jsonl:2: in.colour: unknown key");
  expect_error(with_second("{\"n\":1,\"in\":{\"type\":\"axis\",\"axis\":\"X\",\"t\":1},\"out\":{"
                           "\"state\":\"idle\"}}"),
               "events.jsonl:2: in.pos: missing key");
  expect_error(
      with_second("{\"n\":1,\"in\":{\"type\":\"warp\",\"t\":1},\"out\":{\"state\":\"idle\"}}"),
      "unknown input type 'warp'");
  expect_error(
      with_second("{\"n\":1,\"in\":{\"type\":\"tick\",\"t\":1},\"out\":{\"state\":\"asleep\"}}"),
      "events.jsonl:2: out.state: unknown value 'asleep'");
  expect_error(
      with_second("{\"n\":5,\"in\":{\"type\":\"tick\",\"t\":1},\"out\":{\"state\":\"idle\"}}"),
      "events.jsonl:2: record n=5 out of sequence (expected n=1)");
  expect_error(with_second(""), "events.jsonl:2: empty line");
  expect_error(with_second("\xff\xfe garbage"), "events.jsonl:2:");
}

TEST(EventLogReader, ATruncatedFinalRecordIsReportedAndTheRestKept) {
  std::string text = three_lines();
  text.resize(text.size() - 20);  // the last line cut short, no newline
  const EventLog log = parse_event_log(text, "events.jsonl");
  EXPECT_EQ(log.records.size(), 2u);
  ASSERT_TRUE(log.truncated_final_record);
  EXPECT_NE(log.truncated_final_record->find("events.jsonl:3: truncated final record"),
            std::string::npos)
      << *log.truncated_final_record;
  // A complete last record without its newline is a record, not a truncation.
  std::string whole = three_lines();
  whole.pop_back();
  const EventLog all = parse_event_log(whole, "events.jsonl");
  EXPECT_EQ(all.records.size(), 3u);
  EXPECT_FALSE(all.truncated_final_record);
}

// A log of three records with the second line replaced by `line`.
std::string with_second_line(const std::string& line) {
  const std::string good = three_lines();
  const auto second = good.find('\n') + 1;
  const auto third = good.find('\n', second) + 1;
  return good.substr(0, second) + line + "\n" + good.substr(third);
}

// Line 2 as a record of n=1 whose input is `in` (JSON text), the output idle.
std::string with_second_input(const std::string& in) {
  return with_second_line("{\"n\":1,\"in\":" + in + ",\"out\":{\"state\":\"idle\"}}");
}

std::string laser_with_mm(const std::string& mm) {
  return "{\"type\":\"laser\",\"mm\":" + mm + ",\"status\":\"valid\",\"t\":1,\"t_arrival\":2}";
}

std::string axis_with_moving(const std::string& moving) {
  return "{\"type\":\"axis\",\"axis\":\"X\",\"pos\":0,\"moving\":" + moving +
         ",\"limit_low\":0,\"limit_high\":0,\"fault\":0,\"t\":1}";
}

std::string z_request_with(const std::string& v, const std::string& t) {
  return "{\"type\":\"z_request\",\"cmd\":\"move_abs\",\"v\":" + v + ",\"t\":" + t + "}";
}

// The input of a record whose input is `in` (JSON text).
Input input_of(const std::string& in) {
  return parse_event_record("{\"n\":1,\"in\":" + in + ",\"out\":{\"state\":\"idle\"}}").input;
}

TEST(EventLogReader, NumbersComeBackExactly) {
  // -0 keeps its sign; whole numbers never pass through a double.
  const double minus_zero = std::get<DisplacementSample>(input_of(laser_with_mm("-0"))).distance_mm;
  EXPECT_EQ(minus_zero, 0.0);
  EXPECT_TRUE(std::signbit(minus_zero));
  EXPECT_EQ(std::get<DisplacementSample>(input_of(laser_with_mm("1e-300"))).distance_mm, 1e-300);
  EXPECT_EQ(std::get<DisplacementSample>(input_of(laser_with_mm("170"))).distance_mm, 170.0);
  EXPECT_EQ(std::get<DisplacementSample>(input_of(laser_with_mm("-5"))).distance_mm, -5.0);
  const auto request =
      std::get<ZRequest>(input_of(z_request_with("9223372036854775807", "-9223372036854775808")));
  EXPECT_EQ(request.value, std::numeric_limits<std::int64_t>::max());
  EXPECT_EQ(request.t.time_since_epoch().count(), std::numeric_limits<std::int64_t>::min());

  expect_error(with_second_input(z_request_with("1e-300", "1")),
               "events.jsonl:2: in.v: expected a whole number, got 1e-300");
  expect_error(with_second_input(z_request_with("12.0", "1")),
               "events.jsonl:2: in.v: expected a whole number, got 12.0");
  expect_error(with_second_input(z_request_with("9223372036854775808", "1")),
               "events.jsonl:2: in.v: whole number 9223372036854775808 is out of range");
  expect_error(with_second_input(z_request_with("99999999999999999999", "1")),
               "events.jsonl:2: in.v: whole number 99999999999999999999 is out of range");
  expect_error(with_second_input(z_request_with("[1,2]", "1")),
               "events.jsonl:2: in.v: expected a whole number, got a list");
  expect_error(with_second_input(z_request_with("1", "null")),
               "events.jsonl:2: in.t: expected a whole number, got null");
  expect_error(with_second_line("{\"n\":-1,\"in\":{\"type\":\"tick\",\"t\":1},\"out\":{"
                                "\"state\":\"idle\"}}"),
               "events.jsonl:2: n: expected a whole number, got -1");
  // Flags are the numbers 0 and 1 as the writer writes them.
  for (const char* moving : {"1.0", "-0", "2"}) {
    expect_error(with_second_input(axis_with_moving(moving)),
                 std::string("events.jsonl:2: in.moving: expected 0 or 1, got ") + moving);
  }
  expect_error(with_second_input(axis_with_moving("true")),
               "events.jsonl:2: in.moving: expected 0 or 1, got true/false");
  EXPECT_TRUE(std::get<AxisState>(input_of(axis_with_moving("1"))).moving);
}

TEST(EventLogReader, NonFiniteAndMalformedNumbersAreNamedWithTheirField) {
  for (const char* mm : {"NaN", "nan", "Infinity", "-Infinity", "inf", "01", "1.", ".5", "+1",
                         "0x10", "1e", "--1"}) {
    expect_error(with_second_input(laser_with_mm(mm)), "events.jsonl:2: column ");
    expect_error(with_second_input(laser_with_mm(mm)), ": in.mm: ");
  }
  for (const char* mm : {"1e999", "-1e999", "1e400"}) {
    expect_error(with_second_input(laser_with_mm(mm)),
                 std::string(": in.mm: number ") + mm + " is not a finite double");
  }
  expect_error(with_second_input(laser_with_mm("\"12.5\"")),
               "events.jsonl:2: in.mm: expected a number, got a string");
  expect_error(with_second_input(laser_with_mm("true")),
               "events.jsonl:2: in.mm: expected a number, got true/false");
  // The field of a diagnostic's value, in a list.
  expect_error(with_second_line("{\"n\":1,\"in\":{\"type\":\"tick\",\"t\":1},\"out\":{"
                                "\"state\":\"idle\",\"diagnostics\":[{\"name\":\"a\"},"
                                "{\"name\":\"b\",\"v\":NaN}]}}"),
               ": out.diagnostics[1].v: ");
  expect_error(with_second_line("{\"n\":1,\"in\":{\"type\":\"tick\",\"t\":1},\"out\":{"
                                "\"state\":\"idle\",\"diagnostics\":[{\"name\":\"b\","
                                "\"v\":\"x\"}]}}"),
               "events.jsonl:2: out.diagnostics[0].v: expected a number, got a string");
}

TEST(EventLogReader, MalformedJsonIsAnErrorNamingTheColumn) {
  const std::string tick =
      "{\"n\":1,\"in\":{\"type\":\"tick\",\"t\":1},\"out\":{\"state\":\"idle\"}}";
  expect_error(with_second_line("[1,]"), "events.jsonl:2: column 4: ");
  expect_error(with_second_line(tick + " {}"), "events.jsonl:2: column ");
  expect_error(with_second_line(tick + ","), "events.jsonl:2: column ");
  expect_error(with_second_line("{\"n\":1,}"), "events.jsonl:2: column ");
  expect_error(with_second_line("{\"n\":1 /* comment */}"), "events.jsonl:2: column ");
  expect_error(with_second_line("{'n':1}"), "events.jsonl:2: column 2: ");
  expect_error(with_second_line(std::string(100, '[')),
               "events.jsonl:2: [0][0][0]");  // the path of the innermost list
  expect_error(with_second_line(std::string(100, '[')), "nested more than 64 levels deep");
  expect_error(with_second_line("\xEF\xBB\xBF" + tick),
               "events.jsonl:2: column 1: a byte order mark");
  // Strings: a raw control character, a bad escape, bytes that are not UTF-8, a lone surrogate.
  for (const char* bad : {"va\tlid", "va\\qlid", "va\xfflid", "\\ud800", "\xc3"}) {
    expect_error(with_second_input(std::string("{\"type\":\"laser\",\"mm\":1,\"status\":\"") + bad +
                                   "\",\"t\":1,\"t_arrival\":2}"),
                 "events.jsonl:2: column ");
    expect_error(with_second_input(std::string("{\"type\":\"laser\",\"mm\":1,\"status\":\"") + bad +
                                   "\",\"t\":1,\"t_arrival\":2}"),
                 ": in.status: ");
  }
  // A key twice: the second would silently win.
  expect_error(with_second_line("{\"n\":1,\"n\":1,\"in\":{\"type\":\"tick\",\"t\":1},\"out\":{"
                                "\"state\":\"idle\"}}"),
               "events.jsonl:2: n: duplicate key");
  expect_error(with_second_input("{\"type\":\"tick\",\"t\":1,\"t\":2}"),
               "events.jsonl:2: in.t: duplicate key");
  // A key or value with a line break still gives a one-line message (expect_error checks).
  expect_error(with_second_input("{\"type\":\"tick\",\"t\":1,\"a\\nb\":2}"),
               "events.jsonl:2: in.a\\nb: unknown key");
  expect_error(with_second_input("{\"type\":\"warp\\r\\n\",\"t\":1}"),
               "unknown input type 'warp\\r\\n'");
}

TEST(EventLogReader, EscapesOtherWritersUseReadAsTheTextTheyStandFor) {
  const std::string line =
      "{\"n\":1,\"in\":{\"type\":\"tick\",\"t\":1},\"out\":{\"state\":\"idle\",\"diagnostics\":"
      "[{\"name\":\"x\",\"text\":\"\\u00e9\\/\\b\\f\\r\\ud83d\\ude00\\u0000.\"}]}}";
  const EventLog log = parse_event_log(with_second_line(line), "events.jsonl");
  EXPECT_EQ(log.records.at(1).output.diagnostics.at(0).text,
            std::string("\xC3\xA9/\b\f\r\xF0\x9F\x98\x80\0.", 12));
}

// The texts of a run (diagnostics, a fault's reason) are any bytes the controller chose: control
// characters, quotes, backslashes and UTF-8 come back the same, each record still one line.
const std::string kAwkwardText =
    "line one\nline two\ttabbed \"quoted\" back\\slash 5 \xC2\xB5m \xC3\xA9t\xC3\xA9 "
    "\xE6\x97\xA5 \xF0\x9F\x98\x80 \x01\x1f\x7f\r\n\b\f/ end";

Output awkward_output() {
  Output o;
  o.state = ControllerState::kFault;
  o.diagnostics = {
      make_warning(ns(2500000000), {{"key\nwith\tbreaks \"\xC2\xB5\"", 1.5}}, kAwkwardText),
      Diagnostic{"name\nwith a break", {}, "\n", {}},
      Diagnostic{"\xC3\xA9", {{"v", 2.0}}, kAwkwardText + kAwkwardText, {}}};
  o.end = RunEnd{RunEnd::Kind::kFault, "stage fault:\n" + kAwkwardText};
  return o;
}

TEST(EventLogReader, StringsComeBackByteForByte) {
  const Output o = awkward_output();
  const std::string text = to_json_record(7, Input{TimerTick{ns(2500000000)}}, o);
  EXPECT_EQ(text.find('\n'), std::string::npos) << text;
  for (char c : text) EXPECT_GE(static_cast<unsigned char>(c), 0x20) << text;
  EXPECT_NE(text.find(R"(line one\nline two\ttabbed \"quoted\" back\\slash)"), std::string::npos)
      << text;
  EXPECT_NE(text.find(R"(\u0001\u001f)"), std::string::npos) << text;
  EXPECT_NE(text.find("5 \xC2\xB5m \xC3\xA9t\xC3\xA9 \xE6\x97\xA5 \xF0\x9F\x98\x80"),
            std::string::npos)
      << "UTF-8 is written as it is: " << text;
  const EventRecord r = parse_event_record(text);
  EXPECT_EQ(r.output, o);
  EXPECT_EQ(r.output.diagnostics.at(0).text, kAwkwardText);
  EXPECT_EQ(r.output.diagnostics.at(0).values.at(1).first, "key\nwith\tbreaks \"\xC2\xB5\"");
  EXPECT_EQ(r.output.diagnostics.at(1).name, "name\nwith a break");
  EXPECT_EQ(r.output.diagnostics.at(1).text, "\n");
  EXPECT_EQ(r.output.end->reason, "stage fault:\n" + kAwkwardText);
  EXPECT_EQ(to_json_record(r.index, r.input, r.output), text);
}

TEST(EventLogReader, AWrittenLogWithSuchStringsReadsBackTheSame) {
  const test::ScratchDir dir("event_log_strings");
  const std::string path = (dir / "events.jsonl").string();
  std::vector<std::pair<Input, Output>> written;
  {
    EventLogWriter writer(path);
    for (int i = 0; i < 600; ++i) {  // more than one write's worth
      const Input in = TimerTick{ns(i * 1000000)};
      Output o = (i % 3 == 0) ? awkward_output() : Output{};
      writer.record(in, o);
      written.emplace_back(in, o);
    }
    writer.flush();
  }
  std::ifstream f(path, std::ios::binary);
  std::stringstream bytes;
  bytes << f.rdbuf();
  const EventLog log = read_event_log(path);
  ASSERT_EQ(log.records.size(), written.size());
  EXPECT_FALSE(log.truncated_final_record);
  std::string again;
  for (std::size_t i = 0; i < written.size(); ++i) {
    EXPECT_EQ(log.records[i].input, written[i].first) << i;
    EXPECT_EQ(log.records[i].output, written[i].second) << i;
    const auto& r = log.records[i];
    again += to_json_record(r.index, r.input, r.output) + "\n";
  }
  EXPECT_EQ(again, bytes.str());
}

}  // namespace
}  // namespace lf

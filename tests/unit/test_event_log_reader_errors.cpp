// The event log reader on bad and unusual input: errors that name the line, the field and the
// problem; a truncated final record; numbers at the edge of what JSON and a double hold; strings
// of any bytes, written and read back unchanged.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "lf/core/input_error.h"
#include "lf/log/event_format.h"
#include "lf/log/event_log_reader.h"
#include "lf/log/event_log_writer.h"
#include "scratch_dir.h"

namespace lf {
namespace {

Time ns(std::int64_t v) { return Time(Duration(v)); }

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

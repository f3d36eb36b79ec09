#include "lf/log/event_log_reader.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <utility>

#include "lf/core/input_error.h"
#include "lf/log/result_diagnostics.h"
#include "event_json_value.h"

namespace lf {
namespace {

using event_json::Value;
using Kind = Value::Kind;
using Number = Value::Number;
using event_json::describe;
using event_json::number_text;
using event_json::parse_json;
using event_json::shown;
using event_json::to_double;
using event_json::to_int64;
using event_json::to_uint64;

// The writer's names (event_format.cpp); the round-trip test keeps the two in step.
constexpr std::array<std::string_view, 4> kAxisCommandNames = {"move_abs", "move_rel", "set_speed",
                                                               "stop"};

[[noreturn]] void fail(const std::string& path, const std::string& problem) {
  throw InputError(path + ": " + problem);
}

/// The members of one JSON object, each to be taken once; what is left over is an unknown key.
class Fields {
 public:
  Fields(const Value& v, std::string path) : path_(std::move(path)) {
    if (!v.is(Kind::kObject)) fail(path_, "expected an object, got " + describe(v));
    for (const auto& m : v.members) {
      for (const auto* seen : members_) {
        if (seen->first == m.first) fail(sub(m.first), "duplicate key");
      }
      members_.push_back(&m);
    }
    used_.assign(members_.size(), false);
  }

  std::string sub(std::string_view key) const {
    return path_.empty() ? shown(key) : path_ + "." + shown(key);
  }

  const Value* maybe(std::string_view key) {
    for (std::size_t i = 0; i < members_.size(); ++i) {
      if (members_[i]->first == key) {
        used_[i] = true;
        return &members_[i]->second;
      }
    }
    return nullptr;
  }

  const Value& need(std::string_view key) {
    const Value* v = maybe(key);
    if (!v) fail(sub(key), "missing key");
    return *v;
  }

  /// Every member must have been taken.
  void done() const {
    for (std::size_t i = 0; i < members_.size(); ++i) {
      if (!used_[i]) fail(sub(members_[i]->first), "unknown key");
    }
  }

  std::int64_t int64(std::string_view key) {
    try {
      return to_int64(need(key));
    } catch (const std::invalid_argument& e) {
      fail(sub(key), e.what());
    }
  }
  /// A stage position: every stage controller the rig speaks to (XIMC, Zaber) reports a 32-bit
  /// position, so a log holding more is corrupt, and arithmetic on it could overflow.
  std::int64_t stage_position(std::string_view key) {
    const std::int64_t p = int64(key);
    if (p < std::numeric_limits<std::int32_t>::min() ||
        p > std::numeric_limits<std::int32_t>::max()) {
      fail(sub(key),
           std::to_string(p) + " counts is outside the 32-bit range stage controllers report");
    }
    return p;
  }
  double number(std::string_view key) {
    try {
      return to_double(need(key));
    } catch (const std::invalid_argument& e) {
      fail(sub(key), e.what());
    }
  }
  /// The log's flags are the numbers 0 and 1, written so: not true, 1.0 or -0.
  bool flag(std::string_view key) {
    const Value& v = need(key);
    if (!v.is(Kind::kNumber) || v.number != Number::kUnsigned || v.u > 1) {
      fail(sub(key),
           "expected 0 or 1, got " + (v.is(Kind::kNumber) ? number_text(v) : describe(v)));
    }
    return v.u == 1;
  }
  std::string string(std::string_view key) {
    const Value& v = need(key);
    if (!v.is(Kind::kString)) fail(sub(key), "expected a string, got " + describe(v));
    return v.text;
  }
  Time time(std::string_view key) { return Time(Duration(int64(key))); }
  /// A count of camera frames: 1 or more, and within what a 32-bit count holds.
  std::int32_t frame_count(std::string_view key) {
    const std::int64_t n = int64(key);
    if (n < 1 || n > std::numeric_limits<std::int32_t>::max()) {
      fail(sub(key), std::to_string(n) + " frames: expected 1 or more");
    }
    return static_cast<std::int32_t>(n);
  }
  /// A list of finite or null numbers (null: not finite, as the writer writes them).
  std::vector<double> numbers(std::string_view key) {
    const Value& v = need(key);
    if (!v.is(Kind::kArray)) fail(sub(key), "expected a list of numbers, got " + describe(v));
    std::vector<double> out;
    out.reserve(v.items.size());
    for (std::size_t i = 0; i < v.items.size(); ++i) {
      try {
        out.push_back(to_double(v.items[i]));
      } catch (const std::invalid_argument& e) {
        fail(sub(key) + "[" + std::to_string(i) + "]", e.what());
      }
    }
    return out;
  }

  /// The index of `name` in `names`, or an error listing them.
  template <typename Enum, std::size_t N>
  Enum choice(std::string_view key, const std::array<std::string_view, N>& names) {
    const std::string s = string(key);
    for (std::size_t i = 0; i < N; ++i) {
      if (names[i] == s) return static_cast<Enum>(i);
    }
    std::string known;
    for (auto n : names) known += (known.empty() ? "" : ", ") + std::string(n);
    fail(sub(key), "unknown value '" + shown(s) + "' (known: " + known + ")");
  }

 private:
  std::string path_;
  std::vector<const std::pair<std::string, Value>*> members_;
  std::vector<bool> used_;
};

// Names of the contract's enums, in enum order, from the contract's own to_string.
template <typename Enum, std::size_t N>
std::array<std::string_view, N> enum_names() {
  std::array<std::string_view, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = to_string(static_cast<Enum>(i));
  return out;
}

Input parse_input(const Value& v) {
  Fields f(v, "in");
  const std::string type = f.string("type");
  Input input;
  if (type == "axis") {
    AxisState s;
    s.axis = f.choice<AxisId>("axis", enum_names<AxisId, 2>());
    s.position_counts = f.stage_position("pos");
    s.moving = f.flag("moving");
    s.limit_low = f.flag("limit_low");
    s.limit_high = f.flag("limit_high");
    s.fault = f.flag("fault");
    s.t_sample = f.time("t");
    input = s;
  } else if (type == "laser") {
    DisplacementSample s;
    s.distance_mm = f.number("mm");
    s.status = f.choice<DistanceStatus>("status", enum_names<DistanceStatus, 4>());
    s.t_sample = f.time("t");
    s.t_arrival = f.time("t_arrival");
    input = s;
  } else if (type == "z_request") {
    ZRequest r;
    r.kind =
        f.choice<ZRequest::Kind>("cmd", std::array<std::string_view, 2>{"move_abs", "set_speed"});
    r.value = f.int64("v");
    r.t = f.time("t");
    input = r;
  } else if (type == "tick") {
    input = TimerTick{f.time("t")};
  } else if (type == "camera_window") {
    CameraWindow w;
    w.frames = f.frame_count("frames");
    w.samples = f.numbers("samples");
    w.t = f.time("t");
    input = std::move(w);
  } else if (type == "operator") {
    OperatorRequest r;
    r.kind = f.choice<OperatorRequest::Kind>("request",
                                             std::array<std::string_view, 2>{"start_scan", "stop"});
    r.t = f.time("t");
    input = r;
  } else {
    fail("in.type", "unknown input type '" + shown(type) +
                        "' (known: axis, laser, z_request, tick, operator, camera_window)");
  }
  f.done();
  return input;
}

Command parse_command(const Value& v, const std::string& path) {
  Fields f(v, path);
  Command command;
  if (f.maybe("camera")) {
    CameraCommand c{f.choice<CameraCommand::Kind>(
        "camera", std::array<std::string_view, 3>{"start", "stop", "capture_window"})};
    if (c.kind == CameraCommand::Kind::kCaptureWindow) c.frames = f.frame_count("frames");
    command = c;
  } else {
    AxisCommand c;
    c.axis = f.choice<AxisId>("axis", enum_names<AxisId, 2>());
    c.kind = f.choice<AxisCommand::Kind>("cmd", kAxisCommandNames);
    c.value = f.int64("v");
    command = c;
  }
  f.done();
  return command;
}

Diagnostic parse_diagnostic(const Value& v, const std::string& path) {
  if (!v.is(Kind::kObject)) fail(path, "expected an object, got " + describe(v));
  // {"name":..., <key>:<number>..., "text":...}: the values keep their order; a value may even be
  // called "text" (a number), the text itself is the string.
  if (v.members.empty() || v.members.front().first != "name" ||
      !v.members.front().second.is(Kind::kString)) {
    fail(path + ".name", "a diagnostic starts with its name (a string)");
  }
  Diagnostic d;
  d.name = v.members.front().second.text;
  bool have_text = false;
  for (std::size_t i = 1; i < v.members.size(); ++i) {
    const auto& [key, value] = v.members[i];
    const std::string p = path + "." + shown(key);
    if (have_text) fail(p, "nothing may follow the diagnostic's text");
    if (key == "text" && value.is(Kind::kString)) {
      d.text = value.text;
      have_text = true;
      continue;
    }
    try {
      d.values.emplace_back(key, to_double(value));
    } catch (const std::invalid_argument& e) {
      fail(p, e.what());
    }
  }
  attach_scan_event(d);
  return d;
}

Output parse_output(const Value& v) {
  Fields f(v, "out");
  Output out;
  out.state = f.choice<ControllerState>("state", enum_names<ControllerState, 6>());
  if (f.maybe("wake_at")) out.wake_at = f.time("wake_at");
  if (const Value* list = f.maybe("commands")) {
    if (!list->is(Kind::kArray)) fail("out.commands", "expected a list");
    for (std::size_t i = 0; i < list->items.size(); ++i) {
      out.commands.push_back(
          parse_command(list->items[i], "out.commands[" + std::to_string(i) + "]"));
    }
  }
  if (const Value* list = f.maybe("diagnostics")) {
    if (!list->is(Kind::kArray)) fail("out.diagnostics", "expected a list");
    for (std::size_t i = 0; i < list->items.size(); ++i) {
      out.diagnostics.push_back(
          parse_diagnostic(list->items[i], "out.diagnostics[" + std::to_string(i) + "]"));
    }
  }
  f.done();
  return out;
}

// Times are from the run's start: no run is this long (sim.max_time_s's limit; the rig stops
// after 30 min). A time beyond it is corrupt, such as INT64_MAX.
constexpr Duration kMaxRunTime = std::chrono::hours(24 * 12);

/// The inputs that arrive in time order: each stage's and the laser's own thread, the oracle,
/// the harness's clock (timer ticks and operator requests) and the camera.
std::size_t time_source(const Input& input) {
  if (const auto* a = std::get_if<AxisState>(&input)) return a->axis == AxisId::kX ? 0 : 1;
  if (std::holds_alternative<DisplacementSample>(input)) return 2;
  if (std::holds_alternative<ZRequest>(input)) return 3;
  if (std::holds_alternative<CameraWindow>(input)) return 5;
  return 4;
}

constexpr std::array<std::string_view, 6> kTimeSourceNames = {
    "X stage state", "Z stage state", "laser sample", "Z request", "tick or operator request",
    "camera window"};

std::string seconds(Time t) {
  std::ostringstream os;
  os.precision(12);
  os << to_seconds(t) << " s";
  return os.str();
}

}  // namespace

EventRecord parse_event_record(std::string_view line) {
  const Value root = parse_json(line);
  Fields f(root, "");
  EventRecord r;
  try {
    r.index = to_uint64(f.need("n"));
  } catch (const std::invalid_argument& e) {
    fail("n", e.what());
  }
  r.input = parse_input(f.need("in"));
  r.output = parse_output(f.need("out"));
  f.done();
  take_result_diagnostics(r.output, time_of(r.input));
  return r;
}

EventLog parse_event_log(std::string_view text, const std::string& name_for_errors) {
  EventLog log;
  std::size_t start = 0;
  std::size_t line_no = 0;
  struct Seen {
    Time t;
    std::size_t line;
  };
  std::array<std::optional<Seen>, kTimeSourceNames.size()> last_time;
  while (start < text.size()) {
    ++line_no;
    const std::size_t nl = text.find('\n', start);
    const bool last_unterminated = nl == std::string_view::npos;
    const std::string_view line =
        text.substr(start, last_unterminated ? std::string_view::npos : nl - start);
    start = last_unterminated ? text.size() : nl + 1;
    const std::string where = name_for_errors + ":" + std::to_string(line_no) + ": ";
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) {
      throw InputError(where + "empty line (every line is one record)");
    }
    EventRecord r;
    try {
      r = parse_event_record(line);
    } catch (const InputError& e) {
      if (last_unterminated) {
        log.truncated_final_record =
            where + "truncated final record, not replayed (" + e.what() + ")";
        break;
      }
      throw InputError(where + e.what());
    }
    if (r.index != log.records.size()) {
      throw InputError(where + "record n=" + std::to_string(r.index) +
                       " out of sequence (expected n=" + std::to_string(log.records.size()) + ")");
    }
    const Time t = time_of(r.input);
    const char* t_key =
        std::holds_alternative<DisplacementSample>(r.input) ? "in.t_arrival" : "in.t";
    if (t.time_since_epoch() > kMaxRunTime || t.time_since_epoch() < -kMaxRunTime) {
      throw InputError(where + t_key + ": " + seconds(t) + " is not a time of a run (more than " +
                       seconds(Time(kMaxRunTime)) + " from its start)");
    }
    if (const auto* laser = std::get_if<DisplacementSample>(&r.input);
        laser && laser->t_sample > laser->t_arrival) {
      throw InputError(where + "in.t: " + seconds(laser->t_sample) +
                       ", after the sample arrived (in.t_arrival " + seconds(t) + ")");
    }
    auto& last = last_time[time_source(r.input)];
    if (last && t < last->t) {
      throw InputError(where + t_key + ": " + seconds(t) + " is before the previous " +
                       std::string(kTimeSourceNames[time_source(r.input)]) + "'s " +
                       seconds(last->t) + " (line " + std::to_string(last->line) +
                       "): time never goes backwards");
    }
    last = Seen{t, line_no};
    log.records.push_back(std::move(r));
  }
  return log;
}

EventLog read_event_log(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the event log");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_event_log(text.str(), path);
}

}  // namespace lf

// `linefocus rig jog`: one axis, by a relative amount or to an absolute position, inside the
// rig file's limits (Z: the safe range); waits until the stage stops and prints where it is.
// `linefocus rig where`: both axes' positions, moving nothing.
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

#include "cli_args.h"
#include "cli_options.h"
#include "embedded_scene.h"
#include "emulated_rig.h"
#include "interrupt_flag.h"
#include "lf/core/input_error.h"
#include "rig_command.h"
#include "rig_devices.h"
#include "run_config.h"

namespace lf::app {
namespace {

/// Captures the one state a report() pushes.
class StateInbox final : public Inbox {
 public:
  void push(const Input& input) override {
    if (const auto* s = std::get_if<AxisState>(&input)) state = *s;
  }
  std::optional<AxisState> state;
};

/// A --to or --by value, with the text the user gave for messages.
struct JogValue {
  std::string option;
  std::string text;
  double value = 0.0;  ///< inf or NaN where the text names no finite double ("inf", "1e309")
};

JogValue jog_value(const std::string& option, const std::string& v) {
  // strtod rather than stod: a number too large for a double is infinite here, refused below
  // with the range, where stod throws and would call it no number.
  char* end = nullptr;
  const double d = std::strtod(v.c_str(), &end);
  if (v.empty() || std::isspace(static_cast<unsigned char>(v.front())) ||
      end != v.c_str() + v.size()) {
    throw InputError(option + " " + v + ": not a number");
  }
  return {option, v, d};
}

/// The axis a jog moves: its stage, the range a target must stay in and the names messages give.
struct JogAxis {
  AxisId id = AxisId::kZ;
  const RigStage* stage = nullptr;
  std::int64_t lo_counts = 0;
  std::int64_t hi_counts = 0;
  const char* name = "";
  const char* range_name = "";
  bool in_mm = false;
  double counts_per_value = 1.0;  ///< counts per unit of --by/--to (counts_per_mm with --mm)
};

/// X: its limits; Z: the rig file's safe range, narrower than the stage's.
JogAxis jog_axis(const RigFile& rig, AxisId id, bool in_mm) {
  const bool x = id == AxisId::kX;
  JogAxis a;
  a.id = id;
  a.stage = x ? &rig.x : &rig.z;
  a.lo_counts = x ? rig.x.limit_min_counts : rig.z_safe_min_counts;
  a.hi_counts = x ? rig.x.limit_max_counts : rig.z_safe_max_counts;
  a.name = x ? "x" : "z";
  a.range_name = x ? "x limits" : "z_safe_range";
  a.in_mm = in_mm;
  a.counts_per_value = in_mm ? a.stage->counts_per_mm : 1.0;
  return a;
}

/// Refuses a target outside the axis's range, or a value that is not finite, naming the value as
/// the user gave it and the range in the jog's units. start: where the stage is, for --by
/// (nullopt before it is read).
void check_jog_target(const JogAxis& a, const JogValue& v, double target_counts,
                      std::optional<std::int64_t> start) {
  const std::int64_t lo = a.lo_counts;
  const std::int64_t hi = a.hi_counts;
  const double counts_per_mm = a.stage->counts_per_mm;
  const bool finite = std::isfinite(v.value) && std::isfinite(target_counts);
  if (finite && std::round(target_counts) >= static_cast<double>(lo) &&
      std::round(target_counts) <= static_cast<double>(hi)) {
    return;
  }
  const std::string unit = a.in_mm ? " mm" : "";
  const std::string counts = std::to_string(lo) + ".." + std::to_string(hi) + " counts";
  const std::string range =
      std::string("the ") + a.range_name + " " +
      (a.in_mm ? fmt("%.3f", static_cast<double>(lo) / counts_per_mm) + ".." +
                     fmt("%.3f", static_cast<double>(hi) / counts_per_mm) + " mm (" + counts + ")"
               : counts);
  std::string problem;
  if (!std::isfinite(v.value)) {
    problem =
        " is not a finite number: give one that keeps " + std::string(a.name) + " within " + range;
  } else if (!start) {
    problem = " is outside " + range;
  } else {
    const double scale = a.in_mm ? counts_per_mm : 1.0;
    const char* f = a.in_mm ? "%+.3f" : "%+.0f";
    problem = " from " + std::to_string(*start) + " counts would leave " + range + ": " + v.option +
              " " + fmt(f, static_cast<double>(lo - *start) / scale) + ".." +
              fmt(f, static_cast<double>(hi - *start) / scale) + unit + " from here";
  }
  throw InputError("rig jog: " + std::string(a.name) + " " + v.option + " " + v.text + unit +
                   problem);
}

struct JogOptions {
  std::optional<AxisId> axis;
  std::optional<JogValue> by, to;
  bool in_mm = false;
};

HelpText rig_jog_help() {
  HelpText h;
  h.examples = {"linefocus rig --emulate jog z --by 1 --mm    # one axis, prints the position",
                "linefocus rig --emulate jog z --to 1000000  # back to where the twin's Z starts"};
  h.usage = {"linefocus rig [--config RIG.yaml] [--emulate] jog x|z (--by N | --to N) [--mm]"};
  h.synopsis = "jog x|z (--by N | --to N) [--mm]";
  h.about =
      "Moves one axis by N or to N counts (mm with --mm) inside its limits (Z: the rig file's "
      "safe\nrange), waits until it stops and prints the position. A target outside them is "
      "refused before\nanything moves.\n";
  return h;
}

void add_jog_options(CLI::App& app, JogOptions& o) {
  add_value(
      app, "AXIS",
      [&o](const std::string& v) {
        if (v != "x" && v != "z") throw InputError("rig jog: the axis is x or z, not '" + v + "'");
        o.axis = v == "x" ? AxisId::kX : AxisId::kZ;
      },
      "", "");  // in the usage
  add_value(
      app, "--by", [&o](const std::string& v) { o.by = jog_value("--by", v); }, "N",
      "move by N counts (mm with --mm) from where the axis is");
  add_value(
      app, "--to", [&o](const std::string& v) { o.to = jog_value("--to", v); }, "N",
      "move to N counts (mm with --mm)");
  add_flag(app, "--mm", o.in_mm, "N in mm");
}

/// --emulate: the twin behind XIMC emulators on pseudo-terminals. It must outlive the devices
/// opened on them; the members are in the order they are built.
struct JogTwin {
  std::optional<sim::Scene> scene;
  std::optional<EmulatedRig> emulated;
  RunConfig cfg;
};

/// The rig file's ports, or with --emulate those of the twin it starts.
RigPorts stage_ports(const RigFile& rig, bool emulate, const hw::RealtimeClock& clock,
                     JogTwin& twin) {
  const RigPorts ports{rig.laser_port, rig.x.port, rig.z.port};
  if (!emulate) return ports;
  if (rig.x.type != "ximc" || rig.z.type != "ximc") {
    throw InputError("rig --emulate emulates XIMC stages only (the rig file names a zaber stage)");
  }
  twin.scene = sim::load_scene_from_string(kEmbeddedLegoYaml, "(embedded) scenes/lego.yaml");
  twin.cfg.sim.render_cube = false;
  twin.emulated.emplace(*twin.scene, twin.cfg.rig, twin.cfg.sim, nullptr, clock);
  return twin.emulated->ports();
}

AxisState read_axis_state(hw::StageLink& link, const hw::RealtimeClock& clock) {
  StateInbox got;
  link.axis->report(clock.now(), got);
  if (const auto problem = link.link_problem(); problem || !got.state) {
    throw std::runtime_error(link.name + ": " + problem.value_or("no state"));
  }
  return *got.state;
}

/// The target in counts, refused if --by would take the axis out of its range from `start`.
std::int64_t jog_target_counts(const JogAxis& axis, const JogOptions& o, const AxisState& start) {
  const double target_counts =
      o.by ? static_cast<double>(start.position_counts) + o.by->value * axis.counts_per_value
           : o.to->value * axis.counts_per_value;
  if (o.by) check_jog_target(axis, *o.by, target_counts, start.position_counts);
  return static_cast<std::int64_t>(std::round(target_counts));
}

void send_jog_move(hw::StageLink& link, const JogAxis& axis, const hw::RealtimeClock& clock,
                   std::int64_t target_counts) {
  link.axis->command(set_speed(axis.id, axis.stage->jog_speed), clock.now());
  link.axis->command(move_absolute(axis.id, target_counts), clock.now());
  if (const auto problem = link.link_problem()) {
    throw std::runtime_error(link.name + ": " + *problem);
  }
}

/// The state once the axis has stopped; nullopt when interrupted (the axis is then stopped).
std::optional<AxisState> wait_until_stopped(hw::StageLink& link, const JogAxis& axis,
                                            const hw::RealtimeClock& clock, const AxisState& start,
                                            std::int64_t target_counts,
                                            const std::atomic<bool>& interrupted) {
  // Generous: the distance at the jog speed (steps/s on XIMC), twice, plus ramps.
  const double expected_s = std::abs(static_cast<double>(target_counts - start.position_counts)) /
                            static_cast<double>(axis.stage->jog_speed);
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::milliseconds(static_cast<long>(2000 * expected_s + 10000));
  AxisState now_state = read_axis_state(link, clock);
  // The first status can predate the move's start: wait until it moved or the target is reached.
  while (std::chrono::steady_clock::now() < deadline) {
    if (interrupted) {
      link.axis->command(stop_axis(axis.id), clock.now());
      std::cerr << "linefocus: rig jog interrupted: " << axis.name << " stopped at "
                << read_axis_state(link, clock).position_counts << " counts\n";
      return std::nullopt;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    now_state = read_axis_state(link, clock);
    if (!now_state.moving && (now_state.position_counts != start.position_counts ||
                              target_counts == start.position_counts)) {
      break;
    }
  }
  if (now_state.moving) {
    link.axis->command(stop_axis(axis.id), clock.now());
    throw std::runtime_error(link.name + ": still moving after the expected time; stopped");
  }
  return now_state;
}

void print_moved(const JogAxis& axis, const AxisState& start, const AxisState& end) {
  const double moved = static_cast<double>(end.position_counts - start.position_counts);
  std::cout << axis.name << ": " << end.position_counts << " counts (moved " << fmt("%+.0f", moved)
            << " counts, " << fmt("%+.3f", moved / axis.stage->counts_per_mm) << " mm)\n";
}

int run_rig_jog(const RigGlobalOptions& global, const JogOptions& o) {
  require_rig_mode(global);
  if (!o.axis) throw InputError("rig jog: name the axis, x or z");
  if (o.by.has_value() == o.to.has_value()) {
    throw InputError("rig jog: give exactly one of --by, --to");
  }
  const RigFile rig =
      global.config.empty() ? RigFile::thesis_defaults() : load_rig_file(global.config);
  const JogAxis axis = jog_axis(rig, *o.axis, o.in_mm);
  // In double until it is known to lie in the range: no conversion to counts can overflow. An
  // absolute target is refused before any device is opened.
  if (o.to) check_jog_target(axis, *o.to, o.to->value * axis.counts_per_value, std::nullopt);
  if (o.by && !std::isfinite(o.by->value)) {
    check_jog_target(axis, *o.by, o.by->value, std::nullopt);
  }

  const hw::RealtimeClock clock;
  JogTwin twin;
  const RigPorts ports = stage_ports(rig, global.emulate, clock, twin);
  RigDevices devices(rig, ports, clock, /*with_laser=*/false);
  hw::StageLink& link = devices.stage(axis.id);
  const AxisState start = read_axis_state(link, clock);
  const std::int64_t target_counts = jog_target_counts(axis, o, start);
  const std::atomic<bool>& interrupted = install_interrupt_flag();
  send_jog_move(link, axis, clock, target_counts);
  const auto end = wait_until_stopped(link, axis, clock, start, target_counts, interrupted);
  if (!end) return 130;
  print_moved(axis, start, *end);
  if (twin.emulated) twin.emulated->finish(rig.z_safe_min_counts, rig.z_safe_max_counts);
  return 0;
}

/// One axis as `rig where` prints it: counts, mm, the range it may move in, its limit switches.
void print_where(const JogAxis& axis, const AxisState& s) {
  const double per_mm = axis.stage->counts_per_mm;
  const char* switches = s.limit_low    ? "low-end switch closed"
                         : s.limit_high ? "high-end switch closed"
                                        : "limit switches open";
  std::cout << axis.name << ": " << s.position_counts << " counts ("
            << fmt("%.3f", static_cast<double>(s.position_counts) / per_mm) << " mm at "
            << fmt("%g", per_mm) << " counts/mm), " << (s.moving ? "moving" : "at rest") << ", "
            << switches << "; " << axis.range_name << " " << axis.lo_counts << ".."
            << axis.hi_counts << " counts\n";
}

int run_rig_where(const RigGlobalOptions& global) {
  require_rig_mode(global);
  const RigFile rig =
      global.config.empty() ? RigFile::thesis_defaults() : load_rig_file(global.config);
  const hw::RealtimeClock clock;
  JogTwin twin;
  const RigPorts ports = stage_ports(rig, global.emulate, clock, twin);
  RigDevices devices(rig, ports, clock, /*with_laser=*/false);
  for (const AxisId id : {AxisId::kX, AxisId::kZ}) {
    print_where(jog_axis(rig, id, true), read_axis_state(devices.stage(id), clock));
  }
  if (twin.emulated) twin.emulated->finish(rig.z_safe_min_counts, rig.z_safe_max_counts);
  return 0;
}

}  // namespace

Command add_rig_where(CLI::App& rig, std::shared_ptr<const RigGlobalOptions> global) {
  HelpText h;
  h.examples = {"linefocus rig --emulate where"};
  h.usage = {"linefocus rig [--config RIG.yaml] [--emulate] where"};
  h.synopsis = "where";
  h.about =
      "Reads both stages and prints where they are, in counts and in mm (the rig file's counts "
      "per mm),\nwhether they move, their limit switches and the range each may be jogged in. "
      "Moves nothing.\n";
  CLI::App& app = add_command(rig, "where", "print both axes' positions in counts and mm", h);
  return {&app, [global] { return run_rig_where(*global); }};
}

Command add_rig_jog(CLI::App& rig, std::shared_ptr<const RigGlobalOptions> global) {
  auto opt = std::make_shared<JogOptions>();
  CLI::App& app = add_command(rig, "jog",
                              "move one axis by N or to N counts (mm with --mm) inside its limits "
                              "(Z: the safe range), wait until it stops and print the position",
                              rig_jog_help());
  add_jog_options(app, *opt);
  return {&app, [global, opt] { return run_rig_jog(*global, *opt); }};
}

}  // namespace lf::app

// `linefocus rig jog`: one axis, by a relative amount or to an absolute position, inside the
// rig file's limits (Z: the safe range); waits until the stage stops and prints where it is.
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

/// Refuses a target outside lo..hi, or a value that is not finite, naming the value as the user
/// gave it and the range in the jog's units. start: where the stage is, for --by (nullopt before
/// it is read).
void check_jog_target(const JogValue& v, double target_counts, const char* axis, std::int64_t lo,
                      std::int64_t hi, const char* range_name, bool in_mm, double counts_per_mm,
                      std::optional<std::int64_t> start) {
  const bool finite = std::isfinite(v.value) && std::isfinite(target_counts);
  if (finite && std::round(target_counts) >= static_cast<double>(lo) &&
      std::round(target_counts) <= static_cast<double>(hi)) {
    return;
  }
  const std::string unit = in_mm ? " mm" : "";
  const std::string counts = std::to_string(lo) + ".." + std::to_string(hi) + " counts";
  const std::string range =
      std::string("the ") + range_name + " " +
      (in_mm ? fmt("%.3f", static_cast<double>(lo) / counts_per_mm) + ".." +
                   fmt("%.3f", static_cast<double>(hi) / counts_per_mm) + " mm (" + counts + ")"
             : counts);
  std::string problem;
  if (!std::isfinite(v.value)) {
    problem =
        " is not a finite number: give one that keeps " + std::string(axis) + " within " + range;
  } else if (!start) {
    problem = " is outside " + range;
  } else {
    const double scale = in_mm ? counts_per_mm : 1.0;
    const char* f = in_mm ? "%+.3f" : "%+.0f";
    problem = " from " + std::to_string(*start) + " counts would leave " + range + ": " + v.option +
              " " + fmt(f, static_cast<double>(lo - *start) / scale) + ".." +
              fmt(f, static_cast<double>(hi - *start) / scale) + unit + " from here";
  }
  throw InputError("rig jog: " + std::string(axis) + " " + v.option + " " + v.text + unit +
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

int run_rig_jog(const RigGlobalOptions& global, const JogOptions& o) {
  require_rig_mode(global);
  const std::optional<AxisId> axis = o.axis;
  const std::optional<JogValue>& by = o.by;
  const std::optional<JogValue>& to = o.to;
  const bool in_mm = o.in_mm;
  if (!axis) throw InputError("rig jog: name the axis, x or z");
  if (by.has_value() == to.has_value()) throw InputError("rig jog: give exactly one of --by, --to");

  const RigFile rig = global.config.empty() ? RigFile::thesis_defaults() : load_rig_file(global.config);
  const RigStage& st = *axis == AxisId::kX ? rig.x : rig.z;
  const std::int64_t lo = *axis == AxisId::kX ? rig.x.limit_min_counts : rig.z_safe_min_counts;
  const std::int64_t hi = *axis == AxisId::kX ? rig.x.limit_max_counts : rig.z_safe_max_counts;
  const char* name = *axis == AxisId::kX ? "x" : "z";
  const char* range_name = *axis == AxisId::kZ ? "z_safe_range" : "x limits";
  const double scale = in_mm ? st.counts_per_mm : 1.0;
  // In double until it is known to lie in the range: no conversion to counts can overflow. An
  // absolute target is refused before any device is opened.
  if (to) {
    check_jog_target(*to, to->value * scale, name, lo, hi, range_name, in_mm, st.counts_per_mm,
                     std::nullopt);
  }
  if (by && !std::isfinite(by->value)) {
    check_jog_target(*by, by->value, name, lo, hi, range_name, in_mm, st.counts_per_mm,
                     std::nullopt);
  }

  const hw::RealtimeClock clock;
  std::optional<sim::Scene> scene;
  std::optional<EmulatedRig> emulated;
  RunConfig cfg;
  RigPorts ports{rig.laser_port, rig.x.port, rig.z.port};
  if (global.emulate) {
    if (rig.x.type != "ximc" || rig.z.type != "ximc") {
      throw InputError("rig --emulate emulates XIMC stages only (the rig file names a zaber stage)");
    }
    scene = sim::load_scene_from_string(kEmbeddedLegoYaml, "(embedded) scenes/lego.yaml");
    cfg.sim.render_cube = false;
    emulated.emplace(*scene, cfg.rig, cfg.sim, nullptr, clock);
    ports = emulated->ports();
  }
  RigDevices devices(rig, ports, clock, /*with_laser=*/false);
  hw::StageLink& link = devices.stage(*axis);
  auto read = [&]() -> AxisState {
    StateInbox got;
    link.axis->report(clock.now(), got);
    if (const auto problem = link.link_problem(); problem || !got.state) {
      throw std::runtime_error(link.name + ": " + problem.value_or("no state"));
    }
    return *got.state;
  };
  const AxisState start = read();
  const double target_counts =
      by ? static_cast<double>(start.position_counts) + by->value * scale : to->value * scale;
  if (by) {
    check_jog_target(*by, target_counts, name, lo, hi, range_name, in_mm, st.counts_per_mm,
                     start.position_counts);
  }
  const auto target = static_cast<std::int64_t>(std::round(target_counts));
  const std::atomic<bool>& interrupted = install_interrupt_flag();
  link.axis->command(set_speed(*axis, st.jog_speed), clock.now());
  link.axis->command(move_absolute(*axis, target), clock.now());
  if (const auto problem = link.link_problem()) throw std::runtime_error(link.name + ": " + *problem);
  // Generous: the distance at the jog speed (steps/s on XIMC), twice, plus ramps.
  const double expected_s =
      std::abs(static_cast<double>(target - start.position_counts)) / static_cast<double>(st.jog_speed);
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::milliseconds(static_cast<long>(2000 * expected_s + 10000));
  AxisState now_state = read();
  // The first status can predate the move's start: wait until it moved or the target is reached.
  while (std::chrono::steady_clock::now() < deadline) {
    if (interrupted) {
      link.axis->command(stop_axis(*axis), clock.now());
      std::cerr << "linefocus: rig jog interrupted: " << name << " stopped at "
                << read().position_counts << " counts\n";
      return 130;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    now_state = read();
    if (!now_state.moving && (now_state.position_counts != start.position_counts ||
                              target == start.position_counts)) {
      break;
    }
  }
  if (now_state.moving) {
    link.axis->command(stop_axis(*axis), clock.now());
    throw std::runtime_error(link.name + ": still moving after the expected time; stopped");
  }
  const double moved = static_cast<double>(now_state.position_counts - start.position_counts);
  std::cout << name << ": " << now_state.position_counts << " counts (moved " << fmt("%+.0f", moved)
            << " counts, " << fmt("%+.3f", moved / st.counts_per_mm) << " mm)\n";
  if (emulated) emulated->finish(rig.z_safe_min_counts, rig.z_safe_max_counts);
  return 0;
}

}  // namespace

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

#include "rig_command.h"

#include <filesystem>
#include <vector>

#include "cli_options.h"
#include "lf/core/input_error.h"

namespace lf::app {
namespace {

HelpText rig_help() {
  HelpText h;
  h.examples = {
      "linefocus rig --emulate scan scenes/lego.yaml --no-cube   # the twin behind emulators",
      "linefocus rig --emulate jog z --by 1 --mm                 # one axis, prints the position"};
  h.usage = {"linefocus rig [--config RIG.yaml] [--emulate] COMMAND [options]"};
  h.synopsis = "rig COMMAND";
  h.expand_commands = true;
  h.about =
      R"(
Hardware mode: the same controller as 'linefocus scan', driven by the wall clock through the
real serial drivers (optoNCDT 1302 laser, Standa XIMC or Zaber stages) and the real-time
harness. The run folder is the same as a simulated scan's and replays with 'linefocus replay'.
'linefocus rig COMMAND --help' shows one command.
)";
  h.footer =
      R"(safety: every Z target is clamped to the safe range before a byte is sent (a warning says so);
a lost connection, a stage that stops answering, reports a fault or closes a limit switch, or a
laser silent or without a valid reading for longer than the rig file's limits stops X and Z,
ends the scan with one message and exit code 1, and keeps everything written so far in
<run folder>.partial (events.jsonl, lines.csv, refocus.csv, the cube's lines and their times).
Ctrl-C does the same with exit code 130. harness.yaml in the run folder records the end, its
reason and every warning.

exit codes: 0 success, 1 runtime failure or stopped run, 2 bad usage or bad input, 130 Ctrl-C.
)";
  return h;
}

void add_rig_modes(CLI::App& rig, RigGlobalOptions& g) {
  add_value(
      rig, "--config",
      [&g](const std::string& v) {
        std::error_code ec;
        if (!std::filesystem::exists(v, ec)) throw InputError("--config " + v + ": no such file");
        g.config = v;
      },
      "RIG.yaml",
      "ports, baud rates, device types, axis limits, Z safe range and watchdog limits "
      "(documented example: rig/thesis_rig.yaml). Without it: the thesis rig's numbers, which "
      "only make sense with --emulate (no ports are set)")
      ->group("modes");
  add_flag(rig, "--emulate", g.emulate,
           "no hardware: the digital twin (the simulator's stages, laser and camera) runs in "
           "wall-clock time behind byte-exact protocol emulators on pseudo-terminals, and the "
           "real drivers talk to those. With --config the file's limits are used and its ports "
           "ignored")
      ->group("modes");
}

}  // namespace

void require_rig_mode(const RigGlobalOptions& global) {
  if (!global.emulate && global.config.empty()) {
    throw InputError("rig: give --config RIG.yaml for real ports, or --emulate");
  }
}

Command add_rig_command(CLI::App& root) {
  auto global = std::make_shared<RigGlobalOptions>();
  CLI::App& rig = add_command(
      root, "rig", "hardware mode: scan, jog, where, calibrate, focus (real ports or --emulate)",
      rig_help());
  add_rig_modes(rig, *global);
  const std::vector<Command> commands = {add_rig_scan(rig, global),  add_rig_jog(rig, global),
                                         add_rig_where(rig, global), add_rig_calibrate(rig, global),
                                         add_rig_focus(rig, global), add_rig_cube_lines(rig)};
  return {&rig, [&rig, commands] { return run_selected(rig, commands); }};
}

}  // namespace lf::app

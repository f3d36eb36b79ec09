#include "rig_command.h"

#include <iostream>

#include "cli_args.h"
#include "lf/core/input_error.h"

namespace lf::app {

void print_rig_help() {
  std::cout << R"(usage: linefocus rig [--config RIG.yaml] [--emulate] COMMAND [options]

Hardware mode: the same controller as 'linefocus scan', driven by the wall clock through the
real serial drivers (optoNCDT 1302 laser, Standa XIMC or Zaber stages) and the real-time
harness. The run folder is the same as a simulated scan's and replays with 'linefocus replay'.

modes:
  --config RIG.yaml   ports, baud rates, device types, axis limits, Z safe range and watchdog
                      limits (documented example: rig/thesis_rig.yaml). Without it: the thesis
                      rig's numbers, which only make sense with --emulate (no ports are set)
  --emulate           no hardware: the digital twin (the simulator's stages, laser and camera)
                      runs in wall-clock time behind byte-exact protocol emulators on
                      pseudo-terminals, and the real drivers talk to those. With --config the
                      file's limits are used and its ports ignored

commands:
  scan [SCENE.yaml]   pre-run and scan (SCENE only with --emulate; default scenes/lego.yaml)
      --controller NAME   none | thesis | thesis-compat | planned | pause-and-adjust, as for
                          'linefocus scan' (the oracles need the simulator) (default thesis)
      --speed SPEED       normal | high                                   (default normal)
      --seed N            the twin's random seed (--emulate)              (default 1)
      --set KEY=VALUE     any 'linefocus scan --help-keys' key, repeatable
      --calibration FILE  as for 'linefocus scan'
      --out DIR           run folder (default runs/rig-[emulated-]<scene>-<controller>-<speed>,
                          _2, _3 ... appended when taken); an existing DIR is refused
      --force             replace an existing --out DIR that is a run folder of ours
      --no-cube           --emulate: do not render the twin's camera cube (metrics still come
                          from the world's true state)
      --fault KIND:S      --emulate: S seconds (0..1800) after the camera starts, inject
                          laser-unplug, laser-garbage, z-silent, z-limit or x-silent (shows
                          the watchdog)
  jog x|z (--by N | --to N) [--mm]
                      move one axis by N or to N counts (mm with --mm) inside its limits (Z:
                      the safe range), wait until it stops and print the position
  cube-lines RUN      cube_lines.csv again for a run folder a real camera recorded into, from
                      the camera's journal (cube_line_times.csv) and events.jsonl: for the
                      folder a run left when the program died (a scan that ends, even stopped,
                      writes it itself)
  calibrate, focus    not supported in rig mode yet (use them on the twin: 'linefocus
                      calibrate', 'linefocus focus')

safety: every Z target is clamped to the safe range before a byte is sent (a warning says so);
a lost connection, a stage that stops answering, reports a fault or closes a limit switch, or a
laser silent or without a valid reading for longer than the rig file's limits stops X and Z,
ends the scan with one message and exit code 1, and keeps everything written so far in
<run folder>.partial (events.jsonl, lines.csv, refocus.csv, the cube's lines and their times).
Ctrl-C does the same with exit code 130. harness.yaml in the run folder records the end, its
reason and every warning.

exit codes: 0 success, 1 runtime failure or stopped run, 2 bad usage or bad input, 130 Ctrl-C.
)";
}

int run_rig_command(const std::vector<std::string>& args) {
  RigGlobalOptions global;
  std::size_t i = 0;
  for (; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      print_rig_help();
      return 0;
    }
    if (a == "--config") {
      global.config = need_value(args, i);
    } else if (a == "--emulate") {
      global.emulate = true;
    } else {
      break;
    }
  }
  if (i >= args.size()) {
    throw InputError("rig: missing command: scan, jog, cube-lines (see 'linefocus rig --help')");
  }
  const std::string command = args[i];
  const std::vector<std::string> rest(args.begin() + static_cast<std::ptrdiff_t>(i) + 1, args.end());
  for (const auto& a : rest) {
    if (a == "--help" || a == "-h") {
      print_rig_help();
      return 0;
    }
  }
  if (command == "cube-lines") return run_rig_cube_lines(rest);
  if (!global.emulate && global.config.empty()) {
    throw InputError("rig: give --config RIG.yaml for real ports, or --emulate");
  }
  if (command == "scan") return run_rig_scan(global, rest);
  if (command == "jog") return run_rig_jog(global, rest);
  if (command == "calibrate" || command == "focus") {
    throw InputError("rig " + command + " is not supported in rig mode yet (run 'linefocus " +
                     command + "' on the twin)");
  }
  throw InputError("rig: unknown command '" + command + "' (see 'linefocus rig --help')");
}

}  // namespace lf::app

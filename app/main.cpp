// linefocus: continuous autofocus for push-broom hyperspectral cameras — command line entry.
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "calibrate_command.h"
#include "compare_command.h"
#include "lf/core/input_error.h"
#include "fidelity_command.h"
#include "focus_command.h"
#include "passive_command.h"
#include "regress_command.h"
#include "replay_command.h"
#ifdef LF_WITH_RIG
#include "rig/rig_command.h"
#endif
#include "sweep_command.h"
#include "scan_command.h"

namespace {

void print_help() {
  std::cout << R"(usage: linefocus COMMAND [options]

linefocus keeps a push-broom (line-scanning) hyperspectral camera in focus while it scans curved,
sloped or stepped objects: a tilted laser ahead of the camera line maps the height profile and a
vertical stage refocuses the camera during the scan.

commands:
  scan [SCENE.yaml]   simulate a scan on the digital twin (default: scenes/lego.yaml)
                      'linefocus scan --help' for its options
  compare SCENE...    run controllers x speeds x seeds and tabulate them against the oracle
                      ('linefocus compare --help')
  sweep SCENE...      tune: a grid of config values, best settings per scene ('sweep --help')
  regress             regression runs against data/regression/baseline.yaml ('regress --help')
  fidelity            check the twin against the thesis's observations (F1-F10), one table
  calibrate WHAT      calibrate the rig (x-steps, laser-offset, tilt, z-velocity, all) into the
                      calibration file scans load ('linefocus calibrate --help')
  replay PATH         replay a run folder or a thesis log, open loop ('linefocus replay --help')
  focus [SCENE.yaml]  initial focusing: sweep Z, find the focus peak ('linefocus focus --help')
  passive SCENE.yaml  passive focus measures on a fixed-Z scan ('linefocus passive --help')
  rig COMMAND         hardware mode: scan or jog on real ports (--config RIG.yaml) or on the
                      emulated rig (--emulate) ('linefocus rig --help')

options:
  -h, --help          this help
  --version           print the version

exit codes: 0 success, 1 runtime failure, 2 bad usage or bad input.
)";
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
      print_help();
      return args.empty() ? 2 : 0;
    }
    if (args[0] == "--version") {
      std::cout << "linefocus 0.1.0\n";
      return 0;
    }
    const std::string command = args[0];
    args.erase(args.begin());
    if (command == "scan") return lf::app::run_scan_command(args);
    if (command == "compare") return lf::app::run_compare_command(args);
    if (command == "replay") return lf::app::run_replay_command(args);
    if (command == "fidelity") return lf::app::run_fidelity_command(args);
    if (command == "calibrate") return lf::app::run_calibrate_command(args);
    if (command == "sweep") return lf::app::run_sweep_command(args);
    if (command == "regress") return lf::app::run_regress_command(args);
    if (command == "focus") return lf::app::run_focus_command(args);
    if (command == "passive") return lf::app::run_passive_command(args);
#ifdef LF_WITH_RIG
    if (command == "rig") return lf::app::run_rig_command(args);
#endif
    std::cerr << "linefocus: error: unknown command '" << command << "' (see 'linefocus --help')\n";
    return 2;
  } catch (const lf::InputError& e) {
    std::cerr << "linefocus: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "linefocus: failed: " << e.what() << "\n";
    return 1;
  }
}

// linefocus: continuous autofocus for push-broom hyperspectral cameras — command line entry.
#include <iostream>

#include "calibrate_command.h"
#include "cli_app.h"
#include "compare_command.h"
#include "fidelity_command.h"
#include "focus_command.h"
#include "passive_command.h"
#include "regress_command.h"
#include "replay_command.h"
#ifdef LF_WITH_RIG
#include "rig/rig_command.h"
#endif
#include "scan_command.h"
#include "sweep_command.h"

namespace {

lf::app::HelpText root_help() {
  lf::app::HelpText h;
  h.examples = {
      "linefocus scan scenes/lego.yaml --no-cube     # one simulated scan, metrics and logs",
      "linefocus compare scenes/lego.yaml --seeds 3  # every controller against the oracle"};
  h.usage = {"linefocus COMMAND [options]"};
  h.about =
      R"(
linefocus keeps a push-broom (line-scanning) hyperspectral camera in focus while it scans curved,
sloped or stepped objects: a tilted laser ahead of the camera line maps the height profile and a
vertical stage refocuses the camera during the scan.
)";
  h.footer = R"('linefocus COMMAND --help' for a command's options.
exit codes: 0 success, 1 runtime failure, 2 bad usage or bad input.
)";
  return h;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App root("", "linefocus");
  lf::app::setup_root(root, root_help());
  root.set_version_flag("--version", "linefocus 0.1.0", "print the version");
  // `linefocus help`: the same as --help (hidden from the command list).
  CLI::App& help = lf::app::add_command(root, "help", "", {}, "");
  auto print_help = [&root] {
    std::cout << root.get_formatter()->make_help(&root, "", CLI::AppFormatMode::Normal);
  };
  const std::vector<lf::app::Command> commands = {
      lf::app::add_scan_command(root),
      lf::app::add_compare_command(root),
      lf::app::add_sweep_command(root),
      lf::app::add_regress_command(root),
      lf::app::add_fidelity_command(root),
      lf::app::add_calibrate_command(root),
      lf::app::add_replay_command(root),
      lf::app::add_focus_command(root),
      lf::app::add_passive_command(root),
#ifdef LF_WITH_RIG
      lf::app::add_rig_command(root),
#endif
      {&help,
       [&] {
         print_help();
         return 0;
       }},
  };
  // No command at all: the help, as a usage error.
  return lf::app::run_command_line(
      root, commands,
      [&] {
        print_help();
        return 2;
      },
      argc, argv);
}

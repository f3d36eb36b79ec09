#pragma once
// The command line's frame: `linefocus` and its commands as CLI11 apps, and how a parse ends, in
// help on stdout (exit 0), one usage-error line on stderr (exit 2), or the command's run.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "cli_help.h"

namespace lf::app {

/// A command: its CLI11 app and what runs once its arguments are parsed and checked (the exit
/// code; throws lf::InputError on bad input, found after parsing).
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

/// Sets up the `linefocus` app: -h/--help and the help layout.
void setup_root(CLI::App& root, HelpText help);

/// A command named name under parent: summary is its line in the parent's list, help its
/// --help. Unknown options and arguments beyond its own are refused after the parse, naming them.
/// group "" hides it from the list.
CLI::App& add_command(CLI::App& parent, const std::string& name, const std::string& summary,
                      HelpText help, const std::string& group = "commands");

/// After the parse: runs the one of `commands` (under parent) that was given; none given, `none`
/// if set, else lf::InputError ("rig: missing command: scan, jog, cube-lines").
int run_selected(const CLI::App& parent, const std::vector<Command>& commands,
                 const std::function<int()>& none = {});

/// Parses argv for root and runs the command it selected (run_selected, `none` when it names
/// none): the process's exit code. Help goes to stdout (exit 0); bad usage or input is one line
/// on stderr naming the problem (exit 2): an option or an argument the commands given do not
/// take ("unknown option --x (see 'linefocus scan --help')"), a bad or missing value; a runtime
/// failure is one line too (exit 1).
int run_command_line(CLI::App& root, const std::vector<Command>& commands,
                     const std::function<int()>& none, int argc, const char* const* argv);

}  // namespace lf::app

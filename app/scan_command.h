#pragma once
#include "cli_app.h"

namespace lf::app {

/// `linefocus scan`: one simulated scan into a run folder.
/// Adds it to root; its run returns the exit code, throws lf::InputError on bad usage or input.
Command add_scan_command(CLI::App& root);

}  // namespace lf::app

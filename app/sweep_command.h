#pragma once
#include "cli_app.h"

namespace lf::app {

/// `linefocus sweep`: a parameter grid over scenes and speeds, metrics only, on every core.
/// Adds it to root; its run returns the exit code, throws lf::InputError on bad usage or input.
Command add_sweep_command(CLI::App& root);

}  // namespace lf::app

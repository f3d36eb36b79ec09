#pragma once
#include "cli_app.h"

namespace lf::app {

/// `linefocus passive`: the focus measures over a fixed-Z scan.
/// Adds it to root; its run returns the exit code, throws lf::InputError on bad usage or input.
Command add_passive_command(CLI::App& root);

}  // namespace lf::app

#pragma once
#include "cli_app.h"

namespace lf::app {

/// `linefocus compare`: controllers x speeds x seeds on the twin, tabulated against the oracle.
/// Adds it to root; its run returns the exit code, throws lf::InputError on bad usage or input.
Command add_compare_command(CLI::App& root);

}  // namespace lf::app

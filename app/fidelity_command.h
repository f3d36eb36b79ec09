#pragma once
#include "cli_app.h"

namespace lf::app {

/// `linefocus fidelity`: runs every fidelity check and prints one table; exit 1 if any row is
/// outside its tolerance.
/// Adds it to root; its run returns the exit code, throws lf::InputError on bad usage or input.
Command add_fidelity_command(CLI::App& root);

}  // namespace lf::app

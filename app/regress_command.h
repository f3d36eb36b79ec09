#pragma once
#include "cli_app.h"

namespace lf::app {

/// `linefocus regress`: the regression runs against data/regression/baseline.yaml.
/// Adds it to root; its run returns the exit code, throws lf::InputError on bad usage or input.
Command add_regress_command(CLI::App& root);

}  // namespace lf::app

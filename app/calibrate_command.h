#pragma once
#include "cli_app.h"

namespace lf::app {

/// `linefocus calibrate`: a calibration procedure on the twin, into the calibration file.
/// Adds it to root; its run returns the exit code, throws lf::InputError on bad usage or input.
Command add_calibrate_command(CLI::App& root);

}  // namespace lf::app

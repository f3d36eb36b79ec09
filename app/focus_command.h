#pragma once
#include "cli_app.h"
#include "lf/sim/focus_sweep_run.h"
#include "run_config.h"

namespace lf::app {

/// `linefocus focus`: the initial focusing sweep on the twin. Adds the command to root; its run
/// returns the process exit code and throws lf::InputError on bad usage or input.
Command add_focus_command(CLI::App& root);

/// The sweep `linefocus focus` runs by default.
sim::FocusSweepRunConfig default_focus_sweep();

/// The default sweep for a camera of any number of bands (`scan --initial-focus`): the same
/// wavelengths.
sim::FocusSweepRunConfig focus_sweep_for(const sim::CameraParams& camera);

}  // namespace lf::app

#pragma once
#include "cli_app.h"
#include "lf/sim/focus_sweep_run.h"
#include "run_config.h"

namespace lf::app {

/// `linefocus focus`: the initial focusing sweep on the twin. Adds the command to root; its run
/// returns the process exit code and throws lf::InputError on bad usage or input.
Command add_focus_command(CLI::App& root);

/// The sweep `linefocus focus` runs by default (and `scan --initial-focus` uses).
sim::FocusSweepRunConfig default_focus_sweep();

/// For `scan --initial-focus`: runs the default sweep on the twin as cfg describes it (camera
/// starting rig.focus_offset_mm off) and returns the focal plane's offset from the surface under
/// the laser track when it ends: the scan's new rig.focus_offset_mm. Prints one summary line.
double initial_focus_offset_mm(const sim::Scene& scene, const RunConfig& cfg);

}  // namespace lf::app

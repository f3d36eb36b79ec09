#pragma once
#include <string>
#include <vector>

#include "lf/sim/focus_sweep_run.h"
#include "run_config.h"

namespace lf::app {

/// `linefocus focus`: returns the process exit code; throws lf::InputError on bad usage or input.
int run_focus_command(const std::vector<std::string>& args);
void print_focus_help();

/// The sweep `linefocus focus` runs by default (and `scan --initial-focus` uses).
sim::FocusSweepRunConfig default_focus_sweep();

/// For `scan --initial-focus`: runs the default sweep on the twin as cfg describes it (camera
/// starting rig.focus_offset_mm off) and returns the focal plane's offset from the surface under
/// the laser track when it ends: the scan's new rig.focus_offset_mm. Prints one summary line.
double initial_focus_offset_mm(const sim::Scene& scene, const RunConfig& cfg);

}  // namespace lf::app

#pragma once
#include <memory>
#include <string>

#include "cli_app.h"

namespace lf::app {

/// `linefocus rig`: hardware mode. Adds it and its commands to root; its run returns the exit
/// code and throws lf::InputError on bad usage or input.
Command add_rig_command(CLI::App& root);

/// Options every rig command shares (before the command: `rig --emulate scan`).
struct RigGlobalOptions {
  std::string config;  ///< rig.yaml; empty: the built-in thesis rig
  bool emulate = false;
};
/// Refuses a command that needs ports without --config or --emulate.
void require_rig_mode(const RigGlobalOptions& global);

/// The commands, added under rig; global is filled by the same parse.
Command add_rig_scan(CLI::App& rig, std::shared_ptr<const RigGlobalOptions> global);
Command add_rig_jog(CLI::App& rig, std::shared_ptr<const RigGlobalOptions> global);
Command add_rig_where(CLI::App& rig, std::shared_ptr<const RigGlobalOptions> global);
Command add_rig_calibrate(CLI::App& rig, std::shared_ptr<const RigGlobalOptions> global);
Command add_rig_focus(CLI::App& rig, std::shared_ptr<const RigGlobalOptions> global);
/// Needs no rig: reads and writes a run folder only.
Command add_rig_cube_lines(CLI::App& rig);

}  // namespace lf::app

#pragma once
#include <string>
#include <vector>

namespace lf::app {

/// `linefocus rig`: returns the exit code; throws lf::InputError on bad usage or input.
int run_rig_command(const std::vector<std::string>& args);
void print_rig_help();

/// Options every rig subcommand shares.
struct RigGlobalOptions {
  std::string config;  ///< rig.yaml; empty: the built-in thesis rig
  bool emulate = false;
};

int run_rig_scan(const RigGlobalOptions& global, const std::vector<std::string>& args);
int run_rig_jog(const RigGlobalOptions& global, const std::vector<std::string>& args);
/// Needs no rig: reads and writes a run folder only.
int run_rig_cube_lines(const std::vector<std::string>& args);

}  // namespace lf::app

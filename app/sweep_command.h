#pragma once
#include <string>
#include <vector>

namespace lf::app {

/// `linefocus sweep`: a parameter grid over scenes and speeds, metrics only, on every core.
int run_sweep_command(const std::vector<std::string>& args);

}  // namespace lf::app

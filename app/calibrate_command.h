#pragma once
#include <string>
#include <vector>

namespace lf::app {

/// `linefocus calibrate`: returns the process exit code; throws lf::InputError on bad usage.
int run_calibrate_command(const std::vector<std::string>& args);
void print_calibrate_help();

}  // namespace lf::app

#pragma once
#include <string>
#include <vector>

namespace lf::app {

/// `linefocus scan`: returns the process exit code; throws lf::InputError on bad usage or input.
int run_scan_command(const std::vector<std::string>& args);
void print_scan_help();

}  // namespace lf::app

#pragma once
#include <string>
#include <vector>

namespace lf::app {

/// `linefocus compare`: returns the process exit code; throws lf::InputError on bad usage or input.
int run_compare_command(const std::vector<std::string>& args);
void print_compare_help();

}  // namespace lf::app

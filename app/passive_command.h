#pragma once
#include <string>
#include <vector>

namespace lf::app {

/// `linefocus passive`: returns the process exit code; throws lf::InputError on bad usage or
/// input.
int run_passive_command(const std::vector<std::string>& args);
void print_passive_help();

}  // namespace lf::app

#pragma once
#include <string>
#include <vector>

namespace lf::app {

/// `linefocus replay`: returns the process exit code; throws lf::InputError on bad usage or input.
int run_replay_command(const std::vector<std::string>& args);
void print_replay_help();

}  // namespace lf::app

#pragma once
#include <string>
#include <vector>

namespace lf::app {

/// `linefocus fidelity`: runs every fidelity check and prints one table; exit 1 if any row is
/// outside its tolerance.
int run_fidelity_command(const std::vector<std::string>& args);

}  // namespace lf::app

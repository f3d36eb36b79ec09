#pragma once
#include <string>
#include <vector>

namespace lf::app {

/// `linefocus regress`: the regression runs against data/regression/baseline.yaml.
int run_regress_command(const std::vector<std::string>& args);

}  // namespace lf::app

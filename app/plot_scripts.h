#pragma once
// Runs the Python plotting scripts in scripts/ (matplotlib and numpy; plot_python.h says which
// interpreter).
#include <filesystem>
#include <string>

namespace lf::app {

/// Runs scripts/<script> <folder> with the Python choose_plot_python() picks. When no interpreter
/// has matplotlib and numpy it says so on one line, naming the missing module and the Debian
/// package, and returns true (the run itself is fine); false when the script ran and failed.
bool run_plot_script(const std::string& script, const std::filesystem::path& folder);

}  // namespace lf::app

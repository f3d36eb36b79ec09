#pragma once
// Runs the Python plotting scripts in scripts/ (Debian's python3-matplotlib and python3-numpy).
#include <filesystem>
#include <string>

namespace lf::app {

/// Runs /usr/bin/python3 scripts/<script> <folder>. When python3 or matplotlib/numpy are missing
/// it says how to install them and returns true (the run itself is fine); false when the script
/// ran and failed.
bool run_plot_script(const std::string& script, const std::filesystem::path& folder);

}  // namespace lf::app

#include "plot_scripts.h"

#include <sys/wait.h>

#include <cstdlib>
#include <iostream>

namespace lf::app {
namespace {

constexpr const char* kPython = "/usr/bin/python3";

// Single quotes for the shell, with embedded quotes closed, escaped and reopened.
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
}

int exit_code(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : -1; }

}  // namespace

bool run_plot_script(const std::string& script, const std::filesystem::path& folder) {
  std::cout.flush();  // the script's output comes after ours
  const std::string probe = std::string(kPython) + " -c 'import matplotlib, numpy' >/dev/null 2>&1";
  if (exit_code(std::system(probe.c_str())) != 0) {
    std::cerr << "linefocus: no plots: " << kPython << " with matplotlib and numpy is needed "
              << "(Debian/Ubuntu: sudo apt-get install python3-matplotlib python3-numpy), then "
              << "run: " << kPython << " " << LF_SCRIPTS_DIR << "/" << script << " "
              << folder.string() << "\n";
    return true;
  }
  const std::string cmd = std::string(kPython) + " " +
                          quoted(std::string(LF_SCRIPTS_DIR) + "/" + script) + " " +
                          quoted(folder.string());
  if (exit_code(std::system(cmd.c_str())) != 0) {
    std::cerr << "linefocus: " << script << " failed on " << folder.string() << "\n";
    return false;
  }
  return true;
}

}  // namespace lf::app

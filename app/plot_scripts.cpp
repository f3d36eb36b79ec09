#include "plot_scripts.h"

#include <sys/wait.h>

#include <cstdlib>
#include <iostream>

#include "plot_python.h"

namespace lf::app {
namespace {

int exit_code(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : -1; }

}  // namespace

bool run_plot_script(const std::string& script, const std::filesystem::path& folder) {
  std::cout.flush();  // the script's output comes after ours
  const std::string path = std::string(LF_SCRIPTS_DIR) + "/" + script;
  const PlotPython python = choose_plot_python(std::getenv("LINEFOCUS_PYTHON"));
  if (!python.command) {
    std::cerr << "linefocus: no plots: " << python.problem << "; then run " << path << " "
              << folder.string() << "\n";
    return true;
  }
  const std::string cmd = shell_quoted(*python.command) + " " + shell_quoted(path) + " " +
                          shell_quoted(folder.string());
  if (exit_code(std::system(cmd.c_str())) != 0) {
    std::cerr << "linefocus: " << script << " failed on " << folder.string() << "\n";
    return false;
  }
  return true;
}

}  // namespace lf::app

#pragma once
// Which Python runs the plotting scripts. A `python3` first on the PATH (pyenv, conda, a venv)
// often lacks the Debian packages the scripts need while /usr/bin/python3 has them, so the
// interpreter is the first that imports them: $LINEFOCUS_PYTHON when set (then only that one),
// else `python3` on the PATH, else /usr/bin/python3.
#include <optional>
#include <string>
#include <vector>

namespace lf::app {

/// The modules every script in scripts/ needs, each with the Debian package that has it.
struct PythonModule {
  std::string name;
  std::string debian_package;
};
const std::vector<PythonModule>& plot_modules();

struct PlotPython {
  /// The command to run the scripts with; empty when no interpreter has the modules.
  std::optional<std::string> command;
  /// Why there is none, in one line naming the missing module and how to get it.
  std::string problem;
};

/// Probes the candidates in order. `env_value` is $LINEFOCUS_PYTHON (null when unset).
PlotPython choose_plot_python(const char* env_value);

/// s in single quotes for the shell, embedded quotes closed, escaped and reopened.
std::string shell_quoted(const std::string& s);

}  // namespace lf::app

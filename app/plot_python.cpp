#include "plot_python.h"

#include <sys/wait.h>

#include <cstdio>
#include <sstream>

namespace lf::app {
namespace {

constexpr const char* kDebianPython = "/usr/bin/python3";

// Prints the interpreter's own path, then the names of the modules given as arguments that it
// cannot import (an empty line when it has them all).
constexpr const char* kProbeCode =
    "import sys\n"
    "missing = []\n"
    "for name in sys.argv[1:]:\n"
    "    try:\n"
    "        __import__(name)\n"
    "    except Exception:\n"
    "        missing.append(name)\n"
    "print(sys.executable)\n"
    "print(' '.join(missing))\n";

struct Probe {
  bool runs = false;
  std::string executable;            ///< as the interpreter reports itself
  std::vector<std::string> missing;  ///< modules it cannot import
};

Probe probe(const std::string& command) {
  std::string cmd = shell_quoted(command) + " -c " + shell_quoted(kProbeCode);
  for (const auto& m : plot_modules()) cmd += " " + m.name;
  cmd += " 2>/dev/null";
  Probe p;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return p;
  std::string text;
  char buf[512];
  while (std::fgets(buf, sizeof buf, pipe)) text += buf;
  const int status = pclose(pipe);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return p;
  std::istringstream lines(text);
  std::string missing_line;
  if (!std::getline(lines, p.executable) || p.executable.empty()) return p;
  std::getline(lines, missing_line);
  std::istringstream names(missing_line);
  for (std::string name; names >> name;) p.missing.push_back(name);
  p.runs = true;
  return p;
}

std::string joined(const std::vector<std::string>& items, const char* separator) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : separator) + item;
  return out;
}

std::vector<std::string> packages_for(const std::vector<std::string>& modules) {
  std::vector<std::string> out;
  for (const auto& m : plot_modules()) {
    for (const auto& name : modules) {
      if (name == m.name) out.push_back(m.debian_package);
    }
  }
  return out;
}

// "python3 (/home/me/.pyenv/shims/python3) has no module numpy"
std::string lacks(const std::string& command, const Probe& p) {
  const std::string who = p.executable == command ? command : command + " (" + p.executable + ")";
  return who + " has no module " + joined(p.missing, ", ");
}

}  // namespace

const std::vector<PythonModule>& plot_modules() {
  static const std::vector<PythonModule> modules = {{"matplotlib", "python3-matplotlib"},
                                                    {"numpy", "python3-numpy"}};
  return modules;
}

std::string shell_quoted(const std::string& s) {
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

PlotPython choose_plot_python(const char* env_value) {
  PlotPython choice;
  if (env_value && *env_value) {
    const std::string command = env_value;
    const Probe p = probe(command);
    if (p.runs && p.missing.empty()) {
      choice.command = command;
    } else if (!p.runs) {
      choice.problem = "LINEFOCUS_PYTHON=" + command +
                       " does not run: set it to a Python 3 with matplotlib and numpy, or unset "
                       "it to use python3 or " +
                       kDebianPython;
    } else {
      choice.problem =
          "LINEFOCUS_PYTHON=" + lacks(command, p) +
          ": install what it lacks there, or unset LINEFOCUS_PYTHON to use python3 or " +
          kDebianPython;
    }
    return choice;
  }
  const Probe on_path = probe("python3");
  if (on_path.runs && on_path.missing.empty()) {
    choice.command = "python3";
    return choice;
  }
  const Probe debian = probe(kDebianPython);
  if (debian.runs && debian.missing.empty()) {
    choice.command = kDebianPython;
    return choice;
  }
  // Neither has them: name what each lacks (once when both are the same interpreter) and the
  // Debian packages that add it.
  const bool same = on_path.runs && debian.runs && on_path.executable == debian.executable &&
                    on_path.missing == debian.missing;
  std::vector<std::string> why;
  if (!on_path.runs) {
    why.push_back("no python3 on the PATH");
  } else if (!same) {
    why.push_back(lacks("python3", on_path));
  }
  std::vector<std::string> install;
  if (debian.runs) {
    why.push_back(lacks(kDebianPython, debian));
    install = packages_for(debian.missing);
  } else {
    why.push_back(std::string("no ") + kDebianPython);
    install.push_back("python3");
    for (const auto& m : plot_modules()) install.push_back(m.debian_package);
  }
  choice.problem = joined(why, ", ") + " (Debian: sudo apt-get install " + joined(install, " ") +
                   "; or set LINEFOCUS_PYTHON to a Python 3 with matplotlib and numpy)";
  return choice;
}

}  // namespace lf::app

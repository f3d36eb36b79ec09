#pragma once
// Runs the linefocus program for end-to-end tests and captures its exit code and stderr.
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace lf::test {

struct CliResult {
  int exit_code = -1;
  std::string stdout_text;
  std::string stderr_text;
};

inline std::string linefocus_binary() { return std::string(LF_BINARY_DIR) + "/app/linefocus"; }

/// args is appended to the program path as is (the caller quotes what needs quoting).
inline CliResult run_linefocus(const std::string& args, const std::string& workdir) {
  const std::string out = workdir + "/.stdout", err = workdir + "/.stderr";
  const std::string cmd = "cd '" + workdir + "' && '" + linefocus_binary() + "' " + args + " >'" +
                          out + "' 2>'" + err + "'";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  auto slurp = [](const std::string& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  r.stdout_text = slurp(out);
  r.stderr_text = slurp(err);
  return r;
}

}  // namespace lf::test

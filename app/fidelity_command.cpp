#include "fidelity_command.h"

#include <iostream>

#include "lf/core/input_error.h"
#include "lf/sim/fidelity.h"
#include "progress_bar.h"

namespace lf::app {

int run_fidelity_command(const std::vector<std::string>& args) {
  std::string scenes = std::string(LF_SOURCE_DIR) + "/scenes";
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--help" || args[i] == "-h") {
      std::cout << R"(usage: linefocus fidelity [--scenes DIR]

Runs the twin against every observation of the thesis it must reproduce (F1-F10; F3 is checked on
the real logs by 'linefocus replay') and prints one table: observation, thesis figure and
tolerance, simulated figure, within tolerance. Exit 1 if any row is outside its tolerance.

  --scenes DIR   where the scene files are (default: the source tree's scenes/)
)";
      return 0;
    }
    if (args[i] == "--scenes" && i + 1 < args.size()) {
      scenes = args[++i];
    } else {
      throw InputError("fidelity: unknown argument " + args[i]);
    }
  }
  const auto& checks = sim::fidelity_checks();
  ProgressBar bar("fidelity");
  std::vector<sim::FidelityRow> rows;
  for (std::size_t i = 0; i < checks.size(); ++i) {
    bar.update("checking", static_cast<double>(i) / static_cast<double>(checks.size()));
    rows.push_back(checks[i](scenes));
  }
  bar.update("done", 1.0);
  bar.finish();
  bool all = true;
  std::cout << "| # | observation | thesis (tolerance) | simulated | within |\n";
  std::cout << "|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    std::cout << "| " << r.id << " | " << r.observation << " | " << r.thesis << " | "
              << r.simulated << " | " << (r.within ? "yes" : "NO") << " |\n";
    all = all && r.within;
  }
  return all ? 0 : 1;
}

}  // namespace lf::app

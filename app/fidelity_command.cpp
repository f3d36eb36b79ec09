#include "fidelity_command.h"

#include <filesystem>
#include <iostream>
#include <memory>

#include "cli_options.h"
#include "lf/core/input_error.h"
#include "lf/sim/fidelity.h"
#include "progress_bar.h"

namespace lf::app {

namespace {

HelpText fidelity_help() {
  HelpText h;
  h.examples = {"linefocus fidelity                   # the table, exit 1 if a row is outside",
                "linefocus fidelity --scenes scenes"};
  h.usage = {"linefocus fidelity [--scenes DIR]"};
  h.about =
      R"(
Runs the twin against every observation of the thesis it must reproduce (F1-F10; F3 is checked on
the real logs by 'linefocus replay') and prints one table: observation, thesis figure and
tolerance, simulated figure, within tolerance. Exit 1 if any row is outside its tolerance.
)";
  return h;
}

int run_fidelity(const std::string& scenes) {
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

}  // namespace

Command add_fidelity_command(CLI::App& root) {
  auto scenes = std::make_shared<std::string>(std::string(LF_SOURCE_DIR) + "/scenes");
  CLI::App& app = add_command(root, "fidelity",
                              "check the twin against the thesis's observations (F1-F10), one "
                              "table",
                              fidelity_help());
  add_value(
      app, "--scenes",
      [scenes](const std::string& v) {
        std::error_code ec;
        if (!std::filesystem::is_directory(v, ec)) {
          throw InputError("--scenes " + v + ": no such directory");
        }
        *scenes = v;
      },
      "DIR", "where the scene files are")
      ->default_str("scenes/ in the source tree");
  return {&app, [scenes] { return run_fidelity(*scenes); }};
}

}  // namespace lf::app

// `linefocus rig cube-lines RUN`: cube_lines.csv again for a rig run folder, from the camera's
// journal and events.jsonl, as a rig scan writes it when it ends. For a folder a run left when
// the program died (run.partial), where the scan could not write it.
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "cli_options.h"
#include "lf/core/input_error.h"
#include "lf/hw/cube_lines_csv.h"
#include "rig_command.h"
#include "run_config_loader.h"

namespace lf::app {

namespace {

HelpText cube_lines_help() {
  HelpText h;
  h.examples = {"linefocus rig cube-lines runs/rig-hw-thesis-normal.partial"};
  h.usage = {"linefocus rig cube-lines RUN"};
  h.synopsis = "cube-lines RUN";
  h.about =
      R"(Writes cube_lines.csv again for a run folder a real camera recorded into, from the camera's
journal (cube_line_times.csv) and events.jsonl: for the folder a run left when the program died
(a scan that ends, even stopped, writes it itself).
)";
  return h;
}

int run_rig_cube_lines(const std::optional<std::string>& run) {
  if (!run) throw InputError("rig cube-lines: give one run folder (see 'linefocus rig --help')");
  const std::filesystem::path dir = *run;
  if (!std::filesystem::is_directory(dir)) {
    throw InputError(dir.string() + ": no such run folder");
  }
  // The X counts per mm the scan believed, for x_mm.
  const RunConfig cfg = load_run_config((dir / "config.yaml").string());
  const hw::CubeLinesOfRun r =
      hw::write_cube_lines_of_run(dir, cfg.controller.calibration.x_counts_per_mm);
  std::cout << "wrote " << (dir / "cube_lines.csv").string() << ": " << r.lines << " lines, "
            << r.paused << " over ground already scanned (paused)";
  if (r.lines < r.cube_lines) {
    std::cout << "; the cube has " << r.cube_lines << ", the last " << (r.cube_lines - r.lines)
              << " without a time in the journal";
  }
  std::cout << "\n";
  return 0;
}

}  // namespace

Command add_rig_cube_lines(CLI::App& rig) {
  auto run = std::make_shared<std::optional<std::string>>();
  CLI::App& app = add_command(rig, "cube-lines",
                              "cube_lines.csv again for a run folder a real camera recorded "
                              "into, from the camera's journal (cube_line_times.csv) and "
                              "events.jsonl: for the folder a run left when the program died (a "
                              "scan that ends, even stopped, writes it itself)",
                              cube_lines_help());
  add_text(app, "RUN", *run, "", "");  // in the usage
  return {&app, [run] { return run_rig_cube_lines(*run); }};
}

}  // namespace lf::app

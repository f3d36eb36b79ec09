// `linefocus rig cube-lines RUN`: cube_lines.csv again for a rig run folder, from the camera's
// journal and events.jsonl, as a rig scan writes it when it ends. For a folder a run left when
// the program died (run.partial), where the scan could not write it.
#include <filesystem>
#include <iostream>

#include "lf/core/input_error.h"
#include "lf/hw/cube_lines_csv.h"
#include "rig_command.h"
#include "run_config_loader.h"

namespace lf::app {

int run_rig_cube_lines(const std::vector<std::string>& args) {
  if (args.size() != 1 || args[0].empty() || args[0][0] == '-') {
    throw InputError("rig cube-lines: give one run folder (see 'linefocus rig --help')");
  }
  const std::filesystem::path dir = args[0];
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

}  // namespace lf::app

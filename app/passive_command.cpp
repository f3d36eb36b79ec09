#include "passive_command.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "cli_args.h"
#include "cli_options.h"
#include "focus_options.h"
#include "lf/core/input_error.h"
#include "lf/log/atomic_file.h"
#include "lf/sim/passive_scan.h"
#include "lf/sim/scene.h"
#include "plot_scripts.h"
#include "run_config.h"

namespace lf::app {
namespace {

struct PassiveOptions {
  std::optional<std::string> scene_path;
  sim::PassiveScanConfig scan;
  std::optional<std::uint64_t> seed;
  std::vector<std::string> settings;
  std::optional<std::string> out_dir;
  bool plots = false;
};

std::vector<FocusMeasure> parse_measures(const std::string& list) {
  std::vector<FocusMeasure> out;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    const FocusMeasure m = parse_focus_measure(list.substr(start, comma - start));
    for (FocusMeasure seen : out) {
      if (seen == m) throw InputError("--measures " + list + ": " + std::string(to_string(m)) +
                                      " given twice");
    }
    out.push_back(m);
    start = comma + 1;
  }
  return out;
}

void write_csv(const std::filesystem::path& path, const sim::PassiveScanResult& r) {
  std::ostringstream f;
  f << "line,x_mm,surface_mm,defocus_mm";
  for (const auto& name : r.measure_names) f << "," << name;
  f << "\n";
  for (std::size_t i = 0; i < r.lines.size(); ++i) {
    const sim::PassiveLine& l = r.lines[i];
    f << i << "," << fmt("%.17g", l.x_mm) << "," << fmt("%.17g", l.surface_mm) << ","
      << fmt("%.17g", l.defocus_mm);
    for (double v : l.values) f << "," << (std::isnan(v) ? std::string("nan") : fmt("%.17g", v));
    f << "\n";
  }
  write_file_atomically(path, f.str());
}

// Pearson correlation of the measure with |defocus| over the lines that have a value.
double defocus_correlation(const sim::PassiveScanResult& r, std::size_t m) {
  double n = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  for (const auto& l : r.lines) {
    const double y = l.values[m];
    if (std::isnan(y)) continue;
    const double x = std::abs(l.defocus_mm);
    n += 1;
    sx += x;
    sy += y;
    sxx += x * x;
    syy += y * y;
    sxy += x * y;
  }
  const double vx = sxx - sx * sx / n, vy = syy - sy * sy / n;
  return vx > 0 && vy > 0 ? (sxy - sx * sy / n) / std::sqrt(vx * vy) : 0.0;
}

HelpText passive_help() {
  HelpText h;
  h.examples = {"linefocus passive scenes/tilted_wood.yaml --plots   # thesis fig. 14",
                "linefocus passive scenes/wood_flat.yaml --thesis-compat --lines 21 --window "
                "749:950"};
  h.usage = {"linefocus passive SCENE.yaml [options]"};
  h.synopsis = "passive SCENE.yaml";
  h.about =
      R"(
The thesis's passive-focus experiments (section 4.2.1, figures 14-16) on the digital twin: scans
SCENE with the camera height fixed and writes, for every line, each focus measure over the window
of the newest lines, as a continuous passive autofocus would compute it. Run it on
scenes/tilted_wood.yaml (fig. 14), scenes/wood_flat.yaml (fig. 15) and scenes/wood_patch.yaml
(fig. 16).
)";
  h.footer =
      R"(
The folder holds passive.csv (line,x_mm,surface_mm,defocus_mm, then one column per measure; nan
until the window is full; surface and defocus are the twin's truth under the window's centre) and
passive_image.png (the normalised focus image, one row per line) and window.txt (x0:x1).

exit codes: 0 success, 1 runtime failure, 2 bad usage or bad input.
)";
  return h;
}

void add_passive_options(CLI::App& app, PassiveOptions& o) {
  add_scene(app, o.scene_path, "the scene to scan (required)");
  std::string names;
  for (FocusMeasure m : all_focus_measures()) {
    names += (names.empty() ? "" : ", ") + std::string(to_string(m));
  }
  add_value(
      app, "--measures", [&o](const std::string& v) { o.scan.measures = parse_measures(v); },
      "A,B,...", "which measures, comma-separated: " + names)
      ->default_str("all");
  add_whole(app, "--lines", o.scan.window_lines, 3, 1000, "N",
            "window lines (and the gradient's moving average), 3 to 1000");
  add_flag(app, "--thesis-compat", o.scan.thesis_compat,
           "the thesis's MATLAB measures instead, defects included (docs/thesis-method.md defect "
           "5): gradient-compat, laplacian-compat, dwt-compat; give --lines 21 --window 749:950 "
           "for its exact window (docs/fidelity.md F11 compares these)");
  add_focus_image_options(app, o.scan.image);
  add_seed(app, o.seed, "random seed of the camera noise");
  add_settings(app, o.settings,
               "any scan config key, e.g. --set rig.focus_offset_mm=2 ('linefocus scan "
               "--help-keys'); by default the focal plane is on the surface at the start");
  add_out(app, o.out_dir, "DIR", "output folder (default runs/passive-<scene>-<seed>)");
  add_plots(app, o.plots, "passive.png", "plot_passive.py");
}

int run_passive(const PassiveOptions& opt) {
  if (!opt.scene_path) throw InputError("passive needs a scene file (see 'linefocus passive --help')");
  RunConfig cfg;
  const sim::Scene scene = sim::load_scene(*opt.scene_path);
  if (opt.seed) cfg.sim.seed = *opt.seed;
  for (const auto& s : opt.settings) apply_setting(cfg, s, "--set");
  check_config(cfg);
  if (opt.scan.image.window.end_px > cfg.rig.camera.pixels) {
    throw InputError("--window ends at " + std::to_string(opt.scan.image.window.end_px) +
                     ", the camera has " + std::to_string(cfg.rig.camera.pixels) + " pixels");
  }
  const std::filesystem::path out =
      opt.out_dir ? *opt.out_dir : "runs/passive-" + scene.name + "-" + std::to_string(cfg.sim.seed);
  std::filesystem::create_directories(out);

  const auto wall_start = std::chrono::steady_clock::now();
  const sim::PassiveScanResult r = sim::run_passive_scan(scene, cfg.rig, cfg.sim, opt.scan);
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  write_csv(out / "passive.csv", r);
  sim::write_passive_image_png(r, cfg.rig.camera.pixels, (out / "passive_image.png").string());
  const auto& window = opt.scan.image.window;
  write_file_atomically(out / "window.txt", std::to_string(window.first_px) + ":" +
                                                std::to_string(window.end_px) + "\n");

  std::cout << "linefocus passive: " << scene.name << " (" << describe(opt.scan.image) << ", "
            << opt.scan.window_lines << "-line window, seed " << cfg.sim.seed << ")\n";
  std::cout << "  lines        " << r.lines.size() << ", Z fixed, focal plane at "
            << fmt("%.3f", r.z_focal_mm) << " mm\n";
  std::cout << "  measure                 min/max   corr(value, |defocus|)\n";
  for (std::size_t m = 0; m < r.measure_names.size(); ++m) {
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& l : r.lines) {
      if (std::isnan(l.values[m])) continue;
      lo = std::min(lo, l.values[m]);
      hi = std::max(hi, l.values[m]);
    }
    char row[128];
    std::snprintf(row, sizeof row, "  %-22s %7.3f   %+6.3f\n",
                  r.measure_names[m].c_str(), hi > 0 ? lo / hi : 0.0,
                  defocus_correlation(r, m));
    std::cout << row;
  }
  std::cout << "  time         " << fmt("%.2f", wall_s) << " s\n";
  std::cout << "  folder       " << out.string() << "\n";
  if (opt.plots) return run_plot_script("plot_passive.py", out) ? 0 : 1;
  return 0;
}

}  // namespace

Command add_passive_command(CLI::App& root) {
  auto opt = std::make_shared<PassiveOptions>();
  CLI::App& app =
      add_command(root, "passive", "passive focus measures on a fixed-Z scan", passive_help());
  add_passive_options(app, *opt);
  return {&app, [opt] { return run_passive(*opt); }};
}

}  // namespace lf::app

#include "cli_args.h"
#include "passive_command.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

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
  bool help = false;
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

PassiveOptions parse(const std::vector<std::string>& args) {
  PassiveOptions o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw InputError(a + ": missing value");
      return args[++i];
    };
    if (a == "--help" || a == "-h") {
      o.help = true;
    } else if (parse_focus_image_option(args, i, o.scan.image)) {
    } else if (a == "--measures") {
      o.scan.measures = parse_measures(value());
    } else if (a == "--lines") {
      const std::string& v = value();
      const double n = parse_number(a, v);
      if (n < 3 || n > 1000 || n != std::floor(n)) {
        throw InputError("--lines " + v + ": a whole number from 3 to 1000");
      }
      o.scan.window_lines = static_cast<int>(n);
    } else if (a == "--seed") {
      const std::string& v = value();
      const double s = parse_number(a, v);
      if (s < 0 || s != std::floor(s)) throw InputError("--seed " + v + ": not a whole number >= 0");
      o.seed = static_cast<std::uint64_t>(s);
    } else if (a == "--set") {
      o.settings.push_back(value());
    } else if (a == "--out") {
      o.out_dir = value();
    } else if (a == "--thesis-compat") {
      o.scan.thesis_compat = true;
    } else if (a == "--plots") {
      o.plots = true;
    } else if (!a.empty() && a[0] == '-') {
      throw InputError("unknown option " + a + " (see 'linefocus passive --help')");
    } else if (!o.scene_path) {
      o.scene_path = a;
    } else {
      throw InputError("unexpected argument " + a + ": passive takes one scene file");
    }
  }
  return o;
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

}  // namespace

void print_passive_help() {
  std::cout << R"(usage: linefocus passive SCENE.yaml [options]

The thesis's passive-focus experiments (section 4.2.1, figures 14-16) on the digital twin: scans
SCENE with the camera height fixed and writes, for every line, each focus measure over the window
of the newest lines, as a continuous passive autofocus would compute it. Run it on
scenes/tilted_wood.yaml (fig. 14), scenes/wood_flat.yaml (fig. 15) and scenes/wood_patch.yaml
(fig. 16).

options:
  --measures A,B,...  which measures, comma-separated: gradient, laplacian, dwt, tenengrad,
                      brenner, laplacian-variance, normalized-variance        (default all)
  --lines N           window lines (and the gradient's moving average)       (default 20)
  --thesis-compat     the thesis's MATLAB measures instead, defects included
                      (docs/thesis-method.md defect 5): gradient-compat, laplacian-compat,
                      dwt-compat; give --lines 21 --window 749:950 for its exact window
                      (docs/fidelity.md F11 compares these)
)" << focus_image_options_help()
            << R"(  --seed N            random seed of the camera noise                     (default 1)
  --set KEY=VALUE     any scan config key, e.g. --set rig.focus_offset_mm=2 ('linefocus scan
                      --help-keys'); by default the focal plane is on the surface at the start
  --out DIR           output folder                       (default runs/passive-<scene>-<seed>)
  --plots             draw passive.png with scripts/plot_passive.py, run by the first Python
                      that has matplotlib and numpy: $LINEFOCUS_PYTHON when set, else python3,
                      else /usr/bin/python3
  -h, --help          this help

The folder holds passive.csv (line,x_mm,surface_mm,defocus_mm, then one column per measure; nan
until the window is full; surface and defocus are the twin's truth under the window's centre) and
passive_image.png (the normalised focus image, one row per line) and window.txt (x0:x1).

exit codes: 0 success, 1 runtime failure, 2 bad usage or bad input.
)";
}

int run_passive_command(const std::vector<std::string>& args) {
  const PassiveOptions opt = parse(args);
  if (opt.help) {
    print_passive_help();
    return 0;
  }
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

}  // namespace lf::app

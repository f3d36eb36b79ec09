#include "focus_command.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <tuple>

#include "calibration_procedure_log.h"
#include "cli_args.h"
#include "cli_options.h"
#include "embedded_scene.h"
#include "focus_options.h"
#include "lf/core/input_error.h"
#include "lf/log/atomic_file.h"
#include "lf/log/event_log_writer.h"
#include "lf/sim/scene.h"
#include "run_folder.h"

namespace lf::app {
namespace {

struct FocusOptions {
  std::optional<std::string> scene_path;
  sim::FocusSweepRunConfig run = default_focus_sweep();
  std::optional<std::uint64_t> seed;
  std::vector<std::string> settings;
  std::string out = "focus_curve.csv";
  std::optional<std::string> log;
};

const char* phase_name(SweepPhase p) {
  return p == SweepPhase::kCoarse ? "coarse" : p == SweepPhase::kFine ? "fine" : "done";
}

void write_curve(const std::string& path, const sim::FocusSweepRunResult& r) {
  std::ostringstream f;
  f << "phase,z_mm,value,z_focal_mm,defocus_mm\n";
  for (std::size_t i = 0; i < r.curve.size(); ++i) {
    const double zf = r.curve_z_focal_mm[i];
    f << phase_name(r.curve[i].phase) << "," << fmt("%.17g", r.curve[i].z_mm) << ","
      << fmt("%.17g", r.curve[i].value) << "," << fmt("%.17g", zf) << ","
      << fmt("%.17g", zf - r.true_focus_mm) << "\n";
  }
  write_file_atomically(path, f.str());
}

void print_summary(const sim::FocusSweepRunResult& r, const FocusOptions& o, double wall_s) {
  const auto& c = r.curve;
  auto count = [&](SweepPhase p, double& lo, double& hi) {
    int n = 0;
    for (const auto& q : c) {
      if (q.phase != p) continue;
      lo = n == 0 ? q.z_mm : std::min(lo, q.z_mm);
      hi = n == 0 ? q.z_mm : std::max(hi, q.z_mm);
      ++n;
    }
    return n;
  };
  double clo = 0, chi = 0, flo = 0, fhi = 0, vmin = c.front().value, vmax = vmin;
  const int nc = count(SweepPhase::kCoarse, clo, chi);
  const int nf = count(SweepPhase::kFine, flo, fhi);
  for (const auto& q : c) {
    vmin = std::min(vmin, q.value);
    vmax = std::max(vmax, q.value);
  }
  std::cout << "  coarse       " << nc << " points " << fmt("%.3f", clo) << ".." << fmt("%.3f", chi)
            << " mm\n";
  std::cout << "  fine         " << nf << " points " << fmt("%.3f", flo) << ".." << fmt("%.3f", fhi)
            << " mm\n";
  std::cout << "  curve        value " << fmt("%.6g", vmin) << ".." << fmt("%.6g", vmax)
            << " (peak/floor " << fmt("%.3f", vmin > 0 ? vmax / vmin : 0.0) << ")\n";
  std::cout << "  peak         z = " << fmt("%+.3f", r.peak.z_mm) << " mm ("
            << (r.peak.interpolated ? "parabola fit" : "best sample, no fit") << "; best sample "
            << fmt("%+.3f", r.peak.best_sample_z_mm) << " mm)"
            << (r.peak.at_range_edge ? "  WARNING: at the edge of the range, widen --range-mm"
                                     : "")
            << "\n";
  std::cout << "  chosen       z = " << fmt("%+.3f", r.chosen_z_mm) << " mm"
            << (o.run.pick_z_mm ? " (--pick)" : " (peak)") << "\n";
  std::cout << "  focal plane  " << fmt("%+.3f", r.z_focal_start_mm - r.true_focus_mm)
            << " mm from true focus at the start, " << fmt("%+.3f", r.error_mm())
            << " mm at the end (truth, sim only)\n";
  std::cout << "  time         " << fmt("%.1f", r.sim_time_s) << " s simulated in "
            << fmt("%.2f", wall_s) << " s\n";
  std::cout << "  curve file   " << o.out << "\n";
}

}  // namespace

sim::FocusSweepRunConfig default_focus_sweep() {
  sim::FocusSweepRunConfig c;
  // The middle half of the line and 40 frames per height: the bare table's texture is a few per
  // cent, and with the thesis's 200 px x 20 lines the camera noise moves the peak by up to 1 mm
  // (0.4 mm with 60 frames); 800 px x 40 frames keeps it within 0.08 mm (flat.yaml, seeds 1-5,
  // starting 5 mm above and below focus).
  c.image.window = {400, 1200};
  c.lines_per_step = 40;
  return c;
}

sim::FocusSweepRunConfig focus_sweep_for(const sim::CameraParams& camera) {
  sim::FocusSweepRunConfig c = default_focus_sweep();
  // The default bands are indices of the thesis camera's 160; a camera with other bands (a scan
  // keeps 40 by default) takes the bands nearest the same wavelengths.
  sim::CameraParams thesis = camera;
  thesis.bands = 160;
  const std::vector<double> from = sim::band_wavelengths_nm(thesis);
  const std::vector<double> to = sim::band_wavelengths_nm(camera);
  BandSelection& b = c.image.bands;
  for (int* band : {&b.red_band, &b.green_band, &b.blue_band, &b.band}) {
    *band = sim::nearest_band(to, from[static_cast<std::size_t>(*band)]);
  }
  return c;
}

namespace {

HelpText focus_help() {
  const sim::FocusSweepRunConfig d = default_focus_sweep();
  HelpText h;
  h.examples = {
      "linefocus focus scenes/flat.yaml --set rig.focus_offset_mm=5   # start 5 mm above focus",
      "linefocus focus scenes/tilted_wood.yaml --measure brenner --range-mm -4:4"};
  h.usage = {"linefocus focus [SCENE.yaml] [options]"};
  h.synopsis = "focus [SCENE.yaml]";
  h.about =
      R"(
The initial focusing before a scan (thesis appendix 7.1, step 7) on the digital twin: the camera
looks at the scan's start line; the Z stage sweeps a height range in coarse steps, then in fine
steps around the best one; at each height a window of lines is captured and a focus measure
computed; a parabola fitted to the fine points gives the peak between steps; the stage moves
there. Prints the curve's summary and the chosen height, writes the curve to a CSV. Without a
scene it uses the built-in scenes/lego.yaml.
)";
  h.footer = "The defaults (window " + std::to_string(d.image.window.first_px) + ":" +
             std::to_string(d.image.window.end_px) + ", " + std::to_string(d.lines_per_step) +
             " frames per height, " + std::string(to_string(d.measure)) +
             R"() are what it takes
on the bare table, whose texture is a few per cent: with the thesis's 200 px x 20 lines the camera
noise moves the peak by up to 1 mm.

focus_curve.csv: phase,z_mm,value,z_focal_mm,defocus_mm, one row per height measured, in order;
z_focal_mm and defocus_mm (focal plane minus the surface under the window's centre) are the
twin's ground truth, which the sweep never sees.

exit codes: 0 success, 1 runtime failure, 2 bad usage or bad input.
)";
  return h;
}

std::string measure_names() {
  std::string names;
  for (FocusMeasure m : all_focus_measures()) {
    names += (names.empty() ? "" : " | ") + std::string(to_string(m));
  }
  return names;
}

void add_focus_options(CLI::App& app, FocusOptions& o) {
  add_scene(app, o.scene_path, "the scene (default: the built-in scenes/lego.yaml)");
  sim::FocusSweepRunConfig& r = o.run;
  add_value(
      app, "--measure", [&r](const std::string& v) { r.measure = parse_focus_measure(v); }, "NAME",
      measure_names())
      ->default_str(std::string(to_string(r.measure)));
  add_value(
      app, "--range-mm",
      [&r](const std::string& v) {
        std::tie(r.sweep.range_low_mm, r.sweep.range_high_mm) = parse_range_mm("--range-mm", v);
      },
      "A:B", "heights to sweep, camera up positive, relative to where it starts")
      ->default_str(fmt("%g", r.sweep.range_low_mm) + ":" + fmt("%g", r.sweep.range_high_mm));
  add_value(
      app, "--pick", [&r](const std::string& v) { r.pick_z_mm = parse_number("--pick", v); }, "Z",
      "move to height Z (mm, on the curve's axis) instead of the found peak, as the "
      "thesis's operator could click the curve");
  add_whole(app, "--lines", r.lines_per_step, 3, 1000, "N",
            "frames captured and averaged per height, 3 to 1000 (the camera is still, so they see "
            "the same line)");
  add_focus_image_options(app, r.image);
  add_seed(app, o.seed, "random seed of the twin's camera noise");
  add_settings(app, o.settings,
               "any scan config key, e.g. --set rig.focus_offset_mm=5 starts the focal plane 5 mm "
               "above the surface ('linefocus scan --help-keys')");
  add_text(app, "--out", o.out, "FILE", "the curve CSV");
  add_value(
      app, "--log", [&o](const std::string& v) { o.log = v; }, "DIR",
      "the sweep's run folder (config.yaml, events.jsonl: 'linefocus replay DIR' replays it); "
      "default runs/focus, or runs/focus_2 ... when taken");
}

int run_focus(const FocusOptions& opt) {
  RunConfig cfg;
  sim::Scene scene;
  if (opt.scene_path) {
    scene = sim::load_scene(*opt.scene_path);
  } else {
    scene = sim::load_scene_from_string(kEmbeddedLegoYaml, "(embedded) scenes/lego.yaml");
    scene.name = "lego";
  }
  if (opt.seed) cfg.sim.seed = *opt.seed;
  for (const auto& s : opt.settings) apply_setting(cfg, s, "--set");
  check_config(cfg);
  if (opt.run.image.window.end_px > cfg.rig.camera.pixels) {
    throw InputError("--window ends at " + std::to_string(opt.run.image.window.end_px) +
                     ", the camera has " + std::to_string(cfg.rig.camera.pixels) + " pixels");
  }
  std::cout << "linefocus focus: " << scene.name << " (" << to_string(opt.run.measure) << ", "
            << describe(opt.run.image) << ", " << opt.run.lines_per_step
            << " lines per height, seed " << cfg.sim.seed << ")\n";
  RunFolder folder(opt.log ? std::filesystem::path(*opt.log) : first_free_name("runs/focus"),
                   false);
  RunConfig recorded = cfg;
  recorded.scene_path = opt.scene_path ? *opt.scene_path : "(embedded) scenes/lego.yaml";
  write_procedure_run_config(folder.file("config.yaml"), recorded,
                             sim::focus_procedure_config(opt.run));
  EventLogWriter events(folder.file("events.jsonl").string());
  const auto wall_start = std::chrono::steady_clock::now();
  const sim::FocusSweepRunResult r =
      sim::run_focus_sweep(scene, cfg.rig, cfg.sim, opt.run, &events);
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  events.flush();
  folder.commit();
  write_curve(opt.out, r);
  print_summary(r, opt, wall_s);
  std::cout << "  run folder   " << folder.final_path().string() << "\n";
  return 0;
}

}  // namespace

Command add_focus_command(CLI::App& root) {
  auto opt = std::make_shared<FocusOptions>();
  CLI::App& app =
      add_command(root, "focus", "initial focusing: sweep Z, find the focus peak", focus_help());
  add_focus_options(app, *opt);
  return {&app, [opt] { return run_focus(*opt); }};
}

}  // namespace lf::app

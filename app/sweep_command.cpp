#include "sweep_command.h"

#include <chrono>
#include <climits>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <sstream>

#include "cli_args.h"
#include "cli_options.h"
#include "lf/core/input_error.h"
#include "lf/log/atomic_file.h"
#include "lf/log/event_format.h"
#include "lf/sim/scan_run.h"
#include "parallel_jobs.h"
#include "progress_bar.h"
#include "run_metric_table.h"
#include "sweep_grid.h"

namespace lf::app {
namespace {

struct SweepOptions {
  std::vector<std::string> scenes;
  std::string controller = "thesis";
  std::vector<std::string> varies;
  std::vector<std::string> speeds{"normal"};
  int seeds = 1;
  std::string metric = "in_dof_track";
  std::string out = "sweep";
  std::vector<std::string> settings;
  int jobs = 0;
};

HelpText sweep_help() {
  HelpText h;
  h.examples = {
      "linefocus sweep scenes/lego.yaml --vary controller.refocus_period_mm=1:6:0.5 --seeds 2",
      "linefocus sweep scenes/arm.yaml scenes/stone.yaml --vary "
      "controller.deadband_mm=0.1,0.25,0.5"};
  h.usage = {"linefocus sweep SCENE... --vary KEY=SPEC [--vary KEY=SPEC ...] [options]"};
  h.synopsis = "sweep SCENE...";
  h.about =
      R"(
Runs the controller over a grid of config values on each scene and speed (metrics only, no cube,
no run folders), on every core, and reports the best settings per scene and speed with their
margin over the defaults. SPEC is a:b:step (inclusive) or a comma list, e.g.
  --vary controller.refocus_period_mm=1:6:0.5 --vary controller.deadband_mm=0.1,0.25,0.5
Any config key works ('linefocus scan --help-keys'), each in one --vary: a key given twice is
refused (put all its values in one list). Every point is checked as a scan's config is before
anything runs. The same command gives the same files.
)";
  h.footer =
      R"(Writes DIR/sweep.csv: scene, speed, the varied keys, is_default, seeds, failed, then
<metric>_mean and <metric>_sd for every metric. scripts/plot_sweep.py DIR draws it.
)";
  return h;
}

std::vector<std::string> metric_names() {
  std::vector<std::string> names;
  for (const auto& m : tabulated_run_metrics()) names.emplace_back(m.name);
  return names;
}

void add_sweep_options(CLI::App& app, SweepOptions& o) {
  add_scenes(app, o.scenes, "the scenes, each swept at every speed");
  add_controller(app, o.controller,
                 "none | thesis | thesis-compat | planned | pause-and-adjust ('linefocus scan "
                 "--help' says what each does)");
  app.add_option(
         "--vary",
         [&o](const CLI::results_t& r) {
           o.varies = r;
           return true;
         },
         "a config key and the values it takes: KEY=a:b:step or KEY=v1,v2,...; repeatable, one "
         "per key")
      ->type_name("KEY=SPEC")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  add_speeds(app, o.speeds, "normal,high, each once");
  add_seeds(app, o.seeds, INT_MAX, "seeds 1..N per point: mean and spread");
  add_value(
      app, "--metric",
      [&o](const std::string& v) {
        if (!find_tabulated_run_metric(v)) {
          throw InputError("--metric " + v +
                           ": unknown metric (known: " + join_names(metric_names()) + ")");
        }
        o.metric = v;
      },
      "NAME", "metric the best settings are chosen by, one of: " + join_names(metric_names()))
      ->default_str(o.metric);
  add_settings(app, o.settings, "a base override for every run (repeatable)");
  add_text(app, "--out", o.out, "DIR", "where sweep.csv goes");
  add_jobs(app, o.jobs, INT_MAX, "threads, N >= 1 (default: every core)");
}

std::string n(double v) { return format_number(v); }

struct Job {
  std::size_t scene, speed, point;
  std::uint64_t seed;
};

/// The grid: the varied keys and their points, the defaults one of them.
struct SweepGrid {
  std::vector<VariedKey> keys;
  std::vector<std::vector<double>> points;
  std::size_t default_point = 0;
};

/// base with the speed, the scene's scan length (when given), the --set overrides (which may
/// change it) and the point's values applied, in that order.
RunConfig point_config(const RunConfig& base, const SweepOptions& opt, const SweepGrid& grid,
                       std::size_t point, const std::string& speed,
                       const sim::Scene* scene = nullptr) {
  RunConfig cfg = base;
  apply_speed_preset(cfg, speed);
  if (scene) cfg.controller.scan_length_mm = scene->scan_length_mm;
  for (const auto& s : opt.settings) apply_setting(cfg, s, "--set");
  for (std::size_t k = 0; k < grid.keys.size(); ++k) {
    apply_setting(cfg, grid.keys[k].key + "=" + n(grid.points[point][k]), "--vary");
  }
  return cfg;
}

SweepGrid make_grid(const SweepOptions& opt, RunConfig& base) {  // parse_vary reads base
  SweepGrid g;
  for (const auto& v : opt.varies) {
    g.keys.push_back(parse_vary(v, base));
    for (std::size_t k = 0; k + 1 < g.keys.size(); ++k) {
      if (g.keys[k].key == g.keys.back().key) {
        throw InputError("--vary " + g.keys.back().key +
                         " is given twice: put all its values in one --vary (e.g. " +
                         g.keys.back().key + "=1,2,3)");
      }
    }
  }
  g.points = grid_points(g.keys);
  // The defaults are a point of their own unless the grid already holds them.
  std::vector<double> defaults;
  for (const auto& k : g.keys) defaults.push_back(config_value(base, k.key));
  g.default_point = g.points.size();
  for (std::size_t p = 0; p < g.points.size(); ++p) {
    if (g.points[p] == defaults) g.default_point = p;
  }
  if (g.default_point == g.points.size()) g.points.push_back(defaults);
  // Each point's keys checked against each other as a scan checks its config, before any run:
  // in a job the error would only count as a failed run.
  for (const auto& speed : opt.speeds) {
    for (std::size_t p = 0; p < g.points.size(); ++p) {
      RunConfig cfg = point_config(base, opt, g, p, speed);
      const auto conflict = config_conflict(cfg);
      if (!conflict) continue;
      std::string where;
      for (std::size_t k = 0; k < g.keys.size(); ++k) {
        where += (k ? "," : "") + g.keys[k].key + "=" + n(g.points[p][k]);
      }
      throw InputError("--vary point " + where + ": " + conflict->problem);
    }
  }
  return g;
}

/// Every job's metrics, and whether its scan got to the end.
struct SweepRuns {
  std::vector<Job> jobs;
  std::vector<sim::RunMetrics> results;
  std::vector<char> ok;
  int threads = 1;
  double wall_s = 0.0;
};

/// Runs every scene x speed x point x seed on the threads, in that order.
SweepRuns run_jobs(const SweepOptions& opt, const RunConfig& base, const SweepGrid& grid,
                   const std::vector<sim::Scene>& scenes) {
  SweepRuns r;
  for (std::size_t s = 0; s < scenes.size(); ++s) {
    for (std::size_t sp = 0; sp < opt.speeds.size(); ++sp) {
      for (std::size_t p = 0; p < grid.points.size(); ++p) {
        for (int seed = 1; seed <= opt.seeds; ++seed) {
          r.jobs.push_back({s, sp, p, static_cast<std::uint64_t>(seed)});
        }
      }
    }
  }
  const std::size_t count = r.jobs.size();
  r.results.resize(count);
  r.ok.assign(count, 0);
  r.threads = job_threads(count, opt.jobs);
  ProgressBar bar("sweep " + std::to_string(count) + " runs");
  std::mutex progress_mutex;
  std::size_t done = 0;
  const auto start = std::chrono::steady_clock::now();
  run_parallel(count, r.threads, [&](std::size_t i, int) {
    const Job& job = r.jobs[i];
    try {
      RunConfig cfg =
          point_config(base, opt, grid, job.point, opt.speeds[job.speed], &scenes[job.scene]);
      cfg.sim.seed = job.seed;
      const auto run = sim::run_scan(scenes[job.scene], cfg.controller, cfg.rig, cfg.sim, false);
      r.results[i] = run.metrics;
      r.ok[i] = run.result.final_state == ControllerState::kDone;
    } catch (const std::exception&) {
      r.ok[i] = 0;
    }
    std::lock_guard<std::mutex> lock(progress_mutex);
    ++done;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double eta = elapsed / static_cast<double>(done) * static_cast<double>(count - done);
    char phase[48];
    std::snprintf(phase, sizeof phase, "%zu/%zu, %.0f s left", done, count, eta);
    bar.update(phase, static_cast<double>(done) / static_cast<double>(count));
  });
  bar.finish();
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

/// sweep.csv: one row per scene, speed and point; mean and sample spread over the seeds. Prints
/// the best point per scene and speed by opt.metric.
std::string report(const SweepOptions& opt, const SweepGrid& grid,
                   const std::vector<sim::Scene>& scenes, const SweepRuns& runs) {
  const auto metrics = tabulated_run_metrics();
  const RunMetric* chosen = find_tabulated_run_metric(opt.metric);  // a known one (--metric)
  const std::size_t metric_index = tabulated_index(chosen->field);
  // A metric neither better high nor low (a count): the best is the highest.
  const int direction = chosen->better == Better::kNeither ? 1 : chosen->improvement_sign();
  const auto& keys = grid.keys;
  const auto& points = grid.points;
  const std::size_t default_point = grid.default_point;
  std::ostringstream csv;
  csv << "scene,speed";
  for (const auto& k : keys) csv << "," << k.key;
  csv << ",is_default,seeds,failed";
  for (const auto& m : metrics) csv << "," << m.name << "_mean," << m.name << "_sd";
  csv << "\n";
  std::cout << "best " << opt.metric << " per scene and speed:\n";
  std::size_t j = 0;
  for (std::size_t s = 0; s < scenes.size(); ++s) {
    for (std::size_t sp = 0; sp < opt.speeds.size(); ++sp) {
      std::vector<double> point_mean(points.size(), std::nan(""));
      for (std::size_t p = 0; p < points.size(); ++p) {
        std::vector<std::vector<double>> per_metric(metrics.size());
        int failed = 0;
        for (int seed = 0; seed < opt.seeds; ++seed, ++j) {
          if (!runs.ok[j]) {
            ++failed;
            continue;
          }
          for (std::size_t m = 0; m < metrics.size(); ++m) {
            per_metric[m].push_back(metrics[m].value(runs.results[j]));
          }
        }
        csv << scenes[s].name << "," << opt.speeds[sp];
        for (double v : points[p]) csv << "," << n(v);
        csv << "," << (p == default_point ? 1 : 0) << "," << opt.seeds << "," << failed;
        for (std::size_t m = 0; m < metrics.size(); ++m) {
          const auto& v = per_metric[m];
          double mean = 0, sd = 0;
          for (double x : v) mean += x;
          mean = v.empty() ? std::nan("") : mean / static_cast<double>(v.size());
          for (double x : v) sd += (x - mean) * (x - mean);
          sd = v.size() > 1 ? std::sqrt(sd / static_cast<double>(v.size() - 1)) : 0.0;
          csv << "," << (v.empty() ? "" : n(mean)) << "," << (v.empty() ? "" : n(sd));
          if (m == metric_index) point_mean[p] = mean;
        }
        csv << "\n";
      }
      std::size_t best = default_point;
      for (std::size_t p = 0; p < points.size(); ++p) {
        if (std::isnan(point_mean[p])) continue;
        if (std::isnan(point_mean[best]) || direction * (point_mean[p] - point_mean[best]) > 0) best = p;
      }
      std::cout << "  " << scenes[s].name << " " << opt.speeds[sp] << ":";
      for (std::size_t k = 0; k < keys.size(); ++k) std::cout << " " << keys[k].key << "=" << n(points[best][k]);
      char buf[128];
      std::snprintf(buf, sizeof buf, "  %s %.4f (default %.4f, margin %+.4f)\n", opt.metric.c_str(),
                    point_mean[best], point_mean[default_point],
                    point_mean[best] - point_mean[default_point]);
      std::cout << buf;
    }
  }
  return csv.str();
}

int run_sweep(const SweepOptions& opt) {
  if (opt.scenes.empty()) throw InputError("sweep: give at least one scene file");
  if (opt.varies.empty()) throw InputError("sweep: give at least one --vary KEY=SPEC");
  RunConfig base;
  base.controller.policy = parse_focus_policy(opt.controller);
  for (const auto& s : opt.settings) apply_setting(base, s, "--set");
  for (const auto& sp : opt.speeds) apply_speed_preset(base, sp);  // validates the names
  const SweepGrid grid = make_grid(opt, base);
  std::vector<sim::Scene> scenes;
  for (const auto& path : opt.scenes) scenes.push_back(sim::load_scene(path));

  const SweepRuns runs = run_jobs(opt, base, grid, scenes);
  std::cout << "sweep: " << runs.jobs.size() << " runs in " << std::fixed;
  std::cout.precision(1);
  std::cout << runs.wall_s << " s on " << runs.threads << " threads ("
            << static_cast<double>(runs.jobs.size()) / runs.wall_s << " runs/s)\n";
  std::cout.unsetf(std::ios::fixed);
  const std::string csv = report(opt, grid, scenes, runs);
  std::filesystem::create_directories(opt.out);
  const std::filesystem::path path = std::filesystem::path(opt.out) / "sweep.csv";
  write_file_atomically(path, csv);
  std::cout << "wrote " << path.string() << "\n";
  return 0;
}

}  // namespace

Command add_sweep_command(CLI::App& root) {
  auto opt = std::make_shared<SweepOptions>();
  CLI::App& app =
      add_command(root, "sweep", "tune: a grid of config values, best settings per scene and speed",
                  sweep_help());
  add_sweep_options(app, *opt);
  return {&app, [opt] { return run_sweep(*opt); }};
}

}  // namespace lf::app

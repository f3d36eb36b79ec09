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

int run_sweep(const SweepOptions& opt) {
  if (opt.scenes.empty()) throw InputError("sweep: give at least one scene file");
  if (opt.varies.empty()) throw InputError("sweep: give at least one --vary KEY=SPEC");
  RunConfig base;
  base.controller.policy = parse_focus_policy(opt.controller);
  for (const auto& s : opt.settings) apply_setting(base, s, "--set");
  for (const auto& sp : opt.speeds) apply_speed_preset(base, sp);  // validates the names
  const auto metrics = tabulated_run_metrics();
  const RunMetric* chosen = find_tabulated_run_metric(opt.metric);  // a known one (--metric)
  const std::size_t metric_index = tabulated_index(chosen->field);
  // A metric neither better high nor low (a count): the best is the highest.
  const int direction = chosen->better == Better::kNeither ? 1 : chosen->improvement_sign();

  std::vector<VariedKey> keys;
  for (const auto& v : opt.varies) {
    keys.push_back(parse_vary(v, base));
    for (std::size_t k = 0; k + 1 < keys.size(); ++k) {
      if (keys[k].key == keys.back().key) {
        throw InputError("--vary " + keys.back().key +
                         " is given twice: put all its values in one --vary (e.g. " +
                         keys.back().key + "=1,2,3)");
      }
    }
  }
  auto points = grid_points(keys);
  // The defaults are a point of their own unless the grid already holds them.
  std::vector<double> defaults;
  for (const auto& k : keys) defaults.push_back(config_value(base, k.key));
  std::size_t default_point = points.size();
  for (std::size_t p = 0; p < points.size(); ++p) {
    if (points[p] == defaults) default_point = p;
  }
  if (default_point == points.size()) points.push_back(defaults);
  // Each point's keys checked against each other as a scan checks its config, before any run:
  // in a job the error would only count as a failed run.
  for (const auto& speed : opt.speeds) {
    for (const auto& point : points) {
      RunConfig cfg = base;
      apply_speed_preset(cfg, speed);
      for (const auto& s : opt.settings) apply_setting(cfg, s, "--set");
      std::string where;
      for (std::size_t k = 0; k < keys.size(); ++k) {
        apply_setting(cfg, keys[k].key + "=" + n(point[k]), "--vary");
        where += (k ? "," : "") + keys[k].key + "=" + n(point[k]);
      }
      const auto conflict = config_conflict(cfg);
      if (conflict) throw InputError("--vary point " + where + ": " + conflict->problem);
    }
  }

  std::vector<sim::Scene> scenes;
  for (const auto& path : opt.scenes) scenes.push_back(sim::load_scene(path));

  std::vector<Job> jobs;
  for (std::size_t s = 0; s < scenes.size(); ++s) {
    for (std::size_t sp = 0; sp < opt.speeds.size(); ++sp) {
      for (std::size_t p = 0; p < points.size(); ++p) {
        for (int seed = 1; seed <= opt.seeds; ++seed) {
          jobs.push_back({s, sp, p, static_cast<std::uint64_t>(seed)});
        }
      }
    }
  }
  std::vector<sim::RunMetrics> results(jobs.size());
  std::vector<char> ok(jobs.size(), 0);
  const int threads = job_threads(jobs.size(), opt.jobs);
  ProgressBar bar("sweep " + std::to_string(jobs.size()) + " runs");
  std::mutex progress_mutex;
  std::size_t done = 0;
  const auto start = std::chrono::steady_clock::now();
  run_parallel(jobs.size(), threads, [&](std::size_t i, int) {
    const Job& job = jobs[i];
    try {
      RunConfig cfg = base;
      apply_speed_preset(cfg, opt.speeds[job.speed]);
      cfg.controller.scan_length_mm = scenes[job.scene].scan_length_mm;
      for (const auto& s : opt.settings) apply_setting(cfg, s, "--set");
      for (std::size_t k = 0; k < keys.size(); ++k) {
        apply_setting(cfg, keys[k].key + "=" + n(points[job.point][k]), "--vary");
      }
      cfg.sim.seed = job.seed;
      const auto run = sim::run_scan(scenes[job.scene], cfg.controller, cfg.rig, cfg.sim, false);
      results[i] = run.metrics;
      ok[i] = run.result.final_state == ControllerState::kDone;
    } catch (const std::exception&) {
      ok[i] = 0;
    }
    std::lock_guard<std::mutex> lock(progress_mutex);
    ++done;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double eta = elapsed / static_cast<double>(done) * static_cast<double>(jobs.size() - done);
    char phase[48];
    std::snprintf(phase, sizeof phase, "%zu/%zu, %.0f s left", done, jobs.size(), eta);
    bar.update(phase, static_cast<double>(done) / static_cast<double>(jobs.size()));
  });
  bar.finish();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // sweep.csv: one row per scene, speed and point; mean and sample spread over the seeds.
  std::ostringstream csv;
  csv << "scene,speed";
  for (const auto& k : keys) csv << "," << k.key;
  csv << ",is_default,seeds,failed";
  for (const auto& m : metrics) csv << "," << m.name << "_mean," << m.name << "_sd";
  csv << "\n";
  std::cout << "sweep: " << jobs.size() << " runs in " << std::fixed;
  std::cout.precision(1);
  std::cout << wall_s << " s on " << threads << " threads (" << static_cast<double>(jobs.size()) / wall_s
            << " runs/s)\n";
  std::cout.unsetf(std::ios::fixed);
  std::cout << "best " << opt.metric << " per scene and speed:\n";
  std::size_t j = 0;
  for (std::size_t s = 0; s < scenes.size(); ++s) {
    for (std::size_t sp = 0; sp < opt.speeds.size(); ++sp) {
      std::vector<double> point_mean(points.size(), std::nan(""));
      for (std::size_t p = 0; p < points.size(); ++p) {
        std::vector<std::vector<double>> per_metric(metrics.size());
        int failed = 0;
        for (int seed = 0; seed < opt.seeds; ++seed, ++j) {
          if (!ok[j]) {
            ++failed;
            continue;
          }
          for (std::size_t m = 0; m < metrics.size(); ++m) {
            per_metric[m].push_back(metrics[m].value(results[j]));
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
  std::filesystem::create_directories(opt.out);
  const std::filesystem::path path = std::filesystem::path(opt.out) / "sweep.csv";
  write_file_atomically(path, csv.str());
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

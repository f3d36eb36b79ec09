#include "regress_command.h"

#include <yaml-cpp/yaml.h>

#include <climits>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

#include "cli_options.h"
#include "lf/core/input_error.h"
#include "lf/log/atomic_file.h"
#include "lf/log/event_format.h"
#include "lf/sim/scan_run.h"
#include "parallel_jobs.h"
#include "progress_bar.h"
#include "run_config.h"
#include "run_metric_table.h"
#include "yaml_number.h"

namespace lf::app {
namespace {

// The regression set: the thesis's three objects at both speeds with the three real controllers.
const char* const kScenes[] = {"arm", "lego", "stone"};
const char* const kSpeeds[] = {"normal", "high"};
const char* const kControllers[] = {"none", "thesis", "thesis-compat"};

struct Key {
  std::string scene, speed, controller;
  bool operator<(const Key& o) const {
    return std::tie(scene, speed, controller) < std::tie(o.scene, o.speed, o.controller);
  }
};

struct RegressOptions {
  std::string baseline_path = std::string(LF_SOURCE_DIR) + "/data/regression/baseline.yaml";
  bool update = false;
  int jobs = 0;
  std::vector<std::string> settings;
};

HelpText regress_help() {
  HelpText h;
  h.examples = {"linefocus regress            # exit 1 if a metric got worse than the baseline",
                "linefocus regress --set rig.laser.noise_mm=0.9   # ten times the noise: exit 1"};
  h.usage = {"linefocus regress [--update] [--baseline FILE] [--set KEY=VALUE ...] [--jobs N]"};
  h.about =
      R"(
Runs the regression set (arm, lego, stone x normal, high x none, thesis, thesis-compat; seed 1,
no cube) and compares every focus metric with the checked-in baseline: prints baseline, now and
difference, marks the metrics that got worse than their tolerance, and exits 1 if any did.
--update rewrites the baseline with the current results (do it on purpose, after a change that
is meant to move the numbers). --set changes the twin or the controller for every run, e.g.
--set rig.laser.noise_mm=0.9 to see what ten times the laser noise does.
)";
  return h;
}

void add_regress_options(CLI::App& app, RegressOptions& o) {
  add_flag(app, "--update", o.update, "rewrite the baseline with the current results");
  add_text(app, "--baseline", o.baseline_path, "FILE", "the baseline")
      ->default_str("data/regression/baseline.yaml in the source tree");
  add_settings(app, o.settings, "a config key for every run, as for scan (repeatable)");
  add_jobs(app, o.jobs, INT_MAX, "threads, N >= 1 (default: every core)");
}

using Baseline = std::map<Key, std::map<std::string, double>>;

Baseline read_baseline(const std::string& path) {
  if (!std::filesystem::exists(path)) {
    throw InputError(path + ": no baseline (create it with 'linefocus regress --update')");
  }
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  Baseline baseline;
  for (const auto& run : root["runs"]) {
    Key k{run["scene"].as<std::string>(), run["speed"].as<std::string>(),
          run["controller"].as<std::string>()};
    for (const auto& kv : run["metrics"]) {
      baseline[k][kv.first.as<std::string>()] = kv.second.as<double>();
    }
  }
  return baseline;
}

std::vector<Key> regression_set() {
  std::vector<Key> keys;
  for (const char* s : kScenes)
    for (const char* sp : kSpeeds)
      for (const char* c : kControllers) keys.push_back({s, sp, c});
  return keys;
}

/// Each run's metrics, in the order of keys; nullopt when one failed (said on stderr).
std::optional<std::vector<sim::RunMetrics>> run_set(const std::vector<Key>& keys,
                                                    const RegressOptions& opt) {
  std::map<std::string, sim::Scene> scenes;
  for (const char* s : kScenes) {
    scenes[s] = sim::load_scene(std::string(LF_SOURCE_DIR) + "/scenes/" + s + ".yaml");
  }
  std::vector<sim::RunMetrics> results(keys.size());
  std::vector<std::string> errors(keys.size());
  ProgressBar bar("regress " + std::to_string(keys.size()) + " runs");
  run_parallel(keys.size(), job_threads(keys.size(), opt.jobs), [&](std::size_t i, int) {
    try {
      RunConfig cfg;
      cfg.controller.policy = parse_focus_policy(keys[i].controller);
      apply_speed_preset(cfg, keys[i].speed);
      cfg.controller.scan_length_mm = scenes.at(keys[i].scene).scan_length_mm;
      for (const auto& s : opt.settings) apply_setting(cfg, s, "--set");
      const auto run = sim::run_scan(scenes.at(keys[i].scene), cfg.controller, cfg.rig, cfg.sim, false);
      if (run.result.final_state != ControllerState::kDone) errors[i] = run.result.end_reason;
      results[i] = run.metrics;
    } catch (const std::exception& e) {
      errors[i] = e.what();
    }
  });
  bar.update("done", 1.0);
  bar.finish();
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (!errors[i].empty()) {
      std::cerr << "linefocus: regress: " << keys[i].scene << " " << keys[i].speed << " "
                << keys[i].controller << " failed: " << errors[i] << "\n";
      return std::nullopt;
    }
  }
  return results;
}

void write_baseline(const std::string& path, const std::vector<Key>& keys,
                    const std::vector<sim::RunMetrics>& results) {
  YAML::Emitter y;
  y << YAML::Comment(
      "Regression baseline of `linefocus regress`: scene x speed x controller -> metrics\n"
      "(seed 1, no cube). Tolerances are in app/run_metric_table.cpp. Rewrite on purpose "
      "with\n`linefocus regress --update`.");
  y << YAML::BeginMap << YAML::Key << "runs" << YAML::Value << YAML::BeginSeq;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    y << YAML::BeginMap;
    y << YAML::Key << "scene" << YAML::Value << keys[i].scene;
    y << YAML::Key << "speed" << YAML::Value << keys[i].speed;
    y << YAML::Key << "controller" << YAML::Value << keys[i].controller;
    y << YAML::Key << "metrics" << YAML::Value << YAML::BeginMap;
    for (const auto& m : tabulated_run_metrics()) {
      y << YAML::Key << std::string(m.name) << YAML::Value << YamlNumber{m.value(results[i])};
    }
    y << YAML::EndMap << YAML::EndMap;
  }
  y << YAML::EndSeq << YAML::EndMap;
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  write_file_atomically(path, yaml_document(y));
  std::cout << "regress: baseline rewritten: " << path << " (" << keys.size() << " runs)\n";
}

/// Prints baseline, now and difference per metric: the number that got worse than tolerated
/// (a run missing from the baseline counts as one).
int print_regressions(const Baseline& baseline, const std::vector<Key>& keys,
                      const std::vector<sim::RunMetrics>& results) {
  int regressions = 0;
  std::printf("%-6s %-6s %-13s %-24s %11s %11s %11s\n", "scene", "speed", "controller", "metric",
              "baseline", "now", "diff");
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const auto it = baseline.find(keys[i]);
    if (it == baseline.end()) {
      std::printf("%-6s %-6s %-13s missing from the baseline\n", keys[i].scene.c_str(),
                  keys[i].speed.c_str(), keys[i].controller.c_str());
      ++regressions;
      continue;
    }
    for (const auto& m : tabulated_run_metrics()) {
      if (!m.regress_tolerance) continue;  // not a quality metric: counts, speeds
      const std::string name(m.name);
      const auto b = it->second.find(name);
      if (b == it->second.end()) continue;
      const double now = m.value(results[i]);
      const double diff = now - b->second;
      const bool worse = m.improvement_sign() * diff < -*m.regress_tolerance;
      regressions += worse;
      std::printf("%-6s %-6s %-13s %-24s %11.4f %11.4f %+11.4f%s\n", keys[i].scene.c_str(),
                  keys[i].speed.c_str(), keys[i].controller.c_str(), name.c_str(), b->second, now,
                  diff, worse ? "  REGRESSED" : "");
    }
  }
  return regressions;
}

int run_regress(const RegressOptions& opt) {
  {
    RunConfig check;
    for (const auto& s : opt.settings) apply_setting(check, s, "--set");
    check_config(check);
  }
  const Baseline baseline = opt.update ? Baseline{} : read_baseline(opt.baseline_path);
  const std::vector<Key> keys = regression_set();
  const auto results = run_set(keys, opt);
  if (!results) return 1;
  if (opt.update) {
    write_baseline(opt.baseline_path, keys, *results);
    return 0;
  }
  if (const int regressions = print_regressions(baseline, keys, *results)) {
    std::printf("regress: %d metric(s) regressed beyond tolerance\n", regressions);
    return 1;
  }
  std::printf("regress: no regression (%zu runs)\n", keys.size());
  return 0;
}

}  // namespace

Command add_regress_command(CLI::App& root) {
  auto opt = std::make_shared<RegressOptions>();
  CLI::App& app = add_command(
      root, "regress", "regression runs against data/regression/baseline.yaml", regress_help());
  add_regress_options(app, *opt);
  return {&app, [opt] { return run_regress(*opt); }};
}

}  // namespace lf::app

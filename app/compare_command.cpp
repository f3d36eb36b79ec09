#include "compare_command.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include "cli_args.h"
#include "compare_run.h"
#include "compare_table.h"
#include "lf/core/input_error.h"
#include "lf/log/atomic_file.h"
#include "lf/sim/scene.h"
#include "oracle_config.h"
#include "plot_scripts.h"
#include "progress_bar.h"
#include "run_calibration.h"
#include "run_config.h"
#include "run_folder.h"

namespace lf::app {
namespace {

const std::vector<std::string> kControllers{"none", "thesis", "thesis-compat", "oracle"};
const std::vector<std::string> kSpeeds{"normal", "high"};

struct CompareOptions {
  std::vector<std::string> scene_paths;
  std::vector<std::string> controllers = kControllers;
  std::vector<std::string> speeds = kSpeeds;
  int seeds = 1;
  std::optional<std::string> out_dir;  ///< default: runs/compare, or runs/compare_2 ... when taken
  bool force = false;
  int jobs = 0;  ///< 0: as many as help, up to 2
  bool no_vibration_artifacts = false;
  std::optional<std::string> calibration;
  bool plots = false;
  bool help = false;
};

std::vector<std::string> split_list(const std::string& option, const std::string& text,
                                    const std::vector<std::string>& known) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) {
    if (std::find(known.begin(), known.end(), item) == known.end()) {
      std::string names;
      for (const auto& k : known) names += (names.empty() ? "" : ", ") + k;
      throw InputError(option + " " + text + ": unknown '" + item + "' (known: " + names + ")");
    }
    if (std::find(out.begin(), out.end(), item) != out.end()) {
      throw InputError(option + " " + text + ": '" + item + "' given twice");
    }
    out.push_back(item);
  }
  if (out.empty()) throw InputError(option + ": empty list");
  return out;
}

int positive_int(const std::string& option, const std::string& text, int max) {
  try {
    std::size_t used = 0;
    const int v = std::stoi(text, &used);
    if (used == text.size() && v >= 1 && v <= max) return v;
  } catch (const std::exception&) {
  }
  throw InputError(option + " " + text + ": not a whole number in 1.." + std::to_string(max));
}

CompareOptions parse(const std::vector<std::string>& args) {
  CompareOptions o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      o.help = true;
    } else if (a == "--controllers") {
      o.controllers = split_list(a, need_value(args, i), simulated_controllers());
    } else if (a == "--speeds") {
      o.speeds = split_list(a, need_value(args, i), kSpeeds);
    } else if (a == "--seeds") {
      o.seeds = positive_int(a, need_value(args, i), 1000);
    } else if (a == "--out") {
      o.out_dir = need_value(args, i);
    } else if (a == "--force") {
      o.force = true;
    } else if (a == "--jobs") {
      o.jobs = positive_int(a, need_value(args, i), 64);
    } else if (a == "--no-vibration-artifacts") {
      o.no_vibration_artifacts = true;
    } else if (a == "--calibration") {
      o.calibration = need_value(args, i);
    } else if (a == "--plots") {
      o.plots = true;
    } else if (!a.empty() && a[0] == '-') {
      throw InputError("unknown option " + a + " (see 'linefocus compare --help')");
    } else {
      o.scene_paths.push_back(a);
    }
  }
  return o;
}

// Progress over all runs: finished runs plus the fractions of those under way.
class CompareProgress {
 public:
  CompareProgress(std::size_t runs, int threads)
      : bar_("compare " + std::to_string(runs) + " runs"), runs_(runs), current_(threads, 0.0) {}
  void update(int thread, double fraction) {
    const std::lock_guard<std::mutex> lock(mutex_);
    current_[static_cast<std::size_t>(thread)] = fraction;
    draw();
  }
  void finished(int thread) {
    const std::lock_guard<std::mutex> lock(mutex_);
    current_[static_cast<std::size_t>(thread)] = 0.0;
    ++done_;
    draw();
  }
  void close() {
    const std::lock_guard<std::mutex> lock(mutex_);
    bar_.finish();
  }

 private:
  void draw() {
    double sum = static_cast<double>(done_);
    for (double f : current_) sum += f;
    bar_.update(std::to_string(done_) + "/" + std::to_string(runs_),
                sum / static_cast<double>(runs_));
  }
  std::mutex mutex_;
  ProgressBar bar_;
  std::size_t runs_;
  std::size_t done_ = 0;
  std::vector<double> current_;
};

}  // namespace

void print_compare_help() {
  std::cout <<
      R"(usage: linefocus compare SCENE.yaml... [options]

Runs every combination of scene, controller, speed and seed on the digital twin (no cube is
rendered; the sharpness is measured on one band), prints the table and writes compare.csv and
compare.md to DIR with every metric as the mean and spread over the seeds, and each controller's
in-DOF fraction relative to the oracle (the physical limit: 100 %). Each run's folder is kept under
DIR/runs/<scene>-<controller>-<speed>-<seed> (readable by scripts/plot_run.py).

options:
  --controllers LIST  comma-separated: none, thesis, thesis-compat, planned, pause-and-adjust,
                      oracle, oracle-lookahead (see scan --help)
                                          (default none, thesis, thesis-compat, oracle)
  --speeds LIST       comma-separated: normal, high                           (default both)
  --seeds N           seeds 1..N for each combination                          (default 1)
  --out DIR           output folder (default runs/compare, or runs/compare_2 ... when taken);
                      an existing DIR is refused
  --force             replace an existing --out DIR that is a compare folder of ours (nothing
                      in it but the tables, the plots and run folders)
  --jobs N            runs at the same time (default: up to 2, as many as help)
  --no-vibration-artifacts
                      the oracles keep vibration below the visible threshold (see scan --help)
  --calibration FILE  every controller but thesis-compat believes this calibration file from
                      'linefocus calibrate' (as scan does); without it, the thesis's values, so
                      that a table does not depend on what was calibrated on this machine
  --plots             draw the excerpts and bar chart with scripts/plot_compare.py, run by the
                      first Python that has matplotlib and numpy: $LINEFOCUS_PYTHON when set,
                      else python3, else /usr/bin/python3
  -h, --help          this help

The results do not depend on --jobs: every run is deterministic and the table is sorted by scene,
speed and controller. exit codes: 0 success, 1 a run failed, 2 bad usage or bad input.
)";
}

int run_compare_command(const std::vector<std::string>& args) {
  const CompareOptions opt = parse(args);
  if (opt.help) {
    print_compare_help();
    return 0;
  }
  if (opt.scene_paths.empty()) {
    throw InputError("compare needs at least one scene file (see 'linefocus compare --help')");
  }
  if (opt.no_vibration_artifacts &&
      std::none_of(opt.controllers.begin(), opt.controllers.end(), is_oracle)) {
    throw InputError("--no-vibration-artifacts applies to the oracles, and none is compared");
  }
  // Load and check everything before any run starts.
  std::vector<sim::Scene> scenes;
  std::vector<std::string> names;
  for (const auto& path : opt.scene_paths) {
    scenes.push_back(sim::load_scene(path));
    if (std::find(names.begin(), names.end(), scenes.back().name) != names.end()) {
      throw InputError(path + ": a scene named '" + scenes.back().name + "' is already compared");
    }
    names.push_back(scenes.back().name);
  }
  std::optional<CompareCalibration> calibration;
  if (opt.calibration) {
    if (!std::filesystem::exists(*opt.calibration)) {
      throw InputError("--calibration " + *opt.calibration + ": no such file");
    }
    RunConfig base;
    for (const auto& w : load_run_calibration(base, *opt.calibration, {})) {
      std::cerr << "linefocus: warning: " << w << "\n";
    }
    calibration = CompareCalibration{base.calibration_file, base.calibration_status,
                                     base.controller.calibration};
  }
  std::vector<CompareJob> jobs;
  for (std::size_t s = 0; s < scenes.size(); ++s) {
    for (const auto& speed : opt.speeds) {
      for (const auto& controller : opt.controllers) {
        for (int seed = 1; seed <= opt.seeds; ++seed) {
          jobs.push_back({s, controller, speed, static_cast<std::uint64_t>(seed)});
        }
      }
    }
  }
  // The whole compare is one folder written as DIR.partial and renamed when the tables are done.
  RunFolder folder(
      opt.out_dir ? std::filesystem::path(*opt.out_dir) : first_free_name("runs/compare"),
      opt.force, compare_kind());
  const std::filesystem::path& out_dir = folder.work_path();
  std::error_code ec;
  std::filesystem::create_directories(out_dir / "runs", ec);
  if (ec) throw std::runtime_error(out_dir.string() + ": cannot create: " + ec.message());

  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const int threads = static_cast<int>(std::min<std::size_t>(
      jobs.size(), opt.jobs > 0 ? static_cast<std::size_t>(opt.jobs) : std::min(2u, cores)));
  // Each run writes only its own slot, so the results are in job order whatever the threads do.
  std::vector<CompareResult> results(jobs.size());
  std::atomic<std::size_t> next{0};
  CompareProgress progress(jobs.size(), threads);
  const auto wall_start = std::chrono::steady_clock::now();
  auto worker = [&](int thread) {
    for (std::size_t i = next++; i < jobs.size(); i = next++) {
      const CompareJob& job = jobs[i];
      const std::string run_name = names[job.scene] + "-" + job.controller + "-" + job.speed + "-" +
                                   std::to_string(job.seed);
      try {
        results[i] = run_compare_job(scenes[job.scene], opt.scene_paths[job.scene], job,
                                     opt.no_vibration_artifacts,
                                     calibration ? &*calibration : nullptr,
                                     out_dir / "runs" / run_name,
                                     [&](double f) { progress.update(thread, f); });
      } catch (const std::exception& e) {
        results[i].job = job;
        results[i].error = e.what();
      }
      progress.finished(thread);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker, t);
  worker(0);
  for (auto& t : pool) t.join();
  progress.close();
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  const auto rows = summarise(results, names, opt.speeds, opt.controllers);
  std::string title = "linefocus compare:";
  for (const auto& n : names) title += " " + n;
  title += " (" + std::to_string(opt.seeds) + (opt.seeds == 1 ? " seed)" : " seeds)");
  write_file_atomically(out_dir / "compare.csv", compare_csv(rows));
  write_file_atomically(out_dir / "compare.md", compare_markdown(rows, title));
  folder.commit();
  const std::filesystem::path& final_dir = folder.final_path();
  std::cout << title << "\n\n" << compare_console(rows);
  for (const auto& note : above_oracle_notes(rows)) std::cout << "\nnote: " << note << "\n";
  char buf[128];
  std::snprintf(buf, sizeof buf, "\n%zu runs in %.1f s on %d thread%s; ", jobs.size(), wall_s,
                threads, threads == 1 ? "" : "s");
  std::cout << buf << "tables in " << (final_dir / "compare.md").string() << " and "
            << (final_dir / "compare.csv").string() << "\n";
  int failed = 0;
  for (const auto& r : results) {
    if (r.ok) continue;
    ++failed;
    std::cerr << "linefocus: run " << names[r.job.scene] << " " << r.job.controller << " "
              << r.job.speed << " seed " << r.job.seed << " failed: " << r.error << "\n";
  }
  if (opt.plots && !run_plot_script("plot_compare.py", final_dir)) return 1;
  return failed > 0 ? 1 : 0;
}

}  // namespace lf::app

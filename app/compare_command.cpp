#include "compare_command.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include "cli_args.h"
#include "cli_options.h"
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

struct CompareOptions {
  std::vector<std::string> scene_paths;
  std::vector<std::string> controllers = kControllers;
  std::vector<std::string> speeds = scan_speeds();
  int seeds = 1;
  std::optional<std::string> out_dir;  ///< default: runs/compare, or runs/compare_2 ... when taken
  bool force = false;
  int jobs = 0;  ///< 0: as many as help, up to 2
  bool no_vibration_artifacts = false;
  std::optional<std::string> calibration;
  bool plots = false;
};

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

HelpText compare_help() {
  HelpText h;
  h.examples = {
      "linefocus compare scenes/arm.yaml scenes/lego.yaml scenes/stone.yaml --seeds 3",
      "linefocus compare scenes/lego.yaml --controllers thesis,planned,oracle --speeds high"};
  h.usage = {"linefocus compare SCENE.yaml... [options]"};
  h.synopsis = "compare SCENE...";
  h.about =
      R"(Runs every combination of scene, controller, speed and seed on the digital twin (no cube is
rendered; the sharpness is measured on one band), prints the table and writes compare.csv and
compare.md to DIR with every metric as the mean and spread over the seeds, and each controller's
in-DOF fraction relative to the oracle (the physical limit: 100 %). Each run's folder is kept under
DIR/runs/<scene>-<controller>-<speed>-<seed> (readable by scripts/plot_run.py).
)";
  h.footer =
      R"(
The results do not depend on --jobs: every run is deterministic and the table is sorted by scene,
speed and controller. exit codes: 0 success, 1 a run failed, 2 bad usage or bad input.
)";
  return h;
}

void add_compare_options(CLI::App& app, CompareOptions& o) {
  add_scenes(app, o.scene_paths, "the scenes, each run with every controller, speed and seed");
  add_value(
      app, "--controllers",
      [&o](const std::string& v) {
        o.controllers = parse_name_list("--controllers", v, "controller", simulated_controllers());
      },
      "LIST", "comma-separated: " + join_names(simulated_controllers()) + " (see scan --help)")
      ->default_str(join_names(kControllers, ","));
  add_speeds(app, o.speeds, "comma-separated: normal, high");
  add_seeds(app, o.seeds, 1000, "seeds 1..N for each combination, N up to 1000");
  add_out(app, o.out_dir, "DIR",
          "output folder (default runs/compare, or runs/compare_2 ... when taken); an existing "
          "DIR is refused");
  add_flag(app, "--force", o.force,
           "replace an existing --out DIR that is a compare folder of ours (nothing in it but the "
           "tables, the plots and run folders)");
  add_jobs(app, o.jobs, 64, "runs at the same time, up to 64 (default: up to 2, as many as help)");
  add_flag(app, "--no-vibration-artifacts", o.no_vibration_artifacts,
           "the oracles keep vibration below the visible threshold (see scan --help)");
  add_calibration(app, o.calibration, CalibrationUse::kRead,
                  "every controller but thesis-compat believes this calibration file from "
                  "'linefocus calibrate' (as scan does); without it, the thesis's values, so that "
                  "a table does not depend on what was calibrated on this machine");
  add_plots(app, o.plots, "the excerpts and bar chart", "plot_compare.py");
}

/// The scenes compared, loaded, and their names (each once).
struct CompareScenes {
  std::vector<sim::Scene> scenes;
  std::vector<std::string> names;
};

CompareScenes load_scenes(const std::vector<std::string>& paths) {
  CompareScenes c;
  for (const auto& path : paths) {
    c.scenes.push_back(sim::load_scene(path));
    if (std::find(c.names.begin(), c.names.end(), c.scenes.back().name) != c.names.end()) {
      throw InputError(path + ": a scene named '" + c.scenes.back().name + "' is already compared");
    }
    c.names.push_back(c.scenes.back().name);
  }
  return c;
}

/// --calibration's file as every run but thesis-compat believes it; nullopt: the thesis's values.
std::optional<CompareCalibration> load_calibration(const std::optional<std::string>& path) {
  if (!path) return std::nullopt;  // else an existing file (add_calibration)
  RunConfig base;
  for (const auto& w : load_run_calibration(base, *path)) {
    std::cerr << "linefocus: warning: " << w << "\n";
  }
  return CompareCalibration{base.calibration_file, base.calibration_status,
                            base.controller.calibration};
}

/// Runs every job on `threads` threads, each into out_dir/runs/<scene>-<controller>-<speed>-<seed>.
/// Each run writes only its own slot, so the results are in job order whatever the threads do.
std::vector<CompareResult> run_jobs(const CompareOptions& opt, const CompareScenes& c,
                                    const std::optional<CompareCalibration>& calibration,
                                    const std::vector<CompareJob>& jobs,
                                    const std::filesystem::path& out_dir, int threads) {
  std::vector<CompareResult> results(jobs.size());
  std::atomic<std::size_t> next{0};
  CompareProgress progress(jobs.size(), threads);
  auto worker = [&](int thread) {
    for (std::size_t i = next++; i < jobs.size(); i = next++) {
      const CompareJob& job = jobs[i];
      const std::string run_name = c.names[job.scene] + "-" + job.controller + "-" + job.speed +
                                   "-" + std::to_string(job.seed);
      try {
        results[i] = run_compare_job(
            c.scenes[job.scene], opt.scene_paths[job.scene], job, opt.no_vibration_artifacts,
            calibration ? &*calibration : nullptr, out_dir / "runs" / run_name,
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
  return results;
}

int run_compare(const CompareOptions& opt) {
  if (opt.scene_paths.empty()) {
    throw InputError("compare needs at least one scene file (see 'linefocus compare --help')");
  }
  if (opt.no_vibration_artifacts &&
      std::none_of(opt.controllers.begin(), opt.controllers.end(), is_oracle)) {
    throw InputError("--no-vibration-artifacts applies to the oracles, and none is compared");
  }
  // Load and check everything before any run starts.
  const CompareScenes c = load_scenes(opt.scene_paths);
  const std::vector<std::string>& names = c.names;
  const std::optional<CompareCalibration> calibration = load_calibration(opt.calibration);
  std::vector<CompareJob> jobs;
  for (std::size_t s = 0; s < c.scenes.size(); ++s) {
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
  const auto wall_start = std::chrono::steady_clock::now();
  const std::vector<CompareResult> results = run_jobs(opt, c, calibration, jobs, out_dir, threads);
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

}  // namespace

Command add_compare_command(CLI::App& root) {
  auto opt = std::make_shared<CompareOptions>();
  CLI::App& app = add_command(root, "compare",
                              "run controllers x speeds x seeds and tabulate them against the "
                              "oracle",
                              compare_help());
  add_compare_options(app, *opt);
  return {&app, [opt] { return run_compare(*opt); }};
}

}  // namespace lf::app

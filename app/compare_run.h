#pragma once
// One run of `linefocus compare`: a scan without the cube, written to its own run folder.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "lf/core/controller_config.h"
#include "lf/sim/run_metrics.h"
#include "lf/sim/scene.h"

namespace lf::app {

/// Which scan to run: a scene (by index into the compare's scene list), a controller name (none,
/// thesis, thesis-compat or oracle), a speed preset and a seed.
struct CompareJob {
  std::size_t scene = 0;
  std::string controller;
  std::string speed;
  std::uint64_t seed = 1;
};

/// The calibration every run but thesis-compat believes (loaded once by the compare).
struct CompareCalibration {
  std::string file;
  std::string status;
  CalibrationBelief belief;
};

struct CompareResult {
  CompareJob job;
  bool ok = false;
  std::string error;  ///< why the scan did not finish, when !ok
  sim::RunMetrics metrics;
};

/// Runs job on scene into folder (committed when the scan finishes, left as .partial if not):
/// config.yaml, events.jsonl, lines.csv, refocus.csv, prerun.yaml, metrics.yaml, focus_band.png.
/// progress(fraction of the scan done) is called from the calling thread. The scene is only read,
/// so one scene may serve runs on several threads. calibration: null for the thesis's beliefs.
CompareResult run_compare_job(const sim::Scene& scene, const std::string& scene_path,
                              const CompareJob& job, bool no_vibration_artifacts,
                              const CompareCalibration* calibration,
                              const std::filesystem::path& folder,
                              const std::function<void(double)>& progress);

}  // namespace lf::app

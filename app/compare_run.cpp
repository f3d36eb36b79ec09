#include "compare_run.h"

#include <optional>

#include "lf/sim/oracle_driver.h"
#include "oracle_config.h"
#include "run_config.h"
#include "run_folder.h"
#include "sim_run.h"

namespace lf::app {

CompareResult run_compare_job(const sim::Scene& scene, const std::string& scene_path,
                              const CompareJob& job, bool no_vibration_artifacts,
                              const CompareCalibration* calibration,
                              const std::filesystem::path& folder_path,
                              const std::function<void(double)>& progress) {
  const bool oracle = is_oracle(job.controller);
  RunConfig cfg;
  cfg.scene_path = scene_path;
  cfg.controller.policy = simulated_controller_policy(job.controller);
  apply_speed_preset(cfg, job.speed);
  cfg.controller.scan_length_mm = scene.scan_length_mm;
  cfg.sim.seed = job.seed;
  cfg.sim.render_cube = false;
  if (calibration && cfg.controller.policy != FocusPolicy::kThesisCompat) {
    cfg.controller.calibration = calibration->belief;
    cfg.calibration_file = calibration->file;
    cfg.calibration_status = calibration->status;
  }

  std::optional<sim::OracleOptions> oracle_opts;
  if (oracle) oracle_opts = oracle_options(cfg, job.controller, no_vibration_artifacts);

  RunFolder folder(folder_path, false);
  SimRunSpec spec;
  spec.controller = job.controller;
  spec.oracle = oracle_opts;
  spec.description = "linefocus compare run of " + scene.name + " (" + job.controller + ")";
  spec.measure_sharpness = true;
  spec.write_focus_band = true;
  const SimRunOutcome run =
      run_sim(scene, cfg, spec, folder, [&](ControllerState, double f) { progress(f); });
  CompareResult out;
  out.job = job;
  out.metrics = run.metrics;
  out.ok = run.done();
  if (out.ok) {
    folder.commit();
  } else {
    out.error = run.result.end_reason;
  }
  return out;
}

}  // namespace lf::app

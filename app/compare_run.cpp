#include "compare_run.h"

#include <fstream>
#include <optional>
#include <stdexcept>

#include "lf/core/scan_controller.h"
#include "lf/log/event_log_writer.h"
#include "lf/runtime/session.h"
#include "lf/sim/line_quality_probe.h"
#include "lf/sim/oracle_driver.h"
#include "lf/sim/sim_harness.h"
#include "oracle_config.h"
#include "run_config.h"
#include "run_folder.h"
#include "run_writer.h"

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
  {
    std::ofstream c(folder.file("config.yaml"));
    c << resolved_config_yaml(cfg);
    if (oracle) c << oracle_config_yaml(job.controller, *oracle_opts);
    if (!c) throw std::runtime_error(folder.file("config.yaml").string() + ": write failed");
  }
  EventLogWriter events(folder.file("events.jsonl").string());
  ScanController controller(cfg.controller);
  Session session(controller, &events);
  RunWriter writer(folder, cfg.rig.camera, false,
                   "linefocus compare run of " + scene.name + " (" + job.controller + ")");
  sim::LineQualityProbe probe(scene, cfg.rig.camera, true, cfg.sim.seed, &writer);
  sim::SimHarness harness(scene, cfg.rig, cfg.sim);
  std::optional<sim::OracleDriver> driver;
  if (oracle) {
    driver.emplace(scene, cfg.rig, cfg.sim, cfg.controller.scan_length_mm, *oracle_opts);
    harness.set_z_driver(&*driver);
  }
  const sim::RunResult result =
      harness.run(session, &probe, [&](ControllerState, double f) { progress(f); });

  CompareResult out;
  out.job = job;
  events.flush();
  out.metrics = writer.finish(result);
  if (probe.lines() > 0) probe.write_band_png(folder.file("focus_band.png").string());
  out.ok = result.final_state == ControllerState::kDone;
  if (out.ok) {
    folder.commit();
  } else {
    out.error = result.end_reason;
  }
  return out;
}

}  // namespace lf::app

#include "sim_run.h"

#include <chrono>
#include <fstream>
#include <stdexcept>

#include "lf/core/scan_controller.h"
#include "lf/log/event_log_writer.h"
#include "lf/runtime/session.h"
#include "lf/sim/line_quality_probe.h"
#include "oracle_config.h"

namespace lf::app {

SimRunOutcome run_sim(const sim::Scene& scene, RunConfig& cfg, const SimRunSpec& spec,
                      RunFolder& folder, const sim::ProgressFn& progress) {
  {
    std::ofstream c(folder.file("config.yaml"));
    c << resolved_config_yaml(cfg);
    if (spec.oracle) c << oracle_config_yaml(spec.controller, *spec.oracle);
    if (!c) throw std::runtime_error(folder.file("config.yaml").string() + ": write failed");
  }
  EventLogWriter events(folder.file("events.jsonl").string());
  ScanController controller(cfg.controller);
  Session session(controller, &events);
  RunWriter writer(folder, cfg.rig.camera, cfg.sim.render_cube, spec.description, spec.info);
  sim::SimHarness harness(scene, cfg.rig, cfg.sim);
  sim::LineQualityProbe probe(scene, cfg.rig.camera, spec.measure_sharpness, cfg.sim.seed,
                              &writer);
  std::optional<sim::OracleDriver> oracle;
  if (spec.oracle) {
    oracle.emplace(scene, cfg.rig, cfg.sim, cfg.controller.scan_length_mm, *spec.oracle);
    harness.set_z_driver(&*oracle);
  }
  SimRunOutcome out;
  const auto wall_start = std::chrono::steady_clock::now();
  out.result = harness.run(session, &probe, progress);
  out.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  events.flush();
  out.metrics = writer.finish(out.result);
  if (spec.write_focus_band && probe.lines() > 0) {
    probe.write_band_png(folder.file("focus_band.png").string());
  }
  if (oracle) {
    out.oracle = OracleRunSummary{oracle->plan().moves.size(), oracle->planned_lines(),
                                  oracle->plan().out_of_dof_lines, oracle->replayed(),
                                  oracle->vibration_replans()};
  }
  return out;
}

}  // namespace lf::app

#include "sim_run.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "calibration_procedure_log.h"
#include "lf/core/focus_sweep_procedure.h"
#include "lf/core/scan_controller.h"
#include "lf/log/event_log_writer.h"
#include "lf/runtime/session.h"
#include "lf/sim/line_quality_probe.h"
#include "oracle_config.h"

namespace lf::app {
namespace {

/// The initial focus sweep of a scan: the procedure, its log in the run folder's focus/, and
/// its Session, to run before the scan's on the same twin.
class InitialFocusRun {
 public:
  InitialFocusRun(RunFolder& folder, const RunConfig& cfg, const sim::FocusSweepRunConfig& sweep)
      : config_(sim::focus_procedure_config(sweep)),
        procedure_(config_),
        events_((create_dir(folder.file("focus")) / "events.jsonl").string()),
        session_(procedure_, &events_) {
    write_procedure_run_config(folder.file("focus") / "config.yaml", cfg, config_);
  }
  Session& session() { return session_; }

  InitialFocusOutcome outcome(const sim::RunResult& r, const sim::Scene& scene,
                              const RunConfig& cfg) {
    events_.flush();
    InitialFocusOutcome o;
    o.done = r.final_state == ControllerState::kDone;
    o.end_reason = r.end_reason;
    const double surface_mm = scene.height_mm(scene.scan_start_x_mm, scene.track_y_mm);
    o.focal_offset_start_mm = cfg.rig.focus_offset_mm;
    o.focal_offset_end_mm = r.z_focal_final_mm - surface_mm;
    o.sim_time_s = r.sim_time_s;
    if (o.done) {
      o.peak = procedure_.sweep().peak();
      o.chosen_z_mm = *procedure_.chosen_z_mm();
    }
    return o;
  }

 private:
  static std::filesystem::path create_dir(const std::filesystem::path& dir) {
    std::filesystem::create_directories(dir);
    return dir;
  }

  FocusSweepProcedureConfig config_;
  FocusSweepProcedure procedure_;
  EventLogWriter events_;
  Session session_;
};

}  // namespace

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
  std::optional<InitialFocusRun> focus;
  if (spec.initial_focus) {
    focus.emplace(folder, cfg, *spec.initial_focus);
    harness.set_focus_window(spec.initial_focus->image);
  }
  SimRunOutcome out;
  const auto wall_start = std::chrono::steady_clock::now();
  if (focus) {
    Session* const in_turn[] = {&focus->session(), &session};
    const std::vector<sim::RunResult> results = harness.run_in_turn(in_turn, &probe, progress);
    out.focus = focus->outcome(results.front(), scene, cfg);
    out.result = results.back();
    if (!out.focus->done) {
      out.result.final_state = ControllerState::kFault;
      out.result.end_reason = "initial focus sweep: " + out.result.end_reason;
    }
  } else {
    out.result = harness.run(session, &probe, progress);
  }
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

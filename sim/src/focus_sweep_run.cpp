#include "lf/sim/focus_sweep_run.h"

#include <stdexcept>

#include "lf/runtime/session.h"
#include "lf/sim/sim_harness.h"

namespace lf::sim {

FocusSweepProcedureConfig focus_procedure_config(const FocusSweepRunConfig& config) {
  FocusSweepProcedureConfig c;
  c.sweep = config.sweep;
  c.measure = config.measure;
  c.frames_per_step = config.lines_per_step;
  c.z_speed_setting = config.z_speed_setting;
  c.z_counts_per_mm = config.z_counts_per_mm;
  c.pick_z_mm = config.pick_z_mm;
  return c;
}

FocusSweepRunResult run_focus_sweep(const Scene& scene, const RigConfig& rig, SimParams sim,
                                    const FocusSweepRunConfig& config, EventSink* events) {
  FocusSweepProcedure procedure(focus_procedure_config(config));
  sim.render_cube = false;
  Session session(procedure, events);
  SimHarness harness(scene, rig, sim);
  harness.set_focus_window(config.image);
  const RunResult r = harness.run(session, nullptr);
  if (r.final_state != ControllerState::kDone) throw std::runtime_error(r.end_reason);

  FocusSweepRunResult out;
  out.curve = procedure.sweep().curve();
  out.curve_z_focal_mm = r.window_z_focal_mm;
  out.peak = procedure.sweep().peak();
  out.chosen_z_mm = *procedure.chosen_z_mm();
  out.z_focal_start_mm =
      scene.height_mm(scene.scan_start_x_mm, scene.track_y_mm) + rig.focus_offset_mm;
  out.z_focal_final_mm = r.z_focal_final_mm;
  const FocusCamera truth(scene, rig.camera, config.image, sim.seed);
  out.true_focus_mm = truth.window_centre_height_mm(scene.scan_start_x_mm);
  out.sim_time_s = r.sim_time_s;
  return out;
}

}  // namespace lf::sim

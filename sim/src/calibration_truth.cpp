#include "lf/sim/calibration_truth.h"

#include <cmath>
#include <numbers>

#include "lf/core/controller_config.h"
#include "lf/runtime/session.h"
#include "lf/core/move_profile.h"
#include "lf/sim/stage_model.h"

namespace lf::sim {

CalibrationTruth calibration_truth(const RigConfig& rig) {
  CalibrationTruth t;
  t.x_counts_per_mm = rig.x.counts_per_mm;
  t.laser_offset_mm = rig.laser.offset_mm;
  t.laser_tilt_deg = rig.laser.tilt_deg;
  t.laser_delay_s = 0.5 * (rig.laser.average_count - 1) / rig.laser.raw_rate_hz +
                    0.5 / rig.laser.footprint_rate_hz;
  t.z_counts_per_mm = rig.z.counts_per_mm;
  t.z_counts_per_laser_mm_flat =
      rig.z.counts_per_mm * std::cos(rig.laser.tilt_deg * std::numbers::pi / 180.0);
  const StageModel z(AxisId::kZ, rig.z);
  for (std::size_t i = 0; i < kZSpeedSettings.size(); ++i) {
    t.z_speed_counts_per_s[i] = z.speed_counts_per_s(kZSpeedSettings[i]);
  }
  t.z_accel_counts_per_s2 = rig.z.accel_mm_s2 * rig.z.counts_per_mm;
  t.z_decel_counts_per_s2 = rig.z.decel_mm_s2 * rig.z.counts_per_mm;
  t.z_latency_s = rig.timing.command_latency_s;
  t.z_pause_s = rig.z.pause_s;
  return t;
}

double true_z_move_s(const RigConfig& rig, double distance_mm, std::int64_t setting) {
  const StageModel z(AxisId::kZ, rig.z);
  return MoveProfile::duration_s(distance_mm, z.speed_counts_per_s(setting) / rig.z.counts_per_mm,
                                 rig.z.accel_mm_s2, rig.z.decel_mm_s2);
}

RunResult run_procedure(const Scene& scene, Controller& procedure, const RigConfig& rig,
                        SimParams sim, EventSink* events) {
  sim.render_cube = false;
  Session session(procedure, events);
  SimHarness harness(scene, rig, sim);
  return harness.run(session, nullptr);
}

}  // namespace lf::sim

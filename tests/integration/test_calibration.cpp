// The calibration procedures on the twin, through the same Session a scan uses, against the
// twin's true parameters: the default rig and rigs whose truth was changed; then scans that use
// the results: the pre-run's Z counts/mm on flat, sloped and curved targets, and lego's
// adjustments arriving in time without the thesis's 0.75.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "lf/core/laser_offset_calibration.h"
#include "lf/core/tilt_calibration.h"
#include "lf/core/x_counts_calibration.h"
#include "lf/core/z_velocity_calibration.h"
#include "lf/sim/calibration_truth.h"
#include "lf/sim/scan_run.h"
#include "lf/sim/scene.h"
#include "sim_run.h"

namespace lf {
namespace {

sim::Scene scene(const std::string& name) {
  return sim::load_scene(std::string(LF_SOURCE_DIR) + "/scenes/" + name);
}

/// The four calibrations run in the order `linefocus calibrate all` runs them.
struct Chain {
  sim::RigConfig rig;
  XCountsEstimate x;
  LaserOffsetEstimate offset;
  TiltEstimate tilt;
  ZVelocityEstimate z;
  CalibrationBelief belief;
};

template <typename Procedure>
void run_ok(const std::string& scene_file, Procedure& p, const sim::RigConfig& rig) {
  const sim::RunResult r = sim::run_procedure(scene(scene_file), p, rig, sim::SimParams{});
  ASSERT_EQ(r.final_state, ControllerState::kDone) << scene_file << ": " << r.end_reason;
}

Chain calibrate(const sim::RigConfig& rig) {
  Chain c;
  c.rig = rig;
  XCountsCalibration x({});
  run_ok("gauge_block.yaml", x, rig);
  c.x = *x.result();
  LaserOffsetCalibrationConfig oc;
  oc.x_counts_per_mm = c.x.counts_per_mm.value;
  LaserOffsetCalibration o(oc);
  run_ok("laser_offset_block.yaml", o, rig);
  c.offset = *o.result();
  TiltCalibrationConfig tc;
  tc.x_counts_per_mm = c.x.counts_per_mm.value;
  tc.laser_delay_s = c.offset.residual_delay_s.value;
  TiltCalibration t(tc);
  run_ok("gauge_block.yaml", t, rig);
  c.tilt = *t.result();
  ZVelocityCalibration z({});
  run_ok("flat.yaml", z, rig);
  c.z = *z.result();

  CalibrationBelief& b = c.belief;
  b.x_counts_per_mm = c.x.counts_per_mm.value;
  b.laser_offset_mm = c.offset.offset_mm.value;
  b.laser_delay_s = c.offset.residual_delay_s.value;
  b.laser_tilt_deg = c.tilt.tilt_deg.value;
  b.z_counts_per_mm = c.tilt.z_counts_per_mm.value;
  for (std::size_t i = 0; i < c.z.speeds.size(); ++i) {
    b.z_speed_counts_per_s[i] = c.z.speeds[i].counts_per_s.value;
  }
  b.z_accel_counts_per_s2 = c.z.accel_counts_per_s2.value;
  b.z_decel_counts_per_s2 = c.z.decel_counts_per_s2.value;
  b.z_latency_s = c.z.latency_s.value;
  b.z_pause_s = c.z.pause_s.value;
  return c;
}

const Chain& default_chain() {
  static const Chain c = calibrate({});
  return c;
}

sim::RigConfig rig_with(double x_counts_per_mm, double offset_mm, double tilt_deg) {
  sim::RigConfig rig;
  rig.x.counts_per_mm = x_counts_per_mm;
  rig.laser.offset_mm = offset_mm;
  rig.laser.tilt_deg = tilt_deg;
  return rig;
}

TEST(CalibrationOnTwin, DefaultRig) {
  const Chain& c = default_chain();
  const sim::CalibrationTruth truth = sim::calibration_truth(c.rig);
  EXPECT_NEAR(c.x.counts_per_mm.value, truth.x_counts_per_mm, 0.005 * truth.x_counts_per_mm);
  EXPECT_NEAR(c.offset.offset_mm.value, truth.laser_offset_mm, 0.1);
  EXPECT_NEAR(c.offset.residual_delay_s.value, truth.laser_delay_s, 0.005);
  EXPECT_NEAR(c.tilt.tilt_deg.value, truth.laser_tilt_deg, 0.3);
  EXPECT_NEAR(c.tilt.z_counts_per_mm.value, truth.z_counts_per_mm, 0.01 * truth.z_counts_per_mm);
  EXPECT_GT(c.x.counts_per_mm.uncertainty, 0.0);
  EXPECT_GT(c.offset.offset_mm.uncertainty, 0.0);
  EXPECT_GT(c.tilt.tilt_deg.uncertainty, 0.0);
  // The stated uncertainties hold: the wood gauge block reflects more than the table, which put
  // the end in the beam's shadow half-way up its step 0.16 mm off (X counts/mm 0.3 %, some five
  // times its uncertainty then), and the laser offset, measured with it, inherited that.
  EXPECT_NEAR(c.x.counts_per_mm.value, truth.x_counts_per_mm, 3 * c.x.counts_per_mm.uncertainty);
  EXPECT_NEAR(c.offset.offset_mm.value, truth.laser_offset_mm, 3 * c.offset.offset_mm.uncertainty);
}

TEST(CalibrationOnTwin, ZModelPredictsMoveDurationsWithinThreePercent) {
  const Chain& c = default_chain();
  const double counts_per_mm = c.rig.z.counts_per_mm;
  for (std::int64_t setting = 100; setting <= 1000; setting += 50) {
    for (double mm : {0.5, 1.0, 2.0, 5.0, 10.0, 20.0}) {
      const double truth = sim::true_z_move_s(c.rig, mm, setting);
      EXPECT_NEAR(c.z.model.profile_s(mm * counts_per_mm, setting), truth, 0.03 * truth)
          << mm << " mm at setting " << setting;
    }
  }
  const sim::CalibrationTruth truth = sim::calibration_truth(c.rig);
  EXPECT_NEAR(c.z.latency_s.value, truth.z_latency_s, 0.002);
  EXPECT_NEAR(c.z.pause_s.value, truth.z_pause_s, 0.005);
}

TEST(CalibrationOnTwin, EstimatesFollowAChangedTruth) {
  {
    const Chain c = calibrate(rig_with(700.0, 13.65, 15.0));
    EXPECT_NEAR(c.x.counts_per_mm.value, 700.0, 0.005 * 700.0);
    EXPECT_NEAR(c.offset.offset_mm.value, 13.65, 0.1);
  }
  {
    const Chain c = calibrate(rig_with(631.0, 18.0, 15.0));
    EXPECT_NEAR(c.offset.offset_mm.value, 18.0, 0.1);
  }
  {
    // At 10 deg the receiver cannot see the block's far wall: the X end is found the coarser way.
    const Chain c = calibrate(rig_with(631.0, 13.65, 10.0));
    EXPECT_NEAR(c.tilt.tilt_deg.value, 10.0, 0.3);
    EXPECT_TRUE(c.x.lit_wall_hidden);
    EXPECT_NEAR(c.x.counts_per_mm.value, 631.0, 0.005 * 631.0);
    EXPECT_NEAR(c.offset.offset_mm.value, 13.65, 0.1);
  }
}

double prerun_z(const std::string& scene_file, const ControllerConfig& controller,
                const sim::RigConfig& rig) {
  const sim::ScanRun run =
      sim::run_scan(scene(scene_file), controller, rig, sim::SimParams{}, false);
  return run.result.prerun ? run.result.prerun->z_counts_per_laser_mm : 0.0;
}

void expect_tilt_corrected_prerun(const Chain& c) {
  ControllerConfig calibrated;
  calibrated.calibration = c.belief;
  const double truth = sim::calibration_truth(c.rig).z_counts_per_laser_mm_flat;
  const double flat = prerun_z("flat.yaml", calibrated, c.rig);
  EXPECT_NEAR(flat, truth, 0.005 * truth);
  for (const char* sloped : {"arm.yaml", "stone.yaml"}) {
    EXPECT_NEAR(prerun_z(sloped, calibrated, c.rig), flat, 0.02 * flat) << sloped;
    // Without the tilt the slope biases it (the thesis: +11.2 % and +7.2 %).
    ControllerConfig untilted = calibrated;
    untilted.calibration.laser_tilt_deg = 0.0;
    EXPECT_GT(prerun_z(sloped, untilted, c.rig), 1.04 * flat) << sloped;
  }
}

TEST(CalibratedPrerun, ZCountsPerMmOnFlatArmAndStone) {
  expect_tilt_corrected_prerun(default_chain());
}

TEST(CalibratedPrerun, ZCountsPerMmFollowATenDegreeTilt) {
  expect_tilt_corrected_prerun(calibrate(rig_with(631.0, 13.65, 10.0)));
}

/// What a scan's pre-run made of its Z counts/mm: the warning that it was not believable, if
/// given, and the value the scan used.
struct PrerunCheck {
  const Diagnostic* warning = nullptr;
  double used = 0.0;
};

PrerunCheck prerun_check(const sim::ScanRun& run) {
  PrerunCheck c;
  for (const auto& d : run.result.diagnostics) {
    if (d.name == "warning" && d.value("z_steps_per_mm_measured")) c.warning = &d;
  }
  if (run.result.prerun) c.used = run.result.prerun->z_counts_per_laser_mm;
  return c;
}

TEST(CalibratedPrerun, ASpotOnAStepWhileZMovesIsNotBelievedTheCalibrationIsUsed) {
  // Lego with a 14 mm first step where the stock one is: the tilted beam meets its top 3.5 mm
  // before the edge, and while Z moves in the pre-run the spot runs onto it: the readings change
  // 13.7 mm for 5.1 mm of Z. The pre-run warns and uses the calibrated counts/mm, and the scan is
  // in focus as often as with the structure 6 mm further on, where the spot stays on the table.
  const Chain& c = default_chain();
  ControllerConfig controller;
  controller.calibration = c.belief;
  controller.policy = FocusPolicy::kPlanned;
  const auto near =
      sim::run_scan(test::lego_with_steps(14.0, 23.0), controller, c.rig, sim::SimParams{}, false);
  const auto [warning, used] = prerun_check(near);
  ASSERT_NE(warning, nullptr);
  EXPECT_LT(*warning->value("z_steps_per_mm_measured"), 0.5 * used);
  const double truth = sim::calibration_truth(c.rig).z_counts_per_laser_mm_flat;
  EXPECT_NEAR(used, truth, 0.01 * truth);
  const auto further = sim::run_scan(test::lego_with_steps(14.0, 23.0, 25.0), controller, c.rig,
                                     sim::SimParams{}, false);
  // The counts/mm used is checked against the truth above; the scans differ in where the steps
  // lie, which moves the plan's decisions against them: 4.2 points apart with the planner's 1 s
  // tail past the map (under 3 with the 4 s one). A wrong counts/mm (half the truth, as measured)
  // would misplace every target by a factor of two and lose far more.
  EXPECT_NEAR(near.metrics.in_dof_track, further.metrics.in_dof_track, 0.05);
  // Where the spot stays on flat ground the pre-run's own value stands.
  const Diagnostic* flat_warning = prerun_check(further).warning;
  EXPECT_EQ(flat_warning, nullptr) << (flat_warning ? flat_warning->text : "");
  // Without a calibrated Z counts/mm the thesis's 1555 only checks: a warning, the measured value
  // kept (another rig's value would be a guess).
  controller.calibration.z_counts_per_mm = 0.0;
  const auto unchecked =
      sim::run_scan(test::lego_with_steps(14.0, 23.0), controller, c.rig, sim::SimParams{}, false);
  const auto [warned, kept] = prerun_check(unchecked);
  ASSERT_NE(warned, nullptr);
  EXPECT_DOUBLE_EQ(kept, *warned->value("z_steps_per_mm_measured"));
  EXPECT_NE(warned->text.find("calibrate tilt"), std::string::npos) << warned->text;
}

/// Adjustments that arrive more than a camera line after the camera reaches the aim point,
/// among those the stage could make in time at its fastest setting.
struct Arrivals {
  int feasible = 0, late = 0;
};

Arrivals arrivals(const sim::ScanRun& run, const ControllerConfig& controller,
                  const sim::RigConfig& rig) {
  const double x_counts_per_s = run.result.prerun ? run.result.prerun->x_counts_per_s : 0.0;
  const double period_s =
      controller.refocus_period_mm * controller.calibration.x_counts_per_mm / x_counts_per_s;
  Arrivals a;
  for (const auto& d : run.result.diagnostics) {
    if (d.name != "refocus") continue;
    const double t_s = *d.value("t_s");
    const double target_mm =
        -(*d.value("target_counts") - static_cast<double>(rig.z.start_counts)) /
        rig.z.counts_per_mm;
    const sim::LineRecord* at_command = nullptr;
    for (const auto& line : run.lines) {
      if (line.t_s >= t_s) {
        at_command = &line;
        break;
      }
    }
    if (!at_command) continue;
    const double move_mm = std::abs(target_mm - at_command->z_stage_mm);
    const double fastest_s = rig.timing.command_latency_s + sim::true_z_move_s(rig, move_mm, 1000);
    if (fastest_s > period_s) continue;  // beyond the stage: no speed arrives in time
    ++a.feasible;
    double arrived_s = INFINITY;
    for (const auto& line : run.lines) {
      if (line.t_s >= t_s && std::abs(line.z_stage_mm - target_mm) < 0.002) {
        arrived_s = line.t_s;
        break;
      }
    }
    if (arrived_s > t_s + period_s + rig.camera.frame_period_s) ++a.late;
  }
  return a;
}

TEST(CalibratedScan, LegoAdjustmentsArriveInTimeWithoutTheFudgeFactor) {
  const Chain& c = default_chain();
  ControllerConfig thesis, calibrated;
  calibrated.calibration = c.belief;
  const sim::Scene lego = scene("lego.yaml");
  const sim::ScanRun before = sim::run_scan(lego, thesis, c.rig, sim::SimParams{});
  const sim::ScanRun after = sim::run_scan(lego, calibrated, c.rig, sim::SimParams{});
  const Arrivals b = arrivals(before, thesis, c.rig), a = arrivals(after, calibrated, c.rig);
  // The thesis's law leaves the ramps out: its moves arrive late.
  EXPECT_GE(b.late, 1) << b.feasible << " feasible";
  EXPECT_GE(a.feasible, 2);
  EXPECT_EQ(a.late, 0) << a.feasible << " feasible";
  EXPECT_EQ(after.result.final_state, ControllerState::kDone);
}

}  // namespace
}  // namespace lf

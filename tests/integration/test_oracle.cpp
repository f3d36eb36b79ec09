// The oracle through the whole twin (pre-run, harness, stage model, latency) on scenes whose best
// focus is known by hand, and its place above the controllers on a thesis scene.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <string>
#include <variant>

#include "lf/core/move_profile.h"
#include "lf/core/scan_controller.h"
#include "lf/runtime/session.h"
#include "lf/sim/line_quality_probe.h"
#include "lf/sim/oracle_driver.h"
#include "lf/sim/run_metrics.h"
#include "lf/sim/scene.h"
#include "lf/sim/sim_harness.h"
#include "sim_run.h"

namespace lf {
namespace {

struct OracleRun {
  sim::RunResult result;
  sim::RunMetrics metrics;
  std::int64_t replayed_out_of_dof = 0;
  std::int64_t out_of_dof = 0;
  double first_out_mm = -1.0, last_out_mm = -1.0;  ///< scan positions of the out-of-DOF lines
  ZPlan plan;
};

OracleRun run_oracle(const sim::Scene& scene, const sim::OracleOptions& options = {},
                     std::int64_t scan_speed_setting = 150, double ripple_phase_deg = 0.0) {
  ControllerConfig controller;
  controller.policy = FocusPolicy::kOracleDriven;  // the oracle decides Z, the controller the rest
  controller.scan_length_mm = scene.scan_length_mm;
  controller.scan_speed_setting = scan_speed_setting;
  sim::RigConfig rig;
  rig.vibration.ripple_phase_deg = ripple_phase_deg;
  sim::SimParams params;
  params.render_cube = false;
  ScanController c(controller);
  Session session(c, nullptr);
  struct Sink final : sim::LineSink {
    sim::MetricsAccumulator acc;
    std::int64_t out = 0;
    double first_mm = -1.0, last_mm = -1.0;
    void on_line(const sim::LineRecord& r, std::span<const std::uint16_t>) override {
      acc.add(r);
      if (r.in_dof) return;
      ++out;
      if (first_mm < 0) first_mm = r.x_mm;
      last_mm = r.x_mm;
    }
  } sink;
  sim::LineQualityProbe probe(scene, rig.camera, false, params.seed, &sink);
  sim::OracleDriver oracle(scene, rig, params, controller.scan_length_mm, options);
  sim::SimHarness harness(scene, rig, params);
  harness.set_z_driver(&oracle);
  OracleRun run;
  run.result = harness.run(session, &probe);
  run.metrics = sink.acc.result(run.result.diagnostics, run.result.max_z_speed_mm_s);
  run.replayed_out_of_dof = oracle.replayed().out_of_dof_lines;
  run.out_of_dof = sink.out;
  run.first_out_mm = sink.first_mm;
  run.last_out_mm = sink.last_mm;
  run.plan = oracle.plan();
  return run;
}

sim::Scene scene_from(const std::string& height_yaml, double length_mm) {
  const std::string yaml =
      "description: test\nscan: {start_x_mm: 0, length_mm: " + std::to_string(length_mm) +
      ", track_y_mm: 0}\ngrid: {mm_per_px: 0.1, x_range_mm: [-25, " +
      std::to_string(length_mm + 25) + "], y_range_mm: [-45, 45]}\nheight: " + height_yaml +
      "\nmaterials: [table]\nsurface: {base: table, texture: {amplitude: 0.05, correlation_mm: "
      "1.0, seed: 1}}\n";
  return sim::load_scene_from_string(yaml, "test.yaml");
}

// Speeds from the stage parameters: counts/s = gain * setting + offset, over counts per mm.
double speed_mm_s(const sim::StageParams& p, double setting) {
  return (p.speed_gain_counts_per_s * setting + p.speed_offset_counts_per_s) / p.counts_per_mm;
}
const double kScanMmS = speed_mm_s(sim::RigConfig::default_x_stage(), 150);  // normal speed

/// A Z driver that, once the camera starts, sends Z to a target it is given.
class FixedTargetDriver final : public sim::ZDriver {
 public:
  explicit FixedTargetDriver(std::int64_t target_counts) : target_(target_counts) {}
  void start(double, const sim::StageModel&, const sim::StageModel&, double) override {}
  void step(double, Output& out) override {
    if (sent_) return;
    sent_ = true;
    out.commands.push_back(move_absolute(AxisId::kZ, target_));
  }

 private:
  std::int64_t target_;
  bool sent_ = false;
};

struct DrivenRun {
  sim::RunResult result;
  std::int64_t z_clamps = 0;
  std::int64_t ignored = 0;                   ///< warnings that a Z request was ignored
  std::optional<std::int64_t> last_z_target;  ///< of the controller's own commands
};

DrivenRun run_driven(FocusPolicy policy, std::int64_t target_counts) {
  const sim::Scene scene =
      sim::load_scene(std::string(LF_SOURCE_DIR) + "/scenes/tilted_wood.yaml");
  ControllerConfig controller;
  controller.policy = policy;
  controller.scan_length_mm = 5.0;
  sim::RigConfig rig;
  sim::SimParams params;
  params.render_cube = false;
  ScanController c(controller);
  struct Recorder final : EventSink {
    DrivenRun* run;
    void record(const Input& in, const Output& out) override {
      if (!std::holds_alternative<ZRequest>(in)) return;
      for (const Command& cmd : out.commands) {
        const auto& a = std::get<AxisCommand>(cmd);
        if (a.kind == AxisCommand::Kind::kMoveAbsolute) run->last_z_target = a.value;
      }
    }
  };
  DrivenRun run;
  Recorder recorder;
  recorder.run = &run;
  Session session(c, &recorder);
  FixedTargetDriver driver(target_counts);
  sim::SimHarness harness(scene, rig, params);
  harness.set_z_driver(&driver);
  run.result = harness.run(session, nullptr);
  for (const Diagnostic& d : run.result.diagnostics) {
    if (d.z_clamp()) ++run.z_clamps;
    if (d.warning() && d.text.starts_with("Z request ignored")) ++run.ignored;
  }
  return run;
}

TEST(Oracle, AZDriverIsHeldToTheControllersZRangeAndLogged) {
  // The driver's request goes through the controller, which keeps every Z target inside its
  // travel: one count past the top is sent as the top, with a z_clamped record.
  const ControllerConfig defaults;
  const DrivenRun inside = run_driven(FocusPolicy::kOracleDriven, defaults.z_high_counts);
  ASSERT_EQ(inside.result.final_state, ControllerState::kDone) << inside.result.end_reason;
  EXPECT_EQ(inside.z_clamps, 0);
  EXPECT_EQ(inside.last_z_target, defaults.z_high_counts);
  const DrivenRun outside = run_driven(FocusPolicy::kOracleDriven, defaults.z_high_counts + 1);
  ASSERT_EQ(outside.result.final_state, ControllerState::kDone) << outside.result.end_reason;
  EXPECT_EQ(outside.z_clamps, 1);
  EXPECT_EQ(outside.last_z_target, defaults.z_high_counts);
}

TEST(Oracle, AControllerThatRefocusesItselfIgnoresZRequests) {
  const ControllerConfig defaults;
  for (const FocusPolicy policy : {FocusPolicy::kNone, FocusPolicy::kThesis}) {
    const DrivenRun run = run_driven(policy, defaults.z_high_counts - 1000);
    ASSERT_EQ(run.result.final_state, ControllerState::kDone) << run.result.end_reason;
    EXPECT_EQ(run.ignored, 1) << to_string(policy);
    EXPECT_FALSE(run.last_z_target.has_value()) << to_string(policy);
  }
}

TEST(Oracle, FollowsARampWithinTheZSpeedLimitEverywhere) {
  // 10 mm rise per 21 mm of scan at ~2.1 mm/s: Z must move ~1.0 mm/s, well inside the 0.4..5.8
  // mm/s of settings 50..1000. The only errors are the lag while Z speeds up from rest, at most
  // v^2 / 2a (0.05 mm at 10 mm/s^2), and the planner's 0.05 mm height grid.
  const auto scene = scene_from(
      "{generator: plane, start_x_mm: 0, height_at_start_mm: 20, rise_mm: 10, run_mm: 21}", 40);
  const OracleRun run = run_oracle(scene);
  ASSERT_EQ(run.result.final_state, ControllerState::kDone) << run.result.end_reason;
  EXPECT_EQ(run.metrics.in_dof_track, 1.0);
  EXPECT_LT(run.metrics.max_defocus_mm, 0.15);
  EXPECT_LT(run.metrics.rms_defocus_mm, 0.1);
}

TEST(Oracle, CrossesAStepAtFullSpeedCentredOnIt) {
  // A 9 mm block from x = 20: the focal plane must cross the 4 mm between the two DOF bands, at
  // best at the stage's top speed V (setting 1000, ~5.8 mm/s): (9 - 2 * 2.5) / V of scan time,
  // kScanMmS * 4 / V ~ 1.4 mm of scan, centred on the edge for the least RMS.
  const auto scene = scene_from(
      "{generator: block, start_x_mm: 20, length_mm: 40, width_mm: 60, height_mm: 9}", 45);
  const OracleRun run = run_oracle(scene);
  ASSERT_EQ(run.result.final_state, ControllerState::kDone) << run.result.end_reason;
  const double v_mm_s = speed_mm_s(sim::RigConfig::default_z_stage(), 1000);
  const double stretch_mm = kScanMmS * (9.0 - 5.0) / v_mm_s;
  const double pitch_mm = kScanMmS * 0.030;
  // The line on the edge itself sees a height between the two levels and may be in focus, so the
  // stretch is measured from its first to its last out-of-focus line.
  std::printf("step: out of focus from %.3f to %.3f mm (%lld lines), expected %.3f mm\n",
              run.first_out_mm, run.last_out_mm, static_cast<long long>(run.out_of_dof),
              stretch_mm);
  EXPECT_NEAR(run.last_out_mm - run.first_out_mm + pitch_mm, stretch_mm, 0.2);
  // Centred to within a knot period (0.1 s) and a line of scan.
  EXPECT_NEAR(0.5 * (run.first_out_mm + run.last_out_mm), 20.0, kScanMmS * 0.13);
  EXPECT_NEAR(static_cast<double>(run.out_of_dof), stretch_mm / pitch_mm, 4.0);
  // Its own replay of the commands through a copy of the Z stage agrees with the run.
  EXPECT_NEAR(static_cast<double>(run.replayed_out_of_dof), static_cast<double>(run.out_of_dof),
              2.0);
}

TEST(Oracle, NoVibrationArtifactsKeepsTheCameraStill) {
  // Lego at normal speed: crossing the steps at full speed (setting ~1000, full-step mode) shakes
  // the camera. Tilted wood: no full-step move at all, but some fifty small ones, a few tenths of
  // a second apart, ring the lightly damped mode up (only moves further apart keep it still).
  // With the constraint the harness's own vibration model (not the oracle's replay) sees no line
  // off by more than half a pixel.
  for (const char* name : {"lego.yaml", "tilted_wood.yaml"}) {
    SCOPED_TRACE(name);
    const auto scene = sim::load_scene(std::string(LF_SOURCE_DIR) + "/scenes/" + name);
    const OracleRun fast = run_oracle(scene);
    sim::OracleOptions quiet;
    quiet.no_vibration_artifacts = true;
    const OracleRun still = run_oracle(scene, quiet);
    ASSERT_EQ(still.result.final_state, ControllerState::kDone) << still.result.end_reason;
    EXPECT_GT(fast.metrics.artifact_lines, 0);
    EXPECT_EQ(still.metrics.artifact_lines, 0);
    EXPECT_LE(still.metrics.max_jitter_px, 0.5);
    // Slower or fewer moves cost focus: never better than without the constraint.
    EXPECT_LE(still.metrics.in_dof_track, fast.metrics.in_dof_track);
    EXPECT_GE(still.metrics.rms_defocus_mm, fast.metrics.rms_defocus_mm);
  }
}

TEST(Oracle, NoVibrationArtifactsCostsNothingWhereTheCameraStaysStillAnyway) {
  // A 6 mm block at normal speed: the best plan crosses its edge with one 6 mm move at a
  // full-step setting, which from rest keeps the camera below the visible threshold at every
  // ripple phase, so the constraint must change nothing (a rule applied before looking, such as
  // the thesis's 5 mm limit on full-step moves, would make it a slower microstep move).
  const auto scene = scene_from(
      "{generator: block, start_x_mm: 20, length_mm: 40, width_mm: 60, height_mm: 6}", 45);
  const OracleRun free = run_oracle(scene);
  ASSERT_EQ(free.metrics.artifact_lines, 0);
  bool long_full_step = false;
  double z = 0.0;  // the scan starts in focus on the table
  for (const auto& m : free.plan.moves) {
    long_full_step = long_full_step || (m.setting > 600 && std::abs(m.target_mm - z) > 5.0);
    z = m.target_mm;
  }
  ASSERT_TRUE(long_full_step) << "the case needs a full-step move the thesis's rule forbids";
  sim::OracleOptions quiet;
  quiet.no_vibration_artifacts = true;
  const OracleRun still = run_oracle(scene, quiet);
  EXPECT_EQ(still.metrics.in_dof_track, free.metrics.in_dof_track);
  EXPECT_EQ(still.metrics.rms_defocus_mm, free.metrics.rms_defocus_mm);
}

TEST(Oracle, NoVibrationArtifactsHoldsAtEveryRipplePhase) {
  // The step ripple's phase against the rocking is the twin's choice, not the rig's: the arm at
  // high speed, whose best plan crosses the bump with a 6.7 mm full-step move, keeps the camera
  // still at the twin's default phase and shakes it at 90 degrees. A plan checked at one phase
  // only would pass there; the oracle under the limit keeps the camera still at both.
  const auto scene = sim::load_scene(std::string(LF_SOURCE_DIR) + "/scenes/arm.yaml");
  EXPECT_EQ(run_oracle(scene, {}, 450, 0.0).metrics.artifact_lines, 0);
  EXPECT_GT(run_oracle(scene, {}, 450, 90.0).metrics.artifact_lines, 0);
  sim::OracleOptions quiet;
  quiet.no_vibration_artifacts = true;
  const OracleRun still = run_oracle(scene, quiet, 450, 90.0);
  EXPECT_EQ(still.metrics.artifact_lines, 0);
  EXPECT_EQ(still.metrics.in_dof_track, 1.0);
}

TEST(LookaheadOracle, SeeingTheWholeScanCrossesAStepAsTheOracleDoes) {
  // The 9 mm block of CrossesAStepAtFullSpeedCentredOnIt, in view from the start (a lookahead
  // longer than the scan): the focal plane crosses the 4 mm between the two DOF bands at the top
  // speed V, out of focus over kScanMmS * 4 / V of scan, as the whole-scan oracle is.
  const auto scene = scene_from(
      "{generator: block, start_x_mm: 20, length_mm: 40, width_mm: 60, height_mm: 9}", 45);
  const OracleRun full = run_oracle(scene);
  const OracleRun seeing = run_oracle(scene, sim::lookahead_oracle_options(100.0, 0.0));
  ASSERT_EQ(seeing.result.final_state, ControllerState::kDone) << seeing.result.end_reason;
  const double v_mm_s = speed_mm_s(sim::RigConfig::default_z_stage(), 1000);
  const double pitch_mm = kScanMmS * 0.030;
  EXPECT_NEAR(seeing.last_out_mm - seeing.first_out_mm + pitch_mm, kScanMmS * 4.0 / v_mm_s, 0.2);
  EXPECT_NEAR(static_cast<double>(seeing.out_of_dof), static_cast<double>(full.out_of_dof), 3.0);
  // Centred on the edge to within its knot period (0.2 s) and a line.
  EXPECT_NEAR(0.5 * (seeing.first_out_mm + seeing.last_out_mm), 20.0, kScanMmS * 0.23);
}

TEST(LookaheadOracle, CannotLeaveForAStepBeforeItComesIntoView) {
  // The same block seen only 1 mm ahead. Z can start up once the camera line is 1 mm before the
  // edge (at the first knot after, 0.2 s apart) and the command latency later; the top is in the
  // depth of field once the focal plane has risen 9 - 2.5 mm, which from rest at the top speed
  // takes T (the closed-form move, tested against the stage model). So the top is out of focus
  // from the edge to between kScanMmS * (latency + T) - 1 mm and 0.2 s of scan after it, and
  // the table stays in focus: rising 2.5 mm takes longer than the 0.47 s to the edge.
  const auto scene = scene_from(
      "{generator: block, start_x_mm: 20, length_mm: 40, width_mm: 60, height_mm: 9}", 45);
  const double lookahead_mm = 1.0;
  const OracleRun run = run_oracle(scene, sim::lookahead_oracle_options(lookahead_mm, 0.0));
  ASSERT_EQ(run.result.final_state, ControllerState::kDone) << run.result.end_reason;
  const sim::StageParams z = sim::RigConfig::default_z_stage();
  const MoveProfile fastest(100.0, speed_mm_s(z, 1000), z.accel_mm_s2, z.decel_mm_s2);
  double rise_s = 0.0;
  while (fastest.position_mm(rise_s) < 9.0 - 2.5) rise_s += 1e-4;
  const double latency_s = sim::RigConfig{}.timing.command_latency_s;
  const double pitch_mm = kScanMmS * 0.030;
  const double earliest_mm = 20.0 - lookahead_mm + kScanMmS * (latency_s + rise_s);
  std::printf("1 mm ahead: out of focus from %.3f to %.3f mm, top in focus from %.3f mm at best\n",
              run.first_out_mm, run.last_out_mm, earliest_mm);
  EXPECT_GE(run.first_out_mm, 20.0 - pitch_mm);
  EXPECT_GE(run.last_out_mm, earliest_mm - 2.0 * pitch_mm);
  EXPECT_LE(run.last_out_mm, earliest_mm + kScanMmS * 0.2 + 2.0 * pitch_mm);
  // Worse than knowing the step from the start, by at least the difference of the two stretches:
  // what the short lead costs.
  const double full_stretch_mm = kScanMmS * 4.0 / speed_mm_s(z, 1000);
  EXPECT_GE(static_cast<double>(run.out_of_dof),
            static_cast<double>(run_oracle(scene).out_of_dof) +
                (earliest_mm - 20.0 - full_stretch_mm) / pitch_mm - 2.0);
}

TEST(LookaheadOracle, ItsTiltedBeamSeesALowerSideLater) {
  // The scan starts on a 9 mm block that ends at x = 20, seen 4 mm ahead at the focal plane's
  // height. Straight down, the floor past the edge is in view from the camera line at 16 mm, in
  // time for the crossing centred on the edge that the whole-scan oracle makes. Tilted 15 deg
  // back towards the camera, the beam meets the block's face until it clears the edge 9 mm
  // lower, from 20 - 4 + 9 tan(15 deg) = 18.41 mm on: then Z starts down (within a knot and the
  // latency) and the floor is in focus once the focal plane has dropped 9 - 2.5 mm, which takes
  // T from rest at the top speed, so at kScanMmS * T past 18.41 mm.
  const auto scene = scene_from(
      "{generator: block, start_x_mm: -25, length_mm: 45, width_mm: 60, height_mm: 9}", 45);
  const double lookahead_mm = 4.0;
  const OracleRun straight = run_oracle(scene, sim::lookahead_oracle_options(lookahead_mm, 0.0));
  const OracleRun tilted = run_oracle(scene, sim::lookahead_oracle_options(lookahead_mm, 15.0));
  const OracleRun full = run_oracle(scene);
  ASSERT_EQ(tilted.result.final_state, ControllerState::kDone) << tilted.result.end_reason;
  const sim::StageParams z = sim::RigConfig::default_z_stage();
  const MoveProfile fastest(100.0, speed_mm_s(z, 1000), z.accel_mm_s2, z.decel_mm_s2);
  double drop_s = 0.0;
  while (fastest.position_mm(drop_s) < 9.0 - 2.5) drop_s += 1e-4;
  const double pitch_mm = kScanMmS * 0.030;
  const double clear_mm = 20.0 - lookahead_mm + 9.0 * std::tan(15.0 * std::numbers::pi / 180.0);
  const double earliest_mm = clear_mm + kScanMmS * drop_s;
  std::printf(
      "drop seen 4 mm ahead: out to %.3f mm straight, %.3f mm tilted (at best %.3f mm), "
      "%.3f mm knowing all\n",
      straight.last_out_mm, tilted.last_out_mm, earliest_mm, full.last_out_mm);
  EXPECT_NEAR(straight.last_out_mm, full.last_out_mm, kScanMmS * 0.2 + pitch_mm);
  EXPECT_GE(tilted.last_out_mm, earliest_mm - 2.0 * pitch_mm);
  EXPECT_LE(tilted.last_out_mm, earliest_mm + kScanMmS * (0.2 + 0.005) + 2.0 * pitch_mm);
}

TEST(Oracle, IsAtLeastAsGoodAsTheThesisControllerOnLego) {
  const auto scene = sim::load_scene(std::string(LF_SOURCE_DIR) + "/scenes/lego.yaml");
  const OracleRun oracle = run_oracle(scene);
  const auto thesis = test::simulate("lego.yaml", FocusPolicy::kThesis);
  ASSERT_EQ(oracle.result.final_state, ControllerState::kDone) << oracle.result.end_reason;
  EXPECT_GE(oracle.metrics.in_dof_track, thesis.metrics.in_dof_track);
  EXPECT_LT(oracle.metrics.rms_defocus_mm, thesis.metrics.rms_defocus_mm);
}

}  // namespace
}  // namespace lf

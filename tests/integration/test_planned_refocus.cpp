// The planned policies through the whole twin: against the thesis method on a slope, pausing at
// steps and where a slope too steep to follow ends, staying inside the Z travel with a warning
// ahead of time.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "lf/core/controller_config.h"
#include "sim_run.h"

namespace lf {
namespace {

TEST(PlannedRefocus, TracksTheArmSlopeWithLessDefocusThanTheThesisMethod) {
  // The thesis method's fixed-period sawtooth leaves 0.15-0.5 mm RMS on a smooth slope; a planned
  // trajectory follows it within the depth of field and with less RMS.
  const auto thesis = test::simulate("arm.yaml", FocusPolicy::kThesis);
  const auto planned = test::simulate("arm.yaml", FocusPolicy::kPlanned);
  EXPECT_DOUBLE_EQ(planned.metrics.in_dof_track, 1.0);
  EXPECT_LT(planned.metrics.rms_defocus_mm, 0.75 * thesis.metrics.rms_defocus_mm);
  EXPECT_EQ(planned.metrics.artifact_lines, 0);
}

TEST(PlannedRefocus, KeepsTheCameraStillAtAnyRipplePhase) {
  // Lego at normal speed. Without the vibration limit the plan crosses the steps with long
  // full-step moves, which shake the camera visibly whatever the step ripple's phase against the
  // rocking (the twin's is arbitrary); with the default limit (0.5 px) the forecast, which does
  // not know that phase, keeps the camera still at all of them.
  for (const double phase_deg : {0.0, 90.0, 180.0, 270.0}) {
    SCOPED_TRACE(phase_deg);
    sim::RigConfig rig;
    rig.vibration.ripple_phase_deg = phase_deg;
    ControllerConfig unlimited;
    unlimited.max_vibration_px = 1e12;
    EXPECT_GT(test::simulate("lego.yaml", FocusPolicy::kPlanned, false, 1, rig, unlimited)
                  .metrics.artifact_lines,
              0);
    EXPECT_EQ(
        test::simulate("lego.yaml", FocusPolicy::kPlanned, false, 1, rig).metrics.artifact_lines,
        0);
  }
}

TEST(PlannedRefocus, PauseAndAdjustStopsXAtTheLegoStepsAndMarksTheLines) {
  const auto planned = test::simulate("lego.yaml", FocusPolicy::kPlanned);
  sim::SimParams params;
  const sim::Scene scene = sim::load_scene(std::string(LF_SOURCE_DIR) + "/scenes/lego.yaml");
  ControllerConfig controller;
  controller.policy = FocusPolicy::kPauseAndAdjust;
  const auto paused = sim::run_scan(scene, controller, sim::RigConfig{}, params, true);
  int pauses = 0;
  double pause_s = 0.0;
  for (const auto& d : paused.result.diagnostics) {
    if (d.name != "pause") continue;
    ++pauses;
    pause_s += *d.value("duration_s");
    EXPECT_GT(*d.value("duration_s"), 0.0);
  }
  EXPECT_GE(pauses, 2);  // at least the step up to 18 mm and the drop
  EXPECT_NEAR(paused.metrics.pause_time_s, pause_s, 1e-9);
  // Every line over ground already scanned (X standing, backing up) is marked and left out of
  // the figures.
  std::int64_t marked = 0;
  for (const auto& l : paused.lines) marked += l.paused;
  EXPECT_GT(marked, 0);
  EXPECT_EQ(paused.metrics.paused_lines, marked);
  EXPECT_EQ(paused.metrics.lines + marked, static_cast<std::int64_t>(paused.lines.size()));
  EXPECT_GT(paused.metrics.in_dof_track, planned.metrics.in_dof_track);
  EXPECT_GT(paused.result.sim_time_s, planned.result.sim_time_s);  // the pauses cost time
}

TEST(PlannedRefocus, PauseAndAdjustPassesEachStopAtScanSpeedWithTheCubeInScanOrder) {
  // At high speed X needs v^2 / 2a = 6.3^2 / (2 * 50) = 0.4 mm to reach the scan speed: resuming
  // from the stop, the camera would crowd lines onto the edge (12 over the first 0.37 mm). Backed
  // up first, X passes the stop at speed, and the lines over ground already scanned are marked.
  const sim::Scene scene = sim::load_scene(std::string(LF_SOURCE_DIR) + "/scenes/lego.yaml");
  ControllerConfig controller;
  controller.policy = FocusPolicy::kPauseAndAdjust;
  sim::RigConfig rig;
  sim::apply_scan_speed(true, controller, rig);
  const auto run = sim::run_scan(scene, controller, rig, sim::SimParams{}, true);
  // The scan pitch: setting 450 at the stage's counts/s per setting, one line per frame period.
  const double pitch_mm =
      rig.x.speed_gain_counts_per_s * 450.0 / rig.x.counts_per_mm * rig.camera.frame_period_s;
  int pauses = 0;
  double furthest_mm = -1e9;
  bool after_pause = false;
  for (std::size_t i = 0; i + 1 < run.lines.size(); ++i) {
    const auto& l = run.lines[i];
    if (l.paused) {
      after_pause = true;
      continue;
    }
    EXPECT_GT(l.x_mm, furthest_mm) << "line " << i << " repeats ground already in the cube";
    furthest_mm = l.x_mm;
    if (!after_pause) continue;
    after_pause = false;
    ++pauses;
    // The first scan lines after the stop, one pitch apart.
    for (std::size_t k = i; k < i + 3 && k + 1 < run.lines.size(); ++k) {
      EXPECT_FALSE(run.lines[k + 1].paused);
      EXPECT_NEAR(run.lines[k + 1].x_mm - run.lines[k].x_mm, pitch_mm, 0.05 * pitch_mm)
          << "line " << k;
    }
  }
  EXPECT_GE(pauses, 2);
}

TEST(PlannedRefocus, PauseAndAdjustStopsAtAStepFarBeyondTheFirstLineThePlanLosesToIt) {
  // A 14 mm step at high speed: Z may cross it only with microsteps (the vibration limit), so
  // slowly that the plan would leave the table 6 mm before the step, not only just before it. The
  // stop still goes where the step is, and the camera keeps the lines on both sides of it.
  // The structure starts at 25 mm, not 19: flat table under the laser for the pre-run.
  const sim::Scene scene = test::lego_with_steps(14.0, 23.0, 25.0);
  sim::RigConfig rig;
  ControllerConfig controller = test::believing_the_twin(rig);
  controller.policy = FocusPolicy::kPauseAndAdjust;
  sim::apply_scan_speed(true, controller, rig);
  const auto run = sim::run_scan(scene, controller, rig, sim::SimParams{});
  std::vector<double> stops_mm;
  for (const auto& d : run.result.diagnostics) {
    if (d.name == "pause_start") stops_mm.push_back(*d.value("edge_mm"));
  }
  ASSERT_FALSE(stops_mm.empty());
  EXPECT_NEAR(stops_mm.front(), 25.0, 0.75);  // the step, not where the plan first lost a line
  EXPECT_GT(run.metrics.in_dof_track, 0.95);
}

TEST(PlannedRefocus, PauseAndAdjustStopsWhereASlopeTooSteepToFollowEnds) {
  // A 45 deg slope, 12 mm down over 12 mm, at high speed: the surface falls 6.2 mm/s, Z follows at
  // most 3.5 mm/s within the vibration limit. Without a pause the camera reaches the foot well
  // above the floor and loses the floor's first millimetres too. A 12 mm wide slope is no step
  // (a step's ramp is at most 6 mm wide): X stops where the slope ends, within half the depth of
  // field of the floor (2.5 mm / 2 above it: from x = 37 - 1.25 mm; the map between readings
  // 0.6 mm apart is a staircase, hence the margin below), and every line on the floor is in focus.
  const sim::Scene scene = sim::load_scene_from_string(
      "description: steep slope\n"
      "scan: {start_x_mm: 0, length_mm: 50, track_y_mm: 0}\n"
      "grid: {mm_per_px: 0.1, x_range_mm: [-25, 80], y_range_mm: [-45, 45]}\n"
      "height: {generator: profile, profile_mm: [[-25, 15], [25, 15], [37, 3], [80, 3]]}\n"
      "materials: [table]\n"
      "surface: {base: table, texture: {amplitude: 0.05, correlation_mm: 1.0, seed: 1}}\n",
      "steep slope");
  constexpr double kSlopeEndMm = 37.0;
  sim::RigConfig rig;
  ControllerConfig controller = test::believing_the_twin(rig);
  sim::apply_scan_speed(true, controller, rig);
  auto lost_on_floor = [&](const sim::ScanRun& run) {
    return std::count_if(run.lines.begin(), run.lines.end(), [&](const sim::LineRecord& l) {
      return !l.paused && l.x_mm > kSlopeEndMm && !l.in_dof;
    });
  };
  controller.policy = FocusPolicy::kPlanned;
  const auto planned = sim::run_scan(scene, controller, rig, sim::SimParams{});
  EXPECT_GT(lost_on_floor(planned), 20);  // what the pause is for
  controller.policy = FocusPolicy::kPauseAndAdjust;
  const auto paused = sim::run_scan(scene, controller, rig, sim::SimParams{});
  std::vector<double> stops_mm;
  for (const auto& d : paused.result.diagnostics) {
    if (d.name == "pause_start") stops_mm.push_back(*d.value("edge_mm"));
  }
  ASSERT_EQ(stops_mm.size(), 1u);
  EXPECT_GE(stops_mm.front(), kSlopeEndMm - 0.5 * controller.dof_mm - 0.65);
  EXPECT_LE(stops_mm.front(), kSlopeEndMm);
  EXPECT_EQ(lost_on_floor(paused), 0);
  EXPECT_GT(paused.metrics.in_dof_track, planned.metrics.in_dof_track);
  EXPECT_GT(paused.metrics.pause_time_s, 0.0);
  EXPECT_EQ(paused.metrics.artifact_lines, 0);
}

// A 50 mm scan over a profile of the table material (x, height pairs in mm).
sim::Scene profile_scene(const std::string& name, const std::string& profile_mm) {
  return sim::load_scene_from_string(
      "description: " + name +
          "\n"
          "scan: {start_x_mm: 0, length_mm: 50, track_y_mm: 0}\n"
          "grid: {mm_per_px: 0.1, x_range_mm: [-25, 80], y_range_mm: [-45, 45]}\n"
          "height: {generator: profile, profile_mm: " +
          profile_mm +
          "}\n"
          "materials: [table]\n"
          "surface: {base: table, texture: {amplitude: 0.05, correlation_mm: 1.0, seed: 1}}\n",
      name);
}

// `planned` at high speed, believing the twin's calibration.
ControllerConfig planned_at_high_speed(sim::RigConfig& rig) {
  ControllerConfig controller = test::believing_the_twin(rig);
  controller.policy = FocusPolicy::kPlanned;
  sim::apply_scan_speed(true, controller, rig);
  return controller;
}

std::int64_t retargets(const sim::ScanRun& run) {
  return std::count_if(run.result.diagnostics.begin(), run.result.diagnostics.end(),
                       [](const Diagnostic& d) { return d.name == "retarget"; });
}

TEST(PlannedRefocus, CutsAMoveShortForADropThatComesIntoViewDuringIt) {
  // At high speed the laser sees 2.2 s ahead. A gentle slope (1 mm down over 11 mm) is followed
  // with a slow move of about 1.5 s; a 2.8 mm drop comes into view at the map's end while it
  // runs. Run to its end, the move leaves too little time to meet the drop (lines lost at it);
  // cut short, nothing is lost: 2.8 mm is 0.5 s at the fastest setting, inside the lead.
  const sim::Scene scene =
      profile_scene("slope then drop",
                    "[[-25, 15], [25.592, 15], [36.527, 13.998], [36.577, 11.188], [80, 11.188]]");
  sim::RigConfig rig;
  ControllerConfig controller = planned_at_high_speed(rig);
  const auto run = sim::run_scan(scene, controller, rig, sim::SimParams{});
  EXPECT_GE(retargets(run), 1);
  EXPECT_DOUBLE_EQ(run.metrics.in_dof_track, 1.0);
  EXPECT_EQ(run.metrics.artifact_lines, 0);
  // A controller that does not know the stage's pause on a new command runs every move to its
  // end: the same scan then loses lines at the drop.
  controller.calibration.z_pause_s = 0.0;
  const auto to_the_end = sim::run_scan(scene, controller, rig, sim::SimParams{});
  EXPECT_LT(to_the_end.metrics.in_dof_track, 0.99);
}

TEST(PlannedRefocus, GivesUpAClimbOnceTheMapShowsTheSurfaceComingBackDown) {
  // A 15 mm plateau 10 mm long, at high speed (6.2 mm/s): the laser, 13.65 mm ahead, shows its
  // rise when the camera is at x = 6.4 mm and its fall 1.6 s later, while Z climbs at 3.5 mm/s
  // at most (the vibration limit). Run to 15 mm, a climb started at the rise is at the top about
  // when the camera leaves the plateau at x = 30 mm, and coming back to within the 2.5 mm DOF of
  // the table takes another (15 - 2.5) / 3.5 = 3.6 s, 22 mm of table. Stopped softly when the
  // plan is next made after the fall is mapped (0.5 s at most), Z has climbed for 2.1 s at most,
  // to 7.4 mm, and is back within the DOF of the table 1.4 s later, the camera near x = 29 mm:
  // every line from x = 36 mm on is in focus.
  const sim::Scene scene = profile_scene(
      "narrow plateau", "[[-25, 0], [20, 0], [20.05, 15], [30, 15], [30.05, 0], [80, 0]]");
  sim::RigConfig rig;
  const auto run = sim::run_scan(scene, planned_at_high_speed(rig), rig, sim::SimParams{});
  EXPECT_GE(retargets(run), 1);
  double highest_mm = 0.0;
  std::int64_t table_lines = 0, table_out = 0;
  for (const auto& line : run.lines) {
    highest_mm = std::max(highest_mm, line.z_focal_mm);
    if (line.x_mm >= 36.0) {
      ++table_lines;
      if (!line.in_dof) ++table_out;
    }
  }
  EXPECT_LT(highest_mm, 10.0);
  EXPECT_GT(table_lines, 100);
  EXPECT_EQ(table_out, 0);
  EXPECT_EQ(run.metrics.artifact_lines, 0);
}

TEST(PlannedRefocus, WarnsBeforeTheSurfaceLeavesTheZTravelAndNeverCommandsBeyondIt) {
  // 10 mm of travel above the start: lego's 18 mm top is out of reach of the 2.5 mm DOF.
  ControllerConfig controller;
  controller.z_low_counts = 1000000 - 10 * 1561;
  // The twin's beam tilt, as the tilt calibration finds it: readings are placed where the spot was.
  controller.calibration.laser_tilt_deg = 15.0;
  const auto run = test::simulate("lego.yaml", FocusPolicy::kPlanned, false, 1, {}, controller);
  const Diagnostic* warning = nullptr;
  for (const auto& d : run.result.diagnostics) {
    if (d.name == "warning" && d.value("beyond_mm")) {
      warning = &d;
      break;
    }
  }
  ASSERT_NE(warning, nullptr);
  const double at_mm = *warning->value("x_mm");
  // The top of the second step starts near x = 35 mm; the warning names a place there...
  EXPECT_NEAR(at_mm, 35.0, 2.0);
  // ... and comes while the camera line is still well before it (the laser maps 13.65 mm ahead).
  double camera_mm_then = 0.0;
  for (const auto& r : run.result.diagnostics) {
    if (r.name == "refocus" && *r.value("t_s") <= *warning->value("t_s")) {
      camera_mm_then = *r.value("x_mm");
    }
  }
  EXPECT_LT(camera_mm_then, at_mm - 5.0);
  for (const auto& d : run.result.diagnostics) {
    if (d.name == "refocus") {
      EXPECT_GE(*d.value("target_counts"), controller.z_low_counts);
    }
  }
}

}  // namespace
}  // namespace lf

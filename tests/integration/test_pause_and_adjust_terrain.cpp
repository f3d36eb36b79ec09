// pause-and-adjust on two members of the tuning terrain set (scenes/README.md, "Terrain sets":
// seeds 1-50, on which the planned policies' constants may be chosen), at high speed: the
// cases that showed what a pause must not do.
#include <gtest/gtest.h>

#include <string>

#include "lf/core/controller_config.h"
#include "sim_run.h"

namespace lf {
namespace {

// The tuning set's scene for a seed and kind, as scripts/terrain_set.sh writes it from the
// template.
sim::Scene tuning_terrain(int seed, const std::string& kind) {
  const std::string yaml =
      "description: tuning terrain\n"
      "scan: {start_x_mm: 0, length_mm: 85, track_y_mm: 0}\n"
      "grid: {mm_per_px: 0.1}\n"
      "height: {generator: terrain, kind: " +
      kind + ", seed: " + std::to_string(seed) +
      "}\n"
      "materials: [table, stone]\n"
      "surface:\n"
      "  base: table\n"
      "  texture: {amplitude: 0.05, correlation_mm: 1.0, seed: 1}\n"
      "  regions:\n"
      "    - {shape: rectangle, material: stone, where_height_above_mm: 0.2}\n";
  return sim::load_scene_from_string(yaml, "tuning terrain");
}

sim::ScanRun scan_at_high_speed(const sim::Scene& scene, FocusPolicy policy) {
  sim::RigConfig rig;
  ControllerConfig controller = test::believing_the_twin(rig);
  controller.policy = policy;
  sim::apply_scan_speed(true, controller, rig);
  return sim::run_scan(scene, controller, rig, sim::SimParams{});
}

TEST(PauseAndAdjustTerrain, ResumesOnlyOnceTheCameraHasStoppedRocking) {
  // Plateaus whose 9-10 mm adjustments in the pauses are full-step moves within the 5 mm rule's
  // scaled limit: resumed as soon as Z arrived, the camera still rocked, and lines after the
  // pause (not paused lines) were off by more than the visible 0.5 px.
  const auto run = scan_at_high_speed(tuning_terrain(8, "plateaus"), FocusPolicy::kPauseAndAdjust);
  ASSERT_GT(run.metrics.paused_lines, 0);
  EXPECT_EQ(run.metrics.artifact_lines, 0);
  EXPECT_LT(run.metrics.max_jitter_px, 0.5);
}

TEST(PauseAndAdjustTerrain, KeepsAtLeastWhatPlannedKeepsOnADomeWithASharpRim) {
  // The rim is met late by the tilted beam and placed 0.5 mm early: the map's height over the
  // stretch after it is mostly the table's. Stopping there must not cost what not stopping keeps.
  const sim::Scene dome = tuning_terrain(15, "dome");
  const auto paused = scan_at_high_speed(dome, FocusPolicy::kPauseAndAdjust);
  const auto planned = scan_at_high_speed(dome, FocusPolicy::kPlanned);
  ASSERT_GT(paused.metrics.paused_lines, 0);
  EXPECT_GE(paused.metrics.in_dof_track, planned.metrics.in_dof_track - 0.005);
  EXPECT_EQ(paused.metrics.artifact_lines, 0);
}

}  // namespace
}  // namespace lf

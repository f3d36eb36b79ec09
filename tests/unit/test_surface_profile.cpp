// Rebuilding the surface from a run's inputs, on a hand-made run: a 5 mm step seen by the tilted
// laser, whose readings are written from the geometry in surface_profile.h, forwards.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "lf/core/input_error.h"
#include "lf/core/surface_profile.h"

namespace lf {
namespace {

constexpr double kTiltDeg = 15.0;
constexpr double kStandoffMm = 170.0;
constexpr double kOffsetMm = 13.65;
constexpr double kXCountsPerMm = 631.0;
constexpr double kZCountsPerVerticalMm = 1600.0;  // so 1600 cos 15 = 1545.48 per laser mm
constexpr std::int64_t kX0 = 1000000, kZ0 = 1000000;

const double kCos = std::cos(kTiltDeg * std::numbers::pi / 180.0);
const double kTan = std::tan(kTiltDeg * std::numbers::pi / 180.0);

Time at(double s) { return time_from_seconds(s); }

// The table (0) up to x = 20 mm, a 5 mm step after it (scan coordinates).
double surface_mm(double x_mm) { return x_mm >= 20.0 ? 5.0 : 0.0; }

// The reading for the camera line at s_mm and Z at z_counts: the beam reaches height H at
// x = s + offset + (H - z_f) tan(tilt); it hits the step's top if that x is on the step.
double reading_mm(double s_mm, std::int64_t z_counts) {
  const double z_f = -static_cast<double>(z_counts - kZ0) / kZCountsPerVerticalMm;
  const double top = 5.0;
  const double h = surface_mm(s_mm + kOffsetMm + (top - z_f) * kTan) > 0 ? top : 0.0;
  return kStandoffMm - (h - z_f) / kCos;
}

struct HandRun {
  std::vector<Input> inputs;
  void tick(double t, std::int64_t x, std::int64_t z, bool x_moving, bool z_moving, double s_mm) {
    inputs.emplace_back(AxisState{AxisId::kX, x, x_moving, false, false, false, at(t)});
    inputs.emplace_back(AxisState{AxisId::kZ, z, z_moving, false, false, false, at(t)});
    inputs.emplace_back(
        DisplacementSample{reading_mm(s_mm, z), DistanceStatus::kValid, at(t), at(t)});
    inputs.emplace_back(TimerTick{at(t)});
  }
};

HandRun step_run() {
  HandRun run;
  run.tick(0.0, kX0, kZ0, false, false, 0.0);
  run.inputs.emplace_back(OperatorRequest{OperatorRequest::Kind::kStartScan, at(0.0)});
  double t = 0.0;
  // Pre-run: Z down 2000 counts over the table at the start, X still.
  for (int i = 1; i <= 20; ++i) {
    t = 0.1 * i;
    run.tick(t, kX0, kZ0 + 100 * i, false, true, 0.0);
  }
  // Scan at 2 mm/s; Z back at the start, then 1600 counts (1 mm) lower after s = 15 mm.
  for (int i = 1; i <= 250; ++i) {
    const double s_mm = 0.2 * i;
    const std::int64_t z = s_mm > 15.0 ? kZ0 + 1600 : kZ0;
    run.tick(t + 0.1 * i, kX0 - std::llround(s_mm * kXCountsPerMm), z, true, false, s_mm);
  }
  return run;
}

ProfileGeometry geometry() {
  ProfileGeometry g;
  g.tilt_deg = kTiltDeg;
  g.laser_offset_mm = kOffsetMm;
  g.standoff_mm = kStandoffMm;
  g.x_counts_per_mm = kXCountsPerMm;
  g.laser_window_s = 0.0;
  return g;
}

TEST(SurfaceProfile, RebuildsAStepFromReadingsAndPositions) {
  const RebuiltProfile p = rebuild_surface_profile(step_run().inputs, geometry());
  EXPECT_EQ(p.x_initial_counts, kX0);
  EXPECT_NEAR(std::abs(p.z_calibration.slope), kZCountsPerVerticalMm * kCos, 1e-6);
  ASSERT_EQ(p.samples.size(), 1u + 20u + 250u);
  int on_step = 0;
  for (const auto& s : p.samples) {
    // Heights are the true ones whatever Z did; each point sits where the beam met the surface.
    EXPECT_NEAR(s.height_mm, surface_mm(s.x_mm), 1e-6) << s.x_mm;
    on_step += s.height_mm > 2.5;
  }
  EXPECT_GT(on_step, 100);
}

TEST(SurfaceProfile, NeedsAStartAndAPreRun) {
  HandRun idle;
  idle.tick(0.0, kX0, kZ0, false, false, 0.0);
  EXPECT_THROW(rebuild_surface_profile(idle.inputs, geometry()), InputError);
  idle.inputs.emplace_back(OperatorRequest{OperatorRequest::Kind::kStartScan, at(0.0)});
  EXPECT_THROW(rebuild_surface_profile(idle.inputs, geometry()), InputError);
}

TEST(SurfaceProfile, BinsByMeanXAndMedianHeight) {
  const auto b = binned_profile({{0.25, 2.0}, {0.05, 1.0}, {0.15, 3.0}, {0.17, 9.0}}, 0.2);
  ASSERT_EQ(b.size(), 2u);
  EXPECT_NEAR(b[0].x_mm, (0.05 + 0.15 + 0.17) / 3, 1e-12);
  EXPECT_NEAR(b[0].height_mm, 3.0, 1e-12);  // median of 1, 3, 9
  EXPECT_NEAR(b[1].x_mm, 0.25, 1e-12);
  EXPECT_NEAR(b[1].height_mm, 2.0, 1e-12);
}

}  // namespace
}  // namespace lf

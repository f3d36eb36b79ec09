// The planned policy against the thesis method and the physical limit (the oracle, keeping
// vibration below the visible threshold) on random surfaces: slopes, bumps and steps within the
// stage's reach, generated from seeds. The controllers believe the twin's true parameters (what
// the calibrations find to within 0.5 %, tests/integration/test_calibration.cpp), so the
// comparison is of the policies, not of the calibrations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "lf/core/scan_controller.h"
#include "lf/runtime/session.h"
#include "lf/sim/line_quality_probe.h"
#include "lf/sim/oracle_driver.h"
#include "lf/sim/run_metrics.h"
#include "lf/sim/scan_run.h"
#include "lf/sim/sim_harness.h"
#include "sim_run.h"

namespace lf {
namespace {

constexpr int kSurfaces = 50;
constexpr double kScanMm = 50.0;
// The in-DOF fraction planned is measured against, as a share of the oracle's.
constexpr double kTargetRatio = 0.99;

// A profile along the scan: flat where the pre-run calibrates (the laser 13.65 mm ahead of the
// start), then random segments: slopes up to 17 deg (the arm's), bumps and dents up to 3 mm,
// steps of 2-9 mm up or down, flat stretches; heights kept on the table and below 30 mm.
std::string random_profile_yaml(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::pair<double, double>> pts{{-25.0, 15.0}, {18.0, 15.0}};
  double x = 18.0, h = 15.0;
  auto add = [&](double dx, double dh) {
    x += dx;
    h = std::clamp(h + dh, 0.0, 30.0);
    pts.emplace_back(x, h);
  };
  while (x < kScanMm + 25.0) {
    const double kind = u(rng);
    if (kind < 0.35) {  // slope
      const double len = 5.0 + 10.0 * u(rng);
      add(len, len * 0.3 * (2.0 * u(rng) - 1.0));
    } else if (kind < 0.6) {  // bump or dent
      const double w = 4.0 + 4.0 * u(rng), a = 3.0 * (2.0 * u(rng) - 1.0);
      add(w / 3, a * 0.6);
      add(w / 3, a * 0.4);
      add(w / 3, -a);
    } else if (kind < 0.85) {  // step
      const double step = (2.0 + 7.0 * u(rng)) * (u(rng) < 0.5 ? -1.0 : 1.0);
      add(0.05, step);
      add(4.0 + 8.0 * u(rng), 0.0);
    } else {  // flat
      add(3.0 + 7.0 * u(rng), 0.0);
    }
  }
  std::string yaml = "{generator: profile, profile_mm: [";
  char buf[64];
  for (std::size_t i = 0; i < pts.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%s[%.3f, %.3f]", i ? ", " : "", pts[i].first, pts[i].second);
    yaml += buf;
  }
  return yaml + "]}";
}

sim::Scene scene_of(std::uint64_t seed) {
  const std::string yaml =
      "description: random\nscan: {start_x_mm: 0, length_mm: " + std::to_string(kScanMm) +
      ", track_y_mm: 0}\ngrid: {mm_per_px: 0.1, x_range_mm: [-25, " + std::to_string(kScanMm + 30) +
      "], y_range_mm: [-45, 45]}\nheight: " + random_profile_yaml(seed) +
      "\nmaterials: [table]\nsurface: {base: table, texture: {amplitude: 0.05, correlation_mm: "
      "1.0, seed: 1}}\n";
  return sim::load_scene_from_string(yaml, "random.yaml");
}

sim::RunMetrics oracle_run(const sim::Scene& scene, ControllerConfig controller,
                           const sim::RigConfig& rig, const sim::SimParams& params,
                           sim::OracleOptions options = {}) {
  controller.policy = FocusPolicy::kNone;  // the oracle drives Z, the controller does the rest
  ScanController c(controller);
  Session session(c, nullptr);
  struct Sink final : sim::LineSink {
    sim::MetricsAccumulator acc;
    void on_line(const sim::LineRecord& r, std::span<const std::uint16_t>) override { acc.add(r); }
  } sink;
  sim::LineQualityProbe probe(scene, rig.camera, false, params.seed, &sink);
  options.no_vibration_artifacts = true;
  sim::OracleDriver oracle(scene, rig, params, controller.scan_length_mm, options);
  sim::SimHarness harness(scene, rig, params);
  harness.set_z_driver(&oracle);
  const sim::RunResult result = harness.run(session, &probe);
  return sink.acc.result(result.diagnostics, result.max_z_speed_mm_s);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

TEST(PlannedRandomSurfaces, NearTheOracleAndNotBelowTheThesisMethod) {
  std::vector<double> ratio, over_thesis, rms_excess;
  int jitter_where_oracle_has_none = 0, below_thesis = 0, below_thesis_still = 0;
  // Where planned falls short, how a controller would do that sensed perfectly, but only where
  // the laser's beam has met the surface (the lookahead oracle): short of the oracle too, what the
  // laser can show decides.
  int short_of_target = 0, lead_limited = 0;
  std::printf(
      "seed speed  in-DOF thesis planned oracle  ratio   RMS planned oracle  jitter t/p/o\n");
  for (int seed = 1; seed <= kSurfaces; ++seed) {
    const sim::Scene scene = scene_of(static_cast<std::uint64_t>(seed));
    const bool high = seed % 2 == 0;
    sim::RigConfig rig;
    ControllerConfig controller = test::believing_the_twin(rig);
    controller.scan_length_mm = kScanMm;
    sim::apply_scan_speed(high, controller, rig);
    sim::SimParams params;
    params.seed = static_cast<std::uint64_t>(seed);
    controller.policy = FocusPolicy::kThesis;
    const sim::RunMetrics thesis = sim::run_scan(scene, controller, rig, params).metrics;
    controller.policy = FocusPolicy::kPlanned;
    const sim::RunMetrics planned = sim::run_scan(scene, controller, rig, params).metrics;
    const sim::RunMetrics oracle = oracle_run(scene, controller, rig, params);
    ratio.push_back(planned.in_dof_track / oracle.in_dof_track);
    over_thesis.push_back(planned.in_dof_track - thesis.in_dof_track);
    rms_excess.push_back(planned.rms_defocus_mm - oracle.rms_defocus_mm);
    const bool below = planned.in_dof_track < thesis.in_dof_track;
    below_thesis += below;
    below_thesis_still += below && thesis.artifact_lines == 0;
    jitter_where_oracle_has_none += oracle.artifact_lines == 0 && planned.artifact_lines > 0;
    std::printf("%4d %-6s        %6.3f %7.3f %6.3f  %5.3f        %6.3f %6.3f  %lld/%lld/%lld\n",
                seed, high ? "high" : "normal", thesis.in_dof_track, planned.in_dof_track,
                oracle.in_dof_track, ratio.back(), planned.rms_defocus_mm, oracle.rms_defocus_mm,
                static_cast<long long>(thesis.artifact_lines),
                static_cast<long long>(planned.artifact_lines),
                static_cast<long long>(oracle.artifact_lines));
    if (ratio.back() < kTargetRatio) {
      ++short_of_target;
      const sim::RunMetrics seeing =
          oracle_run(scene, controller, rig, params,
                     sim::lookahead_oracle_options(rig.laser.offset_mm, rig.laser.tilt_deg));
      const double seeing_ratio = seeing.in_dof_track / oracle.in_dof_track;
      lead_limited += seeing_ratio < kTargetRatio;
      std::printf("     below %.2f: the oracle seeing what the beam meets gets %.3f (%.3f of it)\n",
                  kTargetRatio, seeing.in_dof_track, seeing_ratio);
    }
  }
  const double worst = *std::min_element(ratio.begin(), ratio.end());
  std::printf(
      "in-DOF planned / oracle: worst %.3f, median %.3f; planned below thesis on %d of %d"
      " (%d where the thesis method does not shake the camera);"
      " planned - thesis worst %+.3f; RMS planned - oracle median %+.3f mm, worst %+.3f mm;"
      " jitter where the oracle has none: %d; below %.2f on %d, of which %d where the"
      " lookahead oracle is too\n",
      worst, median(ratio), below_thesis, kSurfaces, below_thesis_still,
      *std::min_element(over_thesis.begin(), over_thesis.end()), median(rms_excess),
      *std::max_element(rms_excess.begin(), rms_excess.end()), jitter_where_oracle_has_none,
      kTargetRatio, short_of_target, lead_limited);
  RecordProperty("worst_ratio", std::to_string(worst));
  RecordProperty("median_ratio", std::to_string(median(ratio)));
  RecordProperty("short_of_target", short_of_target);
  RecordProperty("lead_limited", lead_limited);
  // A guard on what the policy achieves today, below the target it is measured against (0.99 for
  // the worst too): the median within 1 % of the physical limit, the worst within 5 %, and never
  // shaking the camera where the limit does not. The worst: seed 2, a drop and a step close
  // together, 0.830 against the oracle's 0.849, where seeing perfectly what the laser's beam meets
  // gives 0.943 of it (the lead's). The policy's own largest shortfalls: seeds 28 (high speed) and
  // 37 (normal), 0.982 and 0.983 of the oracle, where that gives 0.993 and 0.994.
  // The worst case depends on the twin's noise more than on the policy: with the seeds' noise
  // offset by 1000 and 2000 it is 0.966 (seed 28) and 0.956 (seed 4), the median 0.999 both times.
  // A guard at 0.97 would fail on a change of the noise alone.
  EXPECT_GE(median(ratio), kTargetRatio);
  EXPECT_GE(worst, 0.95);
  EXPECT_EQ(jitter_where_oracle_has_none, 0);
}

}  // namespace
}  // namespace lf

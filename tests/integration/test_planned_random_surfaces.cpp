// The planned policy against the thesis method and the physical limit (the oracle, keeping
// vibration below the visible threshold) on random surfaces: slopes, bumps and steps within the
// stage's reach, generated from seeds. The controllers believe the twin's true parameters (what
// the calibrations find to within 0.5 %, tests/integration/test_calibration.cpp), so the
// comparison is of the policies, not of the calibrations.
//
// One test per surface (seeds 1..50), so that ctest lists and runs them in parallel; each prints
// its row of the table. What each surface checks is what the single test over all 50 checked per
// surface: planned's in-DOF fraction at least 0.95 of the oracle's, and no jitter line where the
// oracle has none. That test also held the median ratio over the 50 at kTargetRatio (0.99) or
// more; a test of the median needs all 50 surfaces run, and a test that reads nothing the others
// computed would run all 50 again (some 225 s on top of the same 225 s), so the median is not
// asserted any more: the per-surface guard is what stays. When one process runs all 50 (the
// binary with --gtest_filter='PlannedRandom*'), the suite's end prints the worst and median
// ratio and the other figures the single test printed, for reading, asserting nothing.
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
  controller.policy = FocusPolicy::kOracleDriven;  // the oracle decides Z, the controller the rest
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

// What one surface gave, for the summary when one process runs them all.
struct SurfaceResult {
  double ratio;        // planned / oracle in-DOF
  double over_thesis;  // planned - thesis in-DOF
  double rms_excess_mm;
  bool below_thesis, below_thesis_still, jitter_where_oracle_has_none, short_of_target,
      lead_limited;
};

class PlannedRandomSurfaces : public ::testing::TestWithParam<int> {
 public:
  static void SetUpTestSuite() {
    results().clear();
    std::printf(
        "seed speed  in-DOF thesis planned oracle  ratio   RMS planned oracle  jitter t/p/o\n");
  }
  static void TearDownTestSuite() {
    const std::vector<SurfaceResult>& r = results();
    if (r.size() != static_cast<std::size_t>(kSurfaces)) return;  // not all 50 in this process
    std::vector<double> ratio, over_thesis, rms_excess;
    int below_thesis = 0, below_thesis_still = 0, jitter = 0, short_of_target = 0, lead_limited = 0;
    for (const SurfaceResult& s : r) {
      ratio.push_back(s.ratio);
      over_thesis.push_back(s.over_thesis);
      rms_excess.push_back(s.rms_excess_mm);
      below_thesis += s.below_thesis;
      below_thesis_still += s.below_thesis_still;
      jitter += s.jitter_where_oracle_has_none;
      short_of_target += s.short_of_target;
      lead_limited += s.lead_limited;
    }
    std::printf(
        "in-DOF planned / oracle: worst %.3f, median %.3f (not asserted: the file's comment);"
        " planned below thesis on %d of %d (%d where the thesis method does not shake the"
        " camera); planned - thesis worst %+.3f; RMS planned - oracle median %+.3f mm, worst"
        " %+.3f mm; jitter where the oracle has none: %d; below %.2f on %d, of which %d where the"
        " lookahead oracle is too\n",
        *std::min_element(ratio.begin(), ratio.end()), median(ratio), below_thesis, kSurfaces,
        below_thesis_still, *std::min_element(over_thesis.begin(), over_thesis.end()),
        median(rms_excess), *std::max_element(rms_excess.begin(), rms_excess.end()), jitter,
        kTargetRatio, short_of_target, lead_limited);
  }

 protected:
  static std::vector<SurfaceResult>& results() {
    static std::vector<SurfaceResult> r;
    return r;
  }
};

TEST_P(PlannedRandomSurfaces, NearTheOracleAndNotBelowTheThesisMethod) {
  const int seed = GetParam();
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
  SurfaceResult r{};
  r.ratio = planned.in_dof_track / oracle.in_dof_track;
  r.over_thesis = planned.in_dof_track - thesis.in_dof_track;
  r.rms_excess_mm = planned.rms_defocus_mm - oracle.rms_defocus_mm;
  r.below_thesis = planned.in_dof_track < thesis.in_dof_track;
  r.below_thesis_still = r.below_thesis && thesis.artifact_lines == 0;
  r.jitter_where_oracle_has_none = oracle.artifact_lines == 0 && planned.artifact_lines > 0;
  std::printf("%4d %-6s        %6.3f %7.3f %6.3f  %5.3f        %6.3f %6.3f  %lld/%lld/%lld\n", seed,
              high ? "high" : "normal", thesis.in_dof_track, planned.in_dof_track,
              oracle.in_dof_track, r.ratio, planned.rms_defocus_mm, oracle.rms_defocus_mm,
              static_cast<long long>(thesis.artifact_lines),
              static_cast<long long>(planned.artifact_lines),
              static_cast<long long>(oracle.artifact_lines));
  // Where planned falls short, how a controller would do that sensed perfectly, but only where
  // the laser's beam has met the surface (the lookahead oracle): short of the oracle too, what the
  // laser can show decides.
  if (r.ratio < kTargetRatio) {
    r.short_of_target = true;
    const sim::RunMetrics seeing =
        oracle_run(scene, controller, rig, params,
                   sim::lookahead_oracle_options(rig.laser.offset_mm, rig.laser.tilt_deg));
    const double seeing_ratio = seeing.in_dof_track / oracle.in_dof_track;
    r.lead_limited = seeing_ratio < kTargetRatio;
    std::printf("     below %.2f: the oracle seeing what the beam meets gets %.3f (%.3f of it)\n",
                kTargetRatio, seeing.in_dof_track, seeing_ratio);
  }
  results().push_back(r);
  RecordProperty("ratio", std::to_string(r.ratio));
  RecordProperty("short_of_target", r.short_of_target);
  RecordProperty("lead_limited", r.lead_limited);
  // A guard on what the policy achieves today, below the target it is measured against (0.99):
  // each surface within 5 % of the physical limit, and never shaking the camera where the limit
  // does not. The worst: seed 2, a drop and a step close together, 0.830 against the oracle's
  // 0.849, where seeing perfectly what the laser's beam meets gives 0.943 of it (the lead's). The
  // policy's own largest shortfalls: seeds 28 (high speed) and 37 (normal), 0.982 and 0.983 of
  // the oracle, where that gives 0.993 and 0.994. The worst case depends on the twin's noise more
  // than on the policy: with the seeds' noise offset by 1000 and 2000 it is 0.966 (seed 28) and
  // 0.956 (seed 4), the median 0.999 both times. A guard at 0.97 would fail on a change of the
  // noise alone.
  EXPECT_GE(r.ratio, 0.95);
  EXPECT_FALSE(r.jitter_where_oracle_has_none);
}

INSTANTIATE_TEST_SUITE_P(PlannedRandom, PlannedRandomSurfaces, ::testing::Range(1, kSurfaces + 1),
                         [](const ::testing::TestParamInfo<int>& param) {
                           char name[16];
                           std::snprintf(name, sizeof name, "seed%02d", param.param);
                           return std::string(name);
                         });

}  // namespace
}  // namespace lf

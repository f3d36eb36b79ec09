#pragma once
// One simulated scan into a run folder: the one place where the scan controller, its Session and
// event log, the twin's harness, the sharpness probe, the run writer and (for the oracles) the
// oracle driver are wired together. `linefocus scan` and `linefocus compare` (and so `sweep` and
// `regress`, which run compare jobs) call it.
#include <cstdint>
#include <optional>
#include <string>

#include "lf/sim/focus_sweep_run.h"
#include "lf/sim/oracle_driver.h"
#include "lf/sim/run_metrics.h"
#include "lf/sim/scene.h"
#include "lf/sim/sim_harness.h"
#include "run_config.h"
#include "run_folder.h"
#include "run_writer.h"

namespace lf::app {

struct SimRunSpec {
  /// The controller's name as the user gave it: the oracles are not a policy of the controller
  /// (which runs `none` for them) but are named in config.yaml and the cube's header.
  std::string controller;
  std::optional<sim::OracleOptions> oracle;  ///< set: the oracle drives Z
  std::string description;                   ///< the cube header's and the run files' title
  CubeRunInfo info;
  bool measure_sharpness = false;  ///< the probe renders the focus band twice per line for it
  bool write_focus_band = false;   ///< focus_band.png, when the probe saw lines
  /// Set: the initial focus sweep runs first on the same twin and the scan starts where it left
  /// Z; its own log (config.yaml, events.jsonl) goes in the run folder's focus/.
  std::optional<sim::FocusSweepRunConfig> initial_focus;
};

/// How the initial focus sweep ended, and (truth) how far from the surface it left the focal
/// plane.
struct InitialFocusOutcome {
  bool done = false;
  std::string end_reason;
  FocusPeak peak;
  double chosen_z_mm = 0.0;
  double focal_offset_start_mm = 0.0;  ///< focal plane minus surface under the track, truth
  double focal_offset_end_mm = 0.0;
  double sim_time_s = 0.0;
};

/// What the oracle planned and what its plan gave when replayed through the twin's models.
struct OracleRunSummary {
  std::size_t moves = 0;
  std::int64_t planned_lines = 0;
  std::int64_t out_of_dof_planned = 0;
  sim::OracleDriver::Replay replayed;
  int vibration_replans = 0;
};

struct SimRunOutcome {
  sim::RunResult result;
  sim::RunMetrics metrics;
  std::optional<OracleRunSummary> oracle;
  std::optional<InitialFocusOutcome> focus;
  double wall_s = 0.0;  ///< the harness's run, on the wall clock
  bool done() const { return result.final_state == ControllerState::kDone; }
};

/// Runs cfg on scene into folder: config.yaml, events.jsonl and the run writer's files (the cube
/// when cfg.sim.render_cube), focus_band.png if asked for. The folder is left uncommitted: the
/// caller commits it when the run is done and keeps it as .partial otherwise.
SimRunOutcome run_sim(const sim::Scene& scene, RunConfig& cfg, const SimRunSpec& spec,
                      RunFolder& folder, const sim::ProgressFn& progress);

}  // namespace lf::app

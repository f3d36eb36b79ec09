#pragma once
// The oracle ("--controller oracle"): the physical limit of refocusing, which defines 100 % in a
// comparison. Sim only, because it reads ground truth, and not a controller policy for the same
// reason: the harness runs the controller with FocusPolicy::kOracleDriven (the same pre-run, X
// motion and camera lines as every other run, no refocusing of its own) and this driver asks it
// for the Z moves during the scan (z_driver.h), so the run's log holds them. With a lookahead
// ("--controller oracle-lookahead", OracleOptions::lookahead_mm) it is the limit of a controller
// that senses the surface perfectly, but only where its laser's beam has met it.
//
// When the camera starts it predicts every line's time and position by running a copy of the X
// stage with the harness's step, reads the exact surface height under each line's track pixel,
// plans the Z trajectory (lf/core/z_trajectory_planner.h) and turns it into SetSpeed +
// MoveAbsolute commands in counts with the twin's true counts/mm and speed mapping (fair for a
// physical limit). The commands then go through the controller to the stages: command
// latency, the stage's acceleration, deceleration and speed-setting limits all apply.
#include <cstdint>
#include <optional>
#include <vector>

#include "lf/core/z_trajectory_planner.h"
#include "lf/sim/rig_config.h"
#include "lf/sim/scene.h"
#include "lf/sim/z_driver.h"

namespace lf::sim {

struct OracleOptions {
  /// The speed settings the stage may be given: the controller's range (ControllerConfig).
  std::int64_t setting_min = 50;
  std::int64_t setting_max = 1000;
  /// No line of sight off by more than kVisibleJitterPx: plans under rules from none to strict
  /// (see PlanParams) are replayed through the twin's vibration model at every step ripple phase,
  /// and the loosest rule whose replay is free of artifacts is kept.
  bool no_vibration_artifacts = false;
  double knot_period_s = 0.1;
  double z_step_mm = 0.05;
  /// Unset: the oracle knows the whole surface from the start. Set (`oracle-lookahead`): it knows
  /// the exact surface only up to this far ahead of the camera line, as a controller whose laser
  /// leads by this much would with perfect sensing; it plans over what it knows (the last height
  /// held beyond, as the planned policies do), starts the plan's first move when it is due, and
  /// plans again when that move is over, or at the next knot while no move is due. Against the
  /// full oracle it measures what the lead costs; against `planned`, what the sensing and the map
  /// cost.
  std::optional<double> lookahead_mm;
  /// The beam's tilt from vertical, leaning back towards the camera as it goes down (the twin's
  /// laser, laser_model.h): the surface is known where the beam has met it, lookahead_mm ahead of
  /// the camera line at the focal plane's height and tan(tilt) mm nearer per mm below it. 0: the
  /// surface is known lookahead_mm ahead whatever its height.
  double lookahead_tilt_deg = 0.0;
};

/// The lookahead oracle's options: it knows lookahead_mm ahead, and plans on the planned
/// policies' grid (knots two 0.1 s control ticks apart, rest heights every 0.1 mm,
/// planned_refocus_tuning.h), since it plans hundreds of times over a scan and only the
/// information should differ from theirs.
OracleOptions lookahead_oracle_options(double lookahead_mm, double tilt_deg);

class OracleDriver final : public ZDriver {
 public:
  /// scan_length_mm: where the controller ends the scan (lines are planned a little past it).
  /// The scene must outlive the driver.
  OracleDriver(const Scene& scene, const RigConfig& rig, const SimParams& sim,
               double scan_length_mm, const OracleOptions& options);

  void start(double t_s, const StageModel& x, const StageModel& z, double z_focal_mm) override;
  void step(double t_s, Output& out) override;

  const ZPlan& plan() const { return plan_; }
  /// The plan's commands replayed through a copy of the Z stage and the twin's vibration model,
  /// on the lines planned for: the planner's closed form checked against the models.
  struct Replay {
    std::int64_t out_of_dof_lines = 0;
    /// Line of sight off by more than kVisibleJitterPx, at the worst step ripple phase.
    std::int64_t jitter_lines = 0;
    double max_jitter_px = 0.0;  ///< over every phase
  };
  const Replay& replayed() const { return replayed_; }
  std::int64_t planned_lines() const { return static_cast<std::int64_t>(lines_.size()); }
  /// Plans made after the first, in search of the loosest rule without vibration artifacts (0
  /// without no_vibration_artifacts).
  int vibration_replans() const { return replans_; }

 private:
  struct StepCommand {
    std::int64_t issue_step = 0;
    std::int64_t setting = 0;
    std::int64_t target_counts = 0;
    double adjust_mm = 0.0;  ///< target focal height minus the previous one (up positive)
  };
  std::int64_t step_of(double t_s) const;
  /// The harness's clock: step n is at time_from_seconds(n * dt).
  Time step_time(std::int64_t step) const;
  double scan_x_at(std::int64_t step) const;
  /// Steps after n0 until the command latency has passed, at least 1: a command issued at step n
  /// reaches the stage at step n + that.
  std::int64_t command_latency_steps(std::int64_t n0) const;
  /// Every line the camera will take from step n0 on (lines_, line_steps_, line_x_mm_), with X
  /// driven on from x_now.
  void predict_lines(std::int64_t n0, const StageModel& x_now);
  /// The Z stage as the planner sees it, in focal heights from z_focal_mm at z_now's position.
  PlanStage plan_stage(const StageModel& z_now, double z_focal_mm) const;
  /// The planner's parameters from the options, before any vibration rule.
  PlanParams plan_params() const;
  /// plan_, commands_ and replayed_ under params' rule; true if the replay shows no jitter line.
  bool plan_and_replay(const PlanStage& stage, const PlanParams& params, const StageModel& z_now,
                       double z_focal_mm);
  /// plan_, commands_ and replayed_ under no limit, or with no_vibration_artifacts under the
  /// loosest rule found whose replay is free of artifacts; replans_: the plans made after the
  /// first.
  void plan_under_loosest_rule(const PlanStage& stage, PlanParams params, const StageModel& z_now,
                               double z_focal_mm);
  /// The "oracle_plan" record of the plan made at t_s.
  Diagnostic plan_diagnostic(double t_s) const;
  /// The lookahead oracle's plan: the moves it starts, each planned over the surface in view then.
  ZPlan receding_plan(const PlanStage& stage, const PlanParams& params) const;
  /// Scan position where the lookahead oracle's beam meets the surface with the camera line at
  /// camera_mm and the focal plane at focal_mm; nullopt if it meets none within the sensor's
  /// range.
  std::optional<double> beam_hit_mm(double camera_mm, double focal_mm) const;
  void make_commands(std::int64_t n0, double counts0, double z_focal_mm);
  Replay replay(StageModel z, double z_focal_mm) const;

  const Scene& scene_;
  RigConfig rig_;
  SimParams sim_;
  double scan_length_mm_;
  OracleOptions options_;
  std::int64_t start_step_ = 0;  ///< harness step at which the camera started
  std::int64_t latency_steps_ = 1;
  std::vector<PlanLine> lines_;
  std::vector<std::int64_t> line_steps_;
  std::vector<double> line_x_mm_;  ///< scan position of each line
  ZPlan plan_;
  std::vector<StepCommand> commands_;
  std::size_t next_ = 0;
  Replay replayed_;
  int replans_ = 0;
  Diagnostic plan_diagnostic_;
  bool plan_reported_ = false;
};

}  // namespace lf::sim

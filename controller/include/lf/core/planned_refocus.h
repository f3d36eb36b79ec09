#pragma once
// The `planned` and `pause-and-adjust` policies: refocus when and as the surface ahead needs, not
// on a fixed period (the thesis's own next step, section 6). Whenever Z rests, the policy plans
// the best Z trajectory over what the laser has mapped (z_trajectory_planner.h) with the
// calibrated stage and the vibration limit, starts the plan's first move when it is due, and while
// a move runs weighs cutting it short or stopping it softly for a better plan
// (planned_refocus_retarget.cpp). pause-and-adjust also stops X before an edge the plan cannot
// meet, adjusts Z, backs X up and resumes (planned_refocus_pause.cpp, map_edges.h). Why each rule
// is as it is: docs/planner.md.
#include <cstdint>
#include <optional>
#include <vector>

#include "lf/core/controller_config.h"
#include "lf/core/map_edges.h"
#include "lf/core/move_profile.h"
#include "lf/core/refocus_policy.h"
#include "lf/core/step_sharpening.h"
#include "lf/core/track_height_map.h"
#include "lf/core/vibration_forecast.h"
#include "lf/core/vibration_limited_plan.h"
#include "lf/core/z_move_table.h"
#include "lf/core/z_trajectory_planner.h"
#include "lf/core/z_travel.h"

namespace lf {

class PlannedRefocus final : public RefocusPolicy {
 public:
  PlannedRefocus(const ControllerConfig& config, const PreRunResult& prerun, bool pause_and_adjust);
  void add_sample(const ScanObservation& obs) override;
  void refocus(const ScanObservation& obs, Output& out) override;

 private:
  enum class Mode { kFollowing, kMoving, kStopping, kAdjusting, kBackingUp };
  struct Horizon {
    std::vector<PlanLine> lines;
    std::vector<double> s_mm;      ///< each line's scan position
    std::size_t mapped_lines = 0;  ///< the first lines, whose surface the map gives; then a tail
  };

  double counts_per_mm() const;  ///< Z counts per mm of focal-plane height
  double focal_mm(double z_counts) const;
  /// The Z counts that put the focal plane at focal_mm, inside the travel; nullopt for NaN.
  std::optional<ZTarget> z_target(double focal_mm) const;
  double x_speed_mm_s() const;
  /// f: map heights every kEdgeGridMm from from_mm. Its ramps made steps, its rises placed from
  /// the readings and its vertical falls made steps (step_sharpening.h).
  void sharpen(std::vector<double>& f, double from_mm, SharpenRamps which) const;
  /// Camera lines from now on to the end of the map (or until_mm), their surface from the map.
  Horizon horizon(const ScanObservation& obs, std::optional<double> until_mm) const;
  PlanStage stage_from(double z0_mm) const;  ///< the calibrated Z stage at rest at z0_mm
  PlanParams plan_params(double horizon_s, bool vibration_limit) const;
  /// The forecast shake's limit and the re-plans allowed to keep under it.
  VibrationLimit vibration_limit() const;
  void follow(const ScanObservation& obs, Output& out);
  bool move_done(const ScanObservation& obs);
  static bool starts_now(const ZPlan& plan, const PlanParams& params);
  /// cut_short: a move is under way, which the stage stops and pauses after before this one.
  void send_move(const ScanObservation& obs, std::int64_t setting, double target_focal_mm,
                 Output& out, bool cut_short = false);
  /// The running move run to its end, and the best plan from its target, made as the policy will
  /// make it once the stage is seen at rest.
  struct RunToEnd {
    double rest_seen_s = 0.0;     ///< on the horizon's clock
    std::vector<PlanLine> after;  ///< the horizon's lines from then on, on the plan's clock
    PlanStage at_target;
    ZPlan then;
  };
  RunToEnd run_to_end(const Horizon& h, double now_s) const;
  /// The best plan over lines from a stage at rest, within the vibration limit by the forecast at
  /// at_s (the time of the lines' start on the controller's clock).
  ZPlan plan_from_rest(const std::vector<PlanLine>& lines, const PlanStage& at_rest,
                       double at_s) const;
  /// The running move stopped softly now (the stage decelerates and rests), then the best plan
  /// from where it rests: the cost of the horizon's lines.
  double soft_stop_cost_mm2(const Horizon& h, double now_s) const;
  /// While a move runs: cut it short for a better plan, if one pays for the stop.
  void consider_retarget(const ScanObservation& obs, Output& out);
  /// Lines out of the DOF priced as the planner prices them, plus the sum of squares.
  static double plan_cost_mm2(std::int64_t out_of_dof_lines, double sum_sq_mm2);
  /// pause-and-adjust: the edge to stop before, from the lines a trajectory leaves out of focus
  /// (focal_mm: its focal height on each of the horizon's mapped lines).
  std::optional<double> edge_before(const Horizon& h, const std::vector<double>& focal_mm) const;
  /// pause-and-adjust while a move runs: a step or steep slope that comes into view during a long
  /// move is stopped before as one seen at rest is.
  void consider_pause_while_moving(const ScanObservation& obs, Output& out);
  /// Stop X before edge, if there is one.
  void plan_pause(const ScanObservation& obs, std::optional<double> edge,
                  std::int64_t out_of_dof_lines, Output& out);
  /// The map from a ramp's width before from_mm to to_mm, as edges are located on it
  /// (map_edges.h), and the rules they are located by.
  EdgeGrid edge_grid(double from_mm, double to_mm) const;
  EdgeRules edge_rules() const;
  /// Z's fastest microstep speed over X's: steeper slopes are not followed while scanning.
  double follow_slope() const;
  /// The largest step in the map between from_mm and to_mm (sharpened), if it beats the DOF.
  std::optional<double> locate_edge(double from_mm, double to_mm) const;
  void check_pause(const ScanObservation& obs, Output& out);
  void adjust_in_pause(const ScanObservation& obs, Output& out);
  /// X stands at a pause: the Z height to resume at, from after_edge_mm (the map's height after
  /// the edge) and the other candidates, by the best plan from each over the lines after it.
  double best_resume_height(const ScanObservation& obs, double after_edge_mm) const;
  /// Z is at the height after the edge: back X up for a run-up, or resume if it is back.
  void back_up_in_pause(const ScanObservation& obs, Output& out);
  void resume_after_pause(const ScanObservation& obs, Output& out);
  void warn_travel(const ScanObservation& obs, Output& out);

  ControllerConfig config_;
  bool pause_and_adjust_;
  double sin_tilt_;
  TrackHeightMap map_;
  VibrationForecast vibration_;  ///< the camera's rocking as the belief bounds it
  PlanStage stage_;  ///< the calibrated Z stage; speeds of settings min..max, non-decreasing
  ZTravel travel_;
  /// The planner's move tables, the same from plan to plan (z_move_table.h); filled as plans
  /// need them, which the const planning functions do.
  mutable ZMoveTables move_tables_;

  Mode mode_ = Mode::kFollowing;
  Time next_plan_t_{};
  std::int64_t target_counts_ = 0;
  Time sent_t_{};
  bool seen_moving_ = false;
  double expected_move_s_ = 0.0;
  /// The last move sent, on the calibrated model it was planned with.
  struct RunningMove {
    double start_s = 0.0;  ///< when the stage starts it (controller clock)
    double from_mm = 0.0;  ///< focal plane at its start
    double target_mm = 0.0;
    std::int64_t setting = 0;
    MoveProfile profile;
    double focal_at(double t_s) const {
      const double sign = target_mm > from_mm ? 1.0 : -1.0;
      return from_mm + sign * profile.position_mm(t_s - start_s);
    }
    double end_s() const { return start_s + profile.duration_s(); }
  };
  std::optional<RunningMove> move_;
  Time next_retarget_t_{};
  // pause-and-adjust
  Time next_pause_check_t_{};
  std::optional<double> pause_at_mm_;  ///< camera line position at which X must stand
  std::optional<double> edge_mm_;      ///< the edge it stops before
  double last_edge_mm_ = -1e9;         ///< edges within a window of this one are done
  Time stop_sent_t_{};
  std::int64_t back_up_to_counts_ = 0;  ///< where X backs up to before resuming
  bool backing_seen_ = false;
  // warnings: the mapped stretch already checked against the travel, and so on
  double travel_checked_until_mm_ = -1e9;
  bool beyond_travel_ = false;
  double vibration_warned_until_mm_ = -1e9;
  bool warned_limit_ = false;
};

}  // namespace lf

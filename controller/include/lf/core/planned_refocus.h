#pragma once
// The `planned` and `pause-and-adjust` policies: refocus when and as the surface ahead needs, not
// on a fixed period (the thesis's own next step, section 6).
//
// The laser maps the track laser_offset_mm ahead of the camera line (6.5 s at normal speed, 2.2 s
// at high). Whenever the Z stage is at rest, the policy plans the best Z trajectory over what is
// mapped (z_trajectory_planner.h: most camera lines in the depth of field, then the least RMS
// defocus) with the calibrated stage: speeds per setting, ramps, command latency, the speed
// limits, and the vibration limit below. It starts the plan's first move when the plan starts it
// now, and plans again when that move is over. Only the controller's own readings go in: the map
// (track_height_map.h) rejects outliers, bridges short dropouts and holds over long ones.
//
// A move under way is cut short only when that pays: a new command stops the 8SMC1's motor at
// once and pauses it (z_pause_s) before the new move, and the stop kicks the camera. So while a
// move runs, the policy compares, on the map as it has grown since, the move run to its end and
// the best plan from there, against the best plan from where a command now would stop it. It
// sends that plan's first move only if it keeps at least a line more in focus, or the like in
// defocus, by the planner's own cost (planned_refocus_retarget.cpp). A step that comes into view
// during a slow move of a few seconds is then met in time. Only moves in the microstep range are
// cut at once: a stepper stopped at once from full-step speed may lose steps. Any move may be
// stopped softly instead (the stage decelerates as at a move's end and rests, and the best plan
// from there follows): a climb towards a height the surface has left since is given up as soon as
// the map shows it, also where the stop's kick would exceed the vibration limit.
//
// Vibration: the camera rocks when the Z stage runs long in full-step mode (settings above the
// microstep range). Lightly damped and driven near its frequency, the rocking grows with the time
// spent there, hence with the move's length at a given speed. The thesis saw artifacts (> 0.5 px)
// for 5.4-7.1 mm full-step moves and none for shorter ones (5.6.6): the planner allows full-step
// moves up to 5 mm * max_vibration_px / 0.5 px, and none with max_vibration_px = 0. Every plan,
// whether its first move is due or not, has its shake forecast with the vibration belief
// (ControllerConfig::vibration, vibration_forecast.h) driven by every move made so far, and is made
// again with stricter rules while the forecast exceeds max_vibration_px
// (vibration_limited_plan.h).
//
// Travel: plans stay inside [z_low_counts, z_high_counts]; when the map shows a surface the focal
// plane cannot reach within the depth of field, a warning names where, as soon as it is mapped.
//
// pause-and-adjust: when the plan leaves camera lines out of focus (a step higher than the stage
// can climb in the time the scan gives it), the policy finds the edge in the map, plans up to it,
// stops X with the camera line just before it, moves Z to the height after it, backs X up by
// twice the distance it needs to reach the scan speed, and resumes: the camera passes the stop at
// full speed, one line per pitch, instead of crowding lines onto the edge while X gathers speed
// (at high speed 12 lines over the first 0.37 mm); it resumes once the camera's forecast swing is
// within the vibration limit. The lines captured while X stands still or
// goes back over ground already scanned show strips of the object already in the scan; the
// harness marks them. Where no step is found, the edge is the end of a slope steeper than Z
// follows at the scan speed (the stone's flank at high speed): the slope itself is lost as
// without the stop, but the ground after it is in focus from its start instead of seconds later.
// Steps and slopes that come into view during a move are looked for every 0.5 s as well.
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
  const PreRunResult& prerun_;  ///< owned by ScanController; X speed arrives after construction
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

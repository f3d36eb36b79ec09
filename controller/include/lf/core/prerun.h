#pragma once
// The pre-run before a scan (thesis 7.1 and 7.8.4, docs/thesis-method.md): Z moves down and back
// at the start while the laser reads, which calibrates Z counts per mm of laser reading; X backs
// up by the laser's offset, so that the spot is on the camera line's start, and the reference
// distance is read there; X then returns over the blind area to the start, which maps it for the
// refocus policy and times the X speed. The steps are the same for every policy; how each one
// measures is a strategy of the scan controller, as the refocus policies are: ThesisPreRun
// (thesis_prerun.h) with correct arithmetic, ThesisCompatPreRun (thesis_compat_prerun.h) as the
// thesis code computes it, defects included.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lf/core/controller_config.h"
#include "lf/core/scan_observation.h"
#include "lf/core/z_travel.h"
#include "lf/io/events.h"

namespace lf {

/// What one tick of the pre-run asks of the scan controller.
enum class PreRunStatus {
  kBusy,              ///< nothing
  kReferenceTaken,    ///< the reference is read and X starts over the blind area: start the policy
  kBlindAreaReading,  ///< X is over the blind area: the tick's reading is for the policy's map
  kDone,              ///< over: result() is complete, with the scan move's target
  kFailed,            ///< it cannot go on: failure() says why
};

class PreRun {
 public:
  /// config and travel must outlive the pre-run.
  PreRun(const ControllerConfig& config, const ZTravel& travel);
  virtual ~PreRun() = default;
  PreRun(const PreRun&) = delete;
  PreRun& operator=(const PreRun&) = delete;

  /// Starts with the stages where they are (Z inside the travel): the Z calibration move.
  void start(Time t, std::int64_t x_counts, std::int64_t z_counts, Output& out);
  /// Every X report: the positions of the move over the blind area time the X speed.
  void on_x_report(const AxisState& x);
  /// Every timer tick until it returns kDone or kFailed.
  PreRunStatus on_tick(const ScanObservation& obs, Output& out);

  const PreRunResult& result() const { return result_; }
  /// What the run's output reports when the pre-run is done (at t).
  PreRunSummary summary(Time t) const;
  const std::string& failure() const { return failure_; }

 protected:
  struct TimedPosition {
    Time t;
    std::int64_t counts;
  };

  // What each pre-run measures its own way.
  /// How far the camera line's start is from the laser spot's, in X counts.
  virtual std::int64_t blind_area_counts() const = 0;
  /// A tick while Z moves for the calibration (down, or back up).
  virtual void add_z_reading(const ScanObservation& obs, bool down) = 0;
  /// Sets result_'s Z counts per laser mm from the readings; returns the pairs it used.
  virtual std::size_t fit_z_counts_per_laser_mm() = 0;
  /// How far past the reference position X backs up before it returns (0: it stops there).
  virtual std::int64_t survey_counts() const { return 0; }
  /// A tick while X moves back to the reference position (back) or returns to it from past it.
  virtual void add_x_back_reading(const ScanObservation& /*obs*/, bool /*back*/) {}
  /// The reference distance in obs, or nullopt to wait for a valid reading.
  virtual std::optional<double> reference_reading(const ScanObservation& obs) const = 0;
  /// What follows the reference reading: corrections of the reference and of Z counts per mm.
  virtual void correct_after_reference(const ScanObservation& /*obs*/, Output& /*out*/) {}
  /// The X speed measured over the blind area, X at rest at its end (0: none).
  virtual double x_counts_per_s(const ScanObservation& obs) const = 0;
  /// Where the scan move goes.
  virtual std::int64_t scan_target_counts(const ScanObservation& obs) const = 0;

  /// X moved back past the reference position to survey around it.
  bool surveyed() const { return survey_end_counts_ != x_reference_counts_; }

  const ControllerConfig& config_;
  const ZTravel& travel_;
  PreRunResult result_;
  std::vector<TimedPosition> x_forward_track_;  ///< X reports over the blind area, X moving
  int x_forward_ticks_ = 0;                     ///< ticks spent moving over the blind area
  std::int64_t x_reference_read_counts_ = 0;    ///< X when the reference was read

 private:
  enum class Step {
    kIdle,
    kZDown,
    kZUp,
    kXBack,
    kXBackWait,
    kXReturnToReference,
    kXForward,
    kDone
  };

  PreRunStatus fail(std::string why);
  PreRunStatus on_z_down(const ScanObservation& obs, Output& out);
  PreRunStatus on_z_up(const ScanObservation& obs, Output& out);
  PreRunStatus on_x_back(Output& out);
  PreRunStatus on_reference_survey(const ScanObservation& obs, Output& out);
  PreRunStatus take_reference(const ScanObservation& obs, Output& out);
  PreRunStatus on_x_forward(const ScanObservation& obs);

  Step step_ = Step::kIdle;
  std::string failure_;
  int reference_wait_ticks_ = 0;
  std::int64_t x_reference_counts_ = 0;  ///< X with the spot on the camera line's start
  std::int64_t survey_end_counts_ = 0;   ///< where the move back ends: past it if surveying
};

}  // namespace lf

#include "lf/core/prerun.h"

#include <cstdlib>
#include <utility>

namespace lf {
namespace {

// A valid reference distance is waited for this many ticks before the pre-run gives up.
constexpr int kReferenceWaitTicks = 20;
// X has reached a pre-run target when it reports this close to it at rest.
constexpr std::int64_t kArrivedCounts = 3;

}  // namespace

PreRun::PreRun(const ControllerConfig& config, const ZTravel& travel)
    : config_(config), travel_(travel) {}

void PreRun::start(Time t, std::int64_t x_counts, std::int64_t z_counts, Output& out) {
  result_.x_initial_counts = x_counts;
  result_.z_initial_counts = z_counts;
  out.commands.push_back(set_speed(AxisId::kZ, config_.prerun_z_speed_setting));
  // Near the travel's end the calibration move is cut short: fewer pairs, the same fit.
  push_z_move(travel_.target(saturating_add(z_counts, config_.prerun_z_travel_counts)), travel_, t,
              "pre-run Z calibration move", out);
  out.diagnostics.push_back(make_diagnostic("phase", t, {}, "pre-run: Z steps/mm calibration"));
  step_ = Step::kZDown;
}

void PreRun::on_x_report(const AxisState& x) {
  if (step_ == Step::kXForward && x.moving)
    x_forward_track_.push_back({x.t_sample, x.position_counts});
}

PreRunSummary PreRun::summary(Time t) const {
  return PreRunSummary{
      t,
      result_.z_counts_per_laser_mm,
      result_.z_counts_per_laser_mm_stderr,
      result_.x_counts_per_s,
      result_.reference_distance_mm,
      surveyed() ? std::optional(result_.reference_footprint_bias_mm) : std::nullopt};
}

PreRunStatus PreRun::on_tick(const ScanObservation& obs, Output& out) {
  switch (step_) {
    case Step::kZDown:
      return on_z_down(obs, out);
    case Step::kZUp:
      return on_z_up(obs, out);
    case Step::kXBack:
      return on_x_back(out);
    case Step::kXBackWait:
    case Step::kXReturnToReference:
      return on_reference_survey(obs, out);
    case Step::kXForward:
      return on_x_forward(obs);
    case Step::kIdle:
    case Step::kDone:
      break;
  }
  return PreRunStatus::kBusy;
}

PreRunStatus PreRun::fail(std::string why) {
  failure_ = std::move(why);
  step_ = Step::kDone;
  return PreRunStatus::kFailed;
}

PreRunStatus PreRun::on_z_down(const ScanObservation& obs, Output& out) {
  if (obs.z_moving) {
    add_z_reading(obs, true);
    return PreRunStatus::kBusy;
  }
  out.commands.push_back(set_speed(AxisId::kZ, config_.prerun_z_speed_setting));
  push_z_move(travel_.target(result_.z_initial_counts), travel_, obs.t, "pre-run Z return", out);
  step_ = Step::kZUp;
  return PreRunStatus::kBusy;
}

PreRunStatus PreRun::on_z_up(const ScanObservation& obs, Output& out) {
  if (obs.z_moving) {
    add_z_reading(obs, false);
    return PreRunStatus::kBusy;
  }
  const std::size_t pairs = fit_z_counts_per_laser_mm();
  if (!(result_.z_counts_per_laser_mm > 0)) {
    return fail("pre-run Z calibration got too few valid laser readings");
  }
  out.diagnostics.push_back(
      make_diagnostic("z_calibration", obs.t,
                      {{"z_steps_per_mm", result_.z_counts_per_laser_mm},
                       {"z_steps_per_mm_stderr", result_.z_counts_per_laser_mm_stderr},
                       {"pairs", static_cast<double>(pairs)}}));
  step_ = Step::kXBack;
  return PreRunStatus::kBusy;
}

PreRunStatus PreRun::on_x_back(Output& out) {
  x_reference_counts_ = result_.x_initial_counts + blind_area_counts();
  survey_end_counts_ = x_reference_counts_ + survey_counts();
  out.commands.push_back(set_speed(AxisId::kX, config_.scan_speed_setting));
  out.commands.push_back(move_absolute(AxisId::kX, survey_end_counts_));
  step_ = Step::kXBackWait;
  return PreRunStatus::kBusy;
}

PreRunStatus PreRun::on_reference_survey(const ScanObservation& obs, Output& out) {
  const bool back = step_ == Step::kXBackWait;
  if (obs.x_moving) {
    add_x_back_reading(obs, back);
    return PreRunStatus::kBusy;
  }
  if (!surveyed()) return take_reference(obs, out);
  if (std::llabs(obs.x_counts - (back ? survey_end_counts_ : x_reference_counts_)) >
      kArrivedCounts) {
    // Not started yet, or stopped short.
    if (++reference_wait_ticks_ > kReferenceWaitTicks) {
      return fail("X did not reach the end of the pre-run's survey move");
    }
    return PreRunStatus::kBusy;
  }
  reference_wait_ticks_ = 0;
  if (back) {
    out.commands.push_back(move_absolute(AxisId::kX, x_reference_counts_));
    step_ = Step::kXReturnToReference;
    return PreRunStatus::kBusy;
  }
  return take_reference(obs, out);
}

PreRunStatus PreRun::take_reference(const ScanObservation& obs, Output& out) {
  const std::optional<double> reading = reference_reading(obs);
  if (!reading) {
    if (++reference_wait_ticks_ > kReferenceWaitTicks) {
      return fail("no valid laser distance at the camera line for the reference");
    }
    return PreRunStatus::kBusy;
  }
  result_.reference_distance_mm = *reading;
  correct_after_reference(obs, out);
  x_reference_read_counts_ = obs.x_counts;
  out.commands.push_back(set_speed(AxisId::kX, config_.scan_speed_setting));
  out.commands.push_back(move_absolute(AxisId::kX, result_.x_initial_counts));
  x_forward_track_.clear();
  step_ = Step::kXForward;
  return PreRunStatus::kReferenceTaken;
}

PreRunStatus PreRun::on_x_forward(const ScanObservation& obs) {
  if (obs.x_moving) {
    ++x_forward_ticks_;
    return PreRunStatus::kBlindAreaReading;
  }
  result_.x_counts_per_s = x_counts_per_s(obs);
  if (!(result_.x_counts_per_s > 0)) return fail("pre-run could not measure the X speed");
  result_.x_scan_target_counts = scan_target_counts(obs);
  step_ = Step::kDone;
  return PreRunStatus::kDone;
}

}  // namespace lf

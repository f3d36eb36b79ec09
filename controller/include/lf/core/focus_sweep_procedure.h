#pragma once
// The initial focusing before a scan (thesis appendix 7.1, step 7) as a procedure the harnesses
// run like the calibrations: Z goes to each height the sweep asks for (focus_sweep.h), the
// still camera is asked for the mean of a number of frames of its focus window there
// (CameraCommand::kCaptureWindow), and the focus measure of that mean line is the height's
// value; at the end Z goes to the peak, or to the operator's pick, and the procedure ends. The
// camera delivers pixels and the procedure computes the measure, so a replay of its log checks
// the measure too.
#include <cstdint>
#include <optional>
#include <vector>

#include "lf/core/calibration_procedure.h"
#include "lf/core/focus_measures.h"
#include "lf/core/focus_sweep.h"

namespace lf {

struct FocusSweepProcedureConfig {
  FocusSweepConfig sweep;
  FocusMeasure measure = FocusMeasure::kTenengrad;
  /// Frames averaged at each height (the camera is still: they see the same line).
  int frames_per_step = 20;
  std::int64_t z_speed_setting = 400;
  /// Z counts per mm the heights are converted with: the controller's belief. The peak is found
  /// and reached in the same counts, so an error here only scales the heights printed.
  double z_counts_per_mm = 1555.0;
  /// The operator's choice (thesis 7.1 step 7: "click on what you consider the focus peak"): a
  /// height on the curve's axis that replaces the found peak.
  std::optional<double> pick_z_mm;
  double tick_s = 0.02;
};

class FocusSweepProcedure final : public CalibrationProcedure {
 public:
  /// Throws lf::InputError on a bad sweep range or steps, or frames_per_step < 1.
  explicit FocusSweepProcedure(const FocusSweepProcedureConfig& config);

  const FocusSweep& sweep() const { return sweep_; }
  /// The Z stage's position at each point of sweep().curve(), as it reported it (counts).
  const std::vector<std::int64_t>& curve_z_counts() const { return curve_z_counts_; }
  /// Once done: the height chosen (the peak or the pick), mm up from the start.
  std::optional<double> chosen_z_mm() const { return chosen_z_mm_; }
  std::int64_t z_start_counts() const { return z_start_counts_; }
  /// Once done: where the Z stage reported itself at the chosen height (counts).
  std::optional<std::int64_t> z_final_counts() const { return z_final_counts_; }

 private:
  void begin(Time t, Output& out) override;
  void step(Time t, Output& out) override;
  void on_camera_window(const CameraWindow& window, Output& out) override;
  /// Higher Z counts move the camera down (the thesis's convention), so up is fewer counts.
  std::int64_t counts_at(double z_mm) const;
  void move_to(double z_mm, Output& out);

  enum class Wait { kNothing, kMove, kWindow, kFinalMove };

  FocusSweepProcedureConfig config_;
  FocusSweep sweep_;
  Wait wait_ = Wait::kNothing;
  std::int64_t z_start_counts_ = 0;
  std::vector<std::int64_t> curve_z_counts_;
  std::optional<double> chosen_z_mm_;
  std::optional<std::int64_t> z_final_counts_;
  std::vector<double> window_rows_;
};

}  // namespace lf

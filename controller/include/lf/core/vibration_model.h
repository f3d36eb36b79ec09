#pragma once
// The 25 kg camera rocking on the vertical stage: a damped second-order mode (docs/physics.md
// section 3.4) driven by the stage's acceleration and, in full-step mode
// (settings above 600), by step ripple. Its output is the camera's line-of-sight offset along the
// scan at the object, which the camera model applies to each line (visible as line artifacts).
//
//   q'' + 2 zeta w q' + w^2 q = -accel_gain * a_z(t) + ripple(t)
//   ripple(t) = ripple_gain * max(0, |v_z| - ripple_speed_mm_s) * sin(w t)   (full-step mode only)
//
// The ripple sits at the mode's frequency: the worst case of a step rate sweeping through the
// structural resonance during a move, which is why long fast full-step moves shake the camera
// and short or slow ones do not (thesis 5.7: artifacts for 5.4-7.1 mm adjustments above 600).
// This is a fitted model of the effect, not a mechanical model of the rig: its parameters are
// chosen so the twin reproduces the thesis's observations, and they are config keys
// (rig.vibration.*) for a rig that behaves differently.
//
// Pure, so it serves both sides: the twin's truth (RigConfig::vibration) and the planned
// policies' belief (ControllerConfig::vibration), with which they forecast the shake their moves
// will cause.
#include <cmath>

namespace lf {

struct VibrationParams {
  double frequency_hz = 10.0;  ///< rocking mode, 8-15 Hz
  /// zeta. Very lightly damped (a 25 kg camera on a cantilever): ripple builds up over seconds,
  /// so several long full-step moves (lego at normal speed: 7.6-14.9 mm at settings 680-1000)
  /// shake the camera visibly and one 4.6 mm move (the arm at high speed) does not, as the thesis
  /// saw (F8, thesis 5.7). The gains below are fitted to those two cases.
  double damping = 0.003;
  double accel_gain = 0.3;     ///< mm of line of sight per mm of quasi-static stage deflection
  double ripple_gain = 1.4;    ///< mm/s^2 of excitation per mm/s of full-step speed above threshold
  double ripple_speed_mm_s = 3.0;
  /// Phase of the step ripple against the rocking at t = 0. A property of the fitted model that
  /// no controller could know or set (where the step rate sweeps through the resonance is, in
  /// the rig, as good as random): the twin's value is arbitrary, and what must hold for one phase
  /// must hold for all.
  double ripple_phase_deg = 0.0;
  bool enabled = true;
};

class VibrationModel {
 public:
  explicit VibrationModel(const VibrationParams& params);
  /// Advances by dt_s with the Z stage's acceleration, speed and step mode during that step.
  void advance(double dt_s, double z_accel_mm_s2, double z_speed_mm_s, bool full_step);
  /// Line-of-sight offset along the scan at the object (mm).
  double offset_mm() const { return q_mm_; }
  double frequency_hz() const { return params_.frequency_hz; }
  /// The free rocking's amplitude now, sqrt(q^2 + (q'/w)^2): what it would swing to undriven.
  double amplitude_mm() const { return std::hypot(q_mm_, v_mm_s_ / omega_); }
  /// Moves the ripple's clock on by dt_s without advancing the mode: a belief does not know the
  /// phase of the step ripple against the rocking, so a forecast tries several.
  void shift_ripple_clock(double dt_s) { t_s_ += dt_s; }

 private:
  VibrationParams params_;
  double omega_;
  double t_s_ = 0.0;
  double q_mm_ = 0.0;
  double v_mm_s_ = 0.0;
};

}  // namespace lf

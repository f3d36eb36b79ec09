#pragma once
// A hook of the sim harness: something other than the controller that decides the Z stage's
// moves while the camera captures. Only the oracle uses it (oracle_driver.h): it reads ground
// truth, so it cannot be a controller. The harness hands its commands to the controller as
// ZRequest inputs, which a controller with FocusPolicy::kOracleDriven sends as its own: they
// meet the same stage, latency, timing and Z range, and the run's log has every one.
#include "lf/io/events.h"
#include "lf/sim/stage_model.h"

namespace lf::sim {

class ZDriver {
 public:
  virtual ~ZDriver() = default;
  /// The camera has just started capturing at t_s (the harness's step time). x and z are the
  /// stages as they are now, the X scan move already applied and neither advanced yet this step;
  /// z_focal_mm is the focal plane height.
  virtual void start(double t_s, const StageModel& x, const StageModel& z, double z_focal_mm) = 0;
  /// Every step while the camera captures, from the start step on, before the stages advance:
  /// append the Z commands to request now (Z set_speed and move_absolute only; they reach the
  /// stage after the command latency) and diagnostics for the run's result. Only out.commands
  /// and out.diagnostics are read.
  virtual void step(double t_s, Output& out) = 0;
};

}  // namespace lf::sim

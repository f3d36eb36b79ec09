#pragma once
// A hook of the sim harness: something other than the controller that commands the Z stage while
// the camera captures. Only the oracle uses it (oracle_driver.h): it needs ground truth, so it
// cannot be a controller policy, but its commands must meet the same stage, latency and timing as
// a controller's.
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
  /// append Z commands to send now (they reach the stage after the command latency) and
  /// diagnostics for the run's log. Only out.commands and out.diagnostics are read.
  virtual void step(double t_s, Output& out) = 0;
};

}  // namespace lf::sim

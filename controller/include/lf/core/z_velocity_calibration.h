#pragma once
// Z velocity model (thesis 5.4.2, CalibrationDialog performZCalibration): run the Z stage at each
// speed setting and measure how fast it goes. The thesis took counts moved in a 2 s window over
// 2 s, acceleration and stop included, and fitted one line through them; here the speed is the
// slope of the positions over the constant-speed part of each move only (the ramps are excluded
// by where the fit starts), in both step modes, and the ramps are measured too:
// - the cruise line reaches the start position latency + v / (2 a) after the command;
// - after a stop command the stage runs on v * latency + v^2 / (2 d);
// regressions of these over the settings give the acceleration, deceleration and latency. One
// move is re-commanded half-way to measure the pause a new command causes (docs/rig.md: "the stage
// will pause slightly when issued a new command").
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "lf/core/calibration_procedure.h"
#include "lf/core/tagged_reading.h"
#include "lf/core/z_motion_model.h"

namespace lf {

/// One timed move as the procedure ran it.
struct ZTimedMove {
  std::int64_t setting = 0;
  double command_s = 0.0;       ///< move commanded (from rest)
  double recommand_s = -1.0;    ///< a second move command during it, same direction; < 0: none
  double stop_command_s = 0.0;  ///< stop commanded
  /// (t_s, counts) reports from the command until the stage stood still again.
  std::vector<std::pair<double, double>> reports;
};

struct ZSpeedPoint {
  std::int64_t setting = 0;
  Estimate counts_per_s;
};

struct ZVelocityEstimate {
  ZMotionModel model;
  std::vector<ZSpeedPoint> speeds;  ///< one per plain move, in setting order
  Estimate accel_counts_per_s2, decel_counts_per_s2, latency_s, pause_s;
};

/// Throws CalibrationError when a move has too little constant-speed travel to fit.
ZVelocityEstimate estimate_z_motion(const std::vector<ZTimedMove>& moves,
                                    std::int64_t microstep_max_setting = 600);

struct ZVelocityCalibrationConfig {
  /// The thesis's settings; 100-600 run in 1/8-step mode, 700-1000 in full steps.
  std::vector<std::int64_t> settings = {100, 200, 300, 400, 500, 600, 700, 800, 900, 1000};
  double run_s = 2.5;  ///< each move runs this long before the stop
  std::int64_t pause_test_setting = 500;
  std::int64_t far_counts = 60000;  ///< move targets lie this far away (never reached)
  std::int64_t return_speed_setting = 700;
  std::int64_t microstep_max_setting = 600;
  double tick_s = 0.02;
};

class ZVelocityCalibration final : public CalibrationProcedure {
 public:
  explicit ZVelocityCalibration(const ZVelocityCalibrationConfig& config);
  const std::optional<ZVelocityEstimate>& result() const { return result_; }
  const std::vector<ZTimedMove>& moves() const { return moves_; }

 private:
  enum class Phase { kMoving, kStopping, kReturn };
  void begin(Time t, Output& out) override;
  void step(Time t, Output& out) override;
  void start_move(Time t, Output& out);
  void collect_reports(ZTimedMove& move) const;

  ZVelocityCalibrationConfig config_;
  Phase phase_ = Phase::kMoving;
  std::size_t index_ = 0;  ///< into settings; settings.size() is the pause test
  std::int64_t z_start_counts_ = 0;
  double direction_ = 1.0;
  std::vector<ZTimedMove> moves_;
  std::optional<ZVelocityEstimate> result_;
};

}  // namespace lf

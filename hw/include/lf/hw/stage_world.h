#pragma once
// What an emulated stage controller moves. The protocol emulators (ximc_emulator.h) turn the
// bytes they receive into these calls and answer status requests from read(), so the same
// emulator can drive its own simple stepper (tests) or a digital twin's stage (the app's
// emulated rig), without hw/ knowing the twin.
#include <cstdint>

#include "lf/io/commands.h"

namespace lf::hw {

/// A stage's condition as its controller would report it, in native counts.
struct StageReading {
  std::int64_t position_counts = 0;
  bool moving = false;
  bool limit_low = false;   ///< limit switch at the low-count end closed
  bool limit_high = false;  ///< limit switch at the high-count end closed
  std::int64_t speed_counts_per_s = 0;  ///< current speed magnitude
};

/// Called from the emulator's thread; implementations guard their own state.
class StageWorld {
 public:
  virtual ~StageWorld() = default;
  /// Moves and stops in native counts; a speed is the value the host sent (XIMC: steps/s).
  /// One world per stage: the command's axis field is not meaningful here.
  virtual void command(const AxisCommand& command) = 0;
  virtual StageReading read() = 0;
};

}  // namespace lf::hw

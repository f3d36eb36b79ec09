#pragma once
// The replay loop owner: dispatches a recorded run's inputs, in the recorded order, through a
// fresh controller and compares every output with the recorded one. Open loop: the inputs are
// the recorded ones whatever the controller now commands, so after a divergence the replayed
// controller still sees the stage positions the recorded commands produced.
#include <cstddef>
#include <optional>
#include <vector>

#include "lf/core/controller.h"
#include "lf/core/controller_config.h"
#include "lf/log/event_log_reader.h"

namespace lf {

struct ReplayDivergence {
  std::size_t index = 0;  ///< of the input (its record's n)
  Time t{};               ///< the input's time (time_of)
  Output expected;        ///< recorded
  Output got;             ///< replayed
};

struct ReplayResult {
  std::size_t dispatched = 0;
  std::size_t identical = 0;  ///< outputs equal to the recorded ones (operator==)
  std::optional<ReplayDivergence> first_divergence;
  std::vector<Output> outputs;  ///< the replayed outputs, one per record
};

/// Replays `records` through a ScanController built from `config`.
ReplayResult replay_events(const ControllerConfig& config, const std::vector<EventRecord>& records);
/// Replays `records` through `controller`, fresh (a calibration procedure, say).
ReplayResult replay_events(Controller& controller, const std::vector<EventRecord>& records);

}  // namespace lf

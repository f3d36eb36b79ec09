#include "lf/runtime/replay_harness.h"

#include "lf/core/scan_controller.h"
#include "lf/runtime/session.h"

namespace lf {

ReplayResult replay_events(const ControllerConfig& config,
                           const std::vector<EventRecord>& records) {
  ScanController controller(config);
  return replay_events(controller, records);
}

ReplayResult replay_events(Controller& controller, const std::vector<EventRecord>& records) {
  Session session(controller, nullptr);
  ReplayResult result;
  result.outputs.reserve(records.size());
  for (const EventRecord& r : records) {
    Output got = session.dispatch(r.input);
    ++result.dispatched;
    if (got == r.output) {
      ++result.identical;
    } else if (!result.first_divergence) {
      result.first_divergence =
          ReplayDivergence{static_cast<std::size_t>(r.index), time_of(r.input), r.output, got};
    }
    result.outputs.push_back(std::move(got));
  }
  return result;
}

}  // namespace lf

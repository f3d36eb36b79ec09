#pragma once
// A simulated run recorded in memory: every (input, output) the Session dispatched, as a replay
// test feeds them back.
#include <vector>

#include "lf/core/scan_controller.h"
#include "lf/log/event_log_reader.h"
#include "lf/runtime/session.h"
#include "lf/sim/scene.h"
#include "lf/sim/sim_harness.h"

namespace lf::test {

/// Keeps every dispatched record.
struct RecordingSink final : EventSink {
  std::vector<EventRecord> records;
  void record(const Input& in, const Output& out) override {
    records.push_back({records.size(), in, out});
  }
};

/// The records of one scan of scene (no cube) with the twin's default rig.
inline std::vector<EventRecord> record_sim_run(const sim::Scene& scene,
                                               const ControllerConfig& config) {
  sim::SimParams params;
  params.render_cube = false;
  RecordingSink recorder;
  ScanController controller(config);
  Session session(controller, &recorder);
  sim::SimHarness(scene, sim::RigConfig{}, params).run(session, nullptr);
  return recorder.records;
}

}  // namespace lf::test

#pragma once
// harness.yaml of a rig run: what the real-time harness saw besides the controller (the end,
// its reason, how fast the controller kept up, every warning), and what the emulators and the
// camera saw, for the operator.
#include <cstdint>
#include <optional>
#include <string>

#include "emulated_rig.h"
#include "lf/hw/camera_recorder.h"
#include "lf/hw/realtime_harness.h"

namespace lf::app {

/// emulator: null on real ports; camera: null without a camera of the rig file's.
std::string harness_yaml(const hw::RealtimeResult& result, const EmulatorReport* emulator,
                         const hw::CameraRecorderStats* camera,
                         std::optional<std::int64_t> paused_cube_lines);

}  // namespace lf::app

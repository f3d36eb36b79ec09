#pragma once
// The emulated world of `linefocus rig --emulate`: the digital twin (sim::TwinWorld) advanced in
// wall-clock time by its own thread, its stages served by XIMC emulators and its laser by an
// optoNCDT 1302 emulator, each on a pseudo-terminal. The real drivers open the slave paths as
// they would open /dev/ttyUSB0, so the bytes, the timing and the clock are real; only the
// physics is simulated. The camera is the twin's, rendered from the world's true state.
// This is the one place that joins lf_sim and lf_hw (app/ only).
#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "lf/hw/ild1302_emulator.h"
#include "lf/hw/pty_pair.h"
#include "lf/hw/realtime_clock.h"
#include "lf/hw/ximc_emulator.h"
#include "lf/sim/focus_camera.h"
#include "lf/sim/twin_world.h"
#include "rig_devices.h"

namespace lf::app {

/// A fault the emulated world injects, `after_s` seconds after the camera starts (for tests and
/// demonstrations of the watchdog).
struct EmulatedFault {
  enum class Kind : std::uint8_t { kNone, kLaserUnplug, kLaserGarbage, kZSilent, kZLimit, kXSilent };
  Kind kind = Kind::kNone;
  double after_s = 0.0;
};
/// Parses "laser-unplug:2.5" (kinds: laser-unplug, laser-garbage, z-silent, z-limit, x-silent;
/// the time 0 to 1800 s, the real-time harness's limit on a run); throws lf::InputError.
EmulatedFault parse_emulated_fault(const std::string& text);

/// What the emulators saw, for the run folder's emulator.yaml.
struct EmulatorReport {
  std::int64_t z_moves = 0;
  std::int64_t z_moves_outside_safe_range = 0;
  std::int64_t z_stops = 0;
  std::int64_t x_stops = 0;
  bool z_moving_at_end = false;
  bool x_moving_at_end = false;
  std::string fault_injected;  ///< empty when none
};

class EmulatedRig {
 public:
  /// The scene must outlive the rig; lines receives the camera's ground-truth lines (from the
  /// world thread) and may be null.
  EmulatedRig(const sim::Scene& scene, const sim::RigConfig& rig, const sim::SimParams& sim,
              sim::LineSink* lines, hw::RealtimeClock clock, EmulatedFault fault = {});
  ~EmulatedRig();
  EmulatedRig(const EmulatedRig&) = delete;
  EmulatedRig& operator=(const EmulatedRig&) = delete;

  RigPorts ports() const;
  LineCamera& camera() { return camera_; }
  /// Ends the world thread after the stages have come to rest (a few seconds at most), then
  /// reports; `z_safe_*` is the range the Z emulator's received moves are checked against.
  EmulatorReport finish(std::int64_t z_safe_min_counts, std::int64_t z_safe_max_counts);
  std::int64_t lines() const;
  double max_z_speed_mm_s() const;
  /// The camera's focus window for CameraCommand::kCaptureWindow (the focus sweep); without it
  /// the camera captures none.
  void set_focus_window(const sim::FocusImageConfig& image);
  /// Ground truth, for the summary of a focus sweep: the focal plane and the surface under the
  /// focus window's centre (world heights).
  double z_focal_mm() const;
  double focus_window_surface_mm() const;

 private:
  class WorldStage;
  class WorldCamera final : public LineCamera {
   public:
    explicit WorldCamera(EmulatedRig& rig) : rig_(rig) {}
    void command(const CameraCommand& command, Time now) override;
    void connect(Inbox& inbox) override { rig_.inbox_ = &inbox; }
    bool captures_focus_windows() const override { return rig_.focus_camera_.has_value(); }

   private:
    EmulatedRig& rig_;
  };
  /// A focus window being captured: frames summed, one per frame period of the world's clock.
  struct WindowCapture {
    std::int32_t frames = 0, taken = 0;
    double next_frame_s = 0.0;
    std::vector<double> sum;
  };
  void run();
  /// The world thread's part of a focus window: the frames due by now; the window once done.
  std::optional<CameraWindow> capture_window_frames();
  void inject_fault();

  hw::RealtimeClock clock_;
  EmulatedFault fault_;
  mutable std::mutex mutex_;  ///< guards world_, the focus camera and the window capture
  sim::TwinWorld world_;
  const sim::Scene& scene_;
  sim::CameraParams camera_params_;
  std::uint64_t seed_;
  std::optional<sim::FocusCamera> focus_camera_;
  WindowCapture window_;
  Inbox* inbox_ = nullptr;
  hw::PtyPair laser_pty_, x_pty_, z_pty_;
  std::unique_ptr<WorldStage> x_world_, z_world_;
  std::unique_ptr<hw::Ild1302Emulator> laser_;
  std::unique_ptr<hw::XimcEmulator> x_emu_, z_emu_;
  WorldCamera camera_{*this};
  bool fault_done_ = false;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace lf::app

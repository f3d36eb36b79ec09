#pragma once
// lf::LineCamera for hardware mode: the controller's camera start/stop commands switch a
// LineSource's acquisition on and off, and a thread of its own appends every line to an ENVI
// cube. Focus control does not depend on it (the controller needs no image), so a camera that
// fails ends the recording, not the run; the failure is kept for the run report.
#include <atomic>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "lf/hw/line_source.h"
#include "lf/io/devices.h"
#include "lf/log/envi_writer.h"

namespace lf::hw {

struct CameraRecorderStats {
  std::int64_t lines = 0;       ///< appended to the cube
  std::int64_t bad_frames = 0;  ///< dropped by the source (incomplete, damaged)
  std::optional<std::string> error;  ///< why recording ended early, if it did
};

class CameraRecorder final : public LineCamera {
 public:
  /// `source` and `cube` must outlive the recorder; the cube's pixels and bands must be the
  /// source's (std::invalid_argument otherwise).
  CameraRecorder(LineSource& source, EnviWriter& cube);
  ~CameraRecorder() override;
  CameraRecorder(const CameraRecorder&) = delete;
  CameraRecorder& operator=(const CameraRecorder&) = delete;

  /// kStart begins acquiring (a second start while running is ignored); kStop ends it and
  /// returns once the last received line is in the cube.
  void command(const CameraCommand& command, Time now) override;
  CameraRecorderStats stats() const;

 private:
  void run();
  void stop_thread();

  LineSource& source_;
  EnviWriter& cube_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  mutable std::mutex mutex_;
  CameraRecorderStats stats_;
};

}  // namespace lf::hw

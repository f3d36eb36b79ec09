#pragma once
// lf::LineCamera for hardware mode: the controller's camera start/stop commands switch a
// LineSource's acquisition on and off, and a thread of its own appends every line to an ENVI
// cube. Focus control does not depend on it (the controller needs no image), so a camera that
// fails ends the recording, not the run; the failure is kept for the run report. Each line is
// stamped on the run's clock as it arrives, so that the lines taken over ground already scanned
// (a pause before a step) can be told from the scan afterwards (cube_line_positions.h); a
// journal of those stamps, kept on disk as the cube is, outlives the program (cube_line_times.h).
#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "lf/hw/line_source.h"
#include "lf/io/devices.h"
#include "lf/log/envi_writer.h"

namespace lf::hw {

class CubeLineTimesJournal;

struct CameraRecorderStats {
  std::int64_t lines = 0;       ///< appended to the cube
  std::int64_t bad_frames = 0;  ///< dropped by the source (incomplete, damaged)
  std::optional<std::string> error;  ///< why recording ended early, if it did
};

/// A line as it went into the cube: the camera's own counters and when it arrived on the run's
/// clock (the harness's, on which the stage positions in events.jsonl are stamped).
struct RecordedLine {
  std::uint64_t frame_id = 0;
  std::uint64_t camera_time_ns = 0;
  Time received{};
};

class CameraRecorder final : public LineCamera {
 public:
  /// `source` and `cube` must outlive the recorder; the cube's pixels and bands must be the
  /// source's (std::invalid_argument otherwise). `now` stamps each line as it arrives, and the
  /// journal (which must outlive the recorder too) gets the stamps as the cube gets the line.
  CameraRecorder(LineSource& source, EnviWriter& cube, CubeLineTimesJournal& journal,
                 std::function<Time()> now);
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
  void append(const CameraLine& line);

  LineSource& source_;
  EnviWriter& cube_;
  CubeLineTimesJournal& journal_;
  std::function<Time()> now_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  mutable std::mutex mutex_;
  CameraRecorderStats stats_;
};

}  // namespace lf::hw

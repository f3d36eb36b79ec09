#pragma once
// cube_line_times.csv, the camera's journal in a rig scan: one row per line as it went into the
// cube,
//   line,frame_id,camera_time_ns,t_s
// (t_s on the run's clock, as events.jsonl's). CameraRecorder writes and flushes each row before
// the line goes into the cube and the header counts it, so that a run that dies keeps, for the
// cube's readable lines, when each one came: with the X positions in events.jsonl that tells
// which lines repeat ground already scanned ('linefocus rig cube-lines').
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <vector>

#include "lf/hw/camera_recorder.h"

namespace lf::hw {

class CubeLineTimesJournal {
 public:
  /// Creates (truncates) the file and writes the header; std::runtime_error naming it if it
  /// cannot.
  explicit CubeLineTimesJournal(const std::filesystem::path& path);
  void append(const RecordedLine& line);
  /// Makes every row so far durable against the program's end; std::runtime_error on failure.
  void flush();

 private:
  std::filesystem::path path_;
  std::ofstream out_;
  std::int64_t lines_ = 0;
};

/// The journal's rows in order. A last row without its newline (the program died writing it) is
/// dropped; any other malformed row is lf::InputError "<file>:<line>: <problem>".
std::vector<RecordedLine> read_cube_line_times(const std::filesystem::path& path);

}  // namespace lf::hw

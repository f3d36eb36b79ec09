#pragma once
// cube_lines.csv, beside the cube a real camera records in a rig scan: one row per cube line, in
// cube order,
//   line,frame_id,camera_time_ns,t_s,x_counts,x_mm,paused
// t_s: arrival on the run's clock (events.jsonl's); x_counts: the X stage there, interpolated
// between its logged samples; x_mm: along the scan from the first line, by the calibrated counts
// per mm; paused = 1 for a line taken while X stood (a pause-and-adjust stop) or behind the
// furthest line so far (X backing up for a run-up), which repeats one before it and belongs out
// of the image (cube_line_positions.h).
#include <cstdint>
#include <filesystem>
#include <vector>

#include "lf/hw/camera_recorder.h"
#include "lf/io/samples.h"
#include "lf/log/event_log_reader.h"

namespace lf::hw {

/// The X stage's samples in a log, in order.
std::vector<AxisState> x_states_in(const EventLog& log);

/// Writes the file; returns how many lines it flags as paused. std::runtime_error naming the
/// file when it cannot be written.
std::int64_t write_cube_lines(const std::filesystem::path& path,
                              const std::vector<RecordedLine>& lines,
                              const std::vector<AxisState>& x_states, double x_counts_per_mm);

struct CubeLinesOfRun {
  std::int64_t lines = 0;       ///< rows written: the cube's lines with a journal row
  std::int64_t paused = 0;      ///< of those, flagged paused
  std::int64_t cube_lines = 0;  ///< the cube's lines by its header
};

/// cube_lines.csv in a rig run folder, from the camera's journal (cube_line_times.csv) and the X
/// samples in events.jsonl: one row per cube line (cube.hdr's count) the journal has. Works on a
/// folder a run left when it died (events.jsonl's cut final record is ignored). lf::InputError
/// naming the file for a missing or malformed input.
CubeLinesOfRun write_cube_lines_of_run(const std::filesystem::path& run_dir,
                                       double x_counts_per_mm);

}  // namespace lf::hw

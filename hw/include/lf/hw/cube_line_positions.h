#pragma once
// Where the X stage was for each line a real camera put in the cube, from the X positions the
// harness logged (events.jsonl) and the time each line arrived (camera_recorder.h). A line
// between two X samples that both say X stood at the same position, away from where the first
// line was taken, was taken while X stood (a pause-and-adjust stop before a step); a line behind
// the furthest one so far was taken while X backed up after the stop or ran up again. Either
// repeats a line already in the cube, and cube_lines.csv flags it, as lines.csv does in the
// simulator. X is sampled every control tick (100 ms), so a line within one tick of a stop or a
// start is not flagged: X was still moving, if slowly. The arrival time includes the camera's
// transfer delay (a few ms on GigE Vision), small against the tick.
#include <vector>

#include "lf/io/samples.h"
#include "lf/io/time.h"

namespace lf::hw {

struct CubeLinePosition {
  double x_counts = 0.0;  ///< interpolated between the X samples around the line
  bool repeat = false;    ///< taken while X stood or behind the furthest line: not the scan
};

/// line_times: arrival of each cube line, in cube order; x_states: the X stage's samples in the
/// order logged (times non-decreasing). Without X samples every line is at 0 and none stood.
std::vector<CubeLinePosition> cube_line_positions(const std::vector<Time>& line_times,
                                                  const std::vector<AxisState>& x_states);

}  // namespace lf::hw

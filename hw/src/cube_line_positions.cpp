#include "lf/hw/cube_line_positions.h"

#include <algorithm>
#include <cstddef>

namespace lf::hw {
namespace {

// A real stage's position may read a count back and forth while it stands (encoder jitter); a
// line further behind than this went back.
constexpr double kBehindCounts = 1.0;

}  // namespace

std::vector<CubeLinePosition> cube_line_positions(const std::vector<Time>& line_times,
                                                  const std::vector<AxisState>& x_states) {
  std::vector<CubeLinePosition> out(line_times.size());
  if (x_states.empty()) return out;
  std::vector<bool> stood(line_times.size(), false);
  const auto after = [&](Time t) {
    return std::upper_bound(x_states.begin(), x_states.end(), t,
                            [](Time v, const AxisState& s) { return v < s.t_sample; });
  };
  for (std::size_t i = 0; i < line_times.size(); ++i) {
    const Time t = line_times[i];
    const auto b = after(t);
    if (b == x_states.begin()) {
      out[i].x_counts = static_cast<double>(b->position_counts);
      continue;
    }
    const AxisState& a = *(b - 1);
    if (b == x_states.end()) {
      out[i].x_counts = static_cast<double>(a.position_counts);
      continue;
    }
    const double span_s = to_seconds(b->t_sample - a.t_sample);
    const double w = span_s > 0.0 ? to_seconds(t - a.t_sample) / span_s : 0.0;
    out[i].x_counts = static_cast<double>(a.position_counts) +
                      w * static_cast<double>(b->position_counts - a.position_counts);
    stood[i] = !a.moving && !b->moving && a.position_counts == b->position_counts;
  }
  // Standing where the first line was taken is the scan's start, not a stop; a line behind the
  // furthest any line has been so far (counts fall along the scan) is X backing up or running up
  // again.
  const double start_counts = out.empty() ? 0.0 : out.front().x_counts;
  double furthest_counts = start_counts;
  for (std::size_t i = 0; i < out.size(); ++i) {
    CubeLinePosition& p = out[i];
    p.repeat =
        (stood[i] && p.x_counts != start_counts) || p.x_counts > furthest_counts + kBehindCounts;
    furthest_counts = std::min(furthest_counts, p.x_counts);
  }
  return out;
}

}  // namespace lf::hw

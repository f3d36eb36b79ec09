#include "lf/hw/cube_lines_csv.h"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <variant>

#include "lf/core/input_error.h"
#include "lf/hw/cube_line_positions.h"
#include "lf/hw/cube_line_times.h"
#include "lf/log/atomic_file.h"
#include "lf/log/event_format.h"

namespace lf::hw {

std::vector<AxisState> x_states_in(const EventLog& log) {
  std::vector<AxisState> x;
  for (const EventRecord& r : log.records) {
    if (const auto* a = std::get_if<AxisState>(&r.input); a && a->axis == AxisId::kX) {
      x.push_back(*a);
    }
  }
  return x;
}

std::int64_t write_cube_lines(const std::filesystem::path& path,
                              const std::vector<RecordedLine>& lines,
                              const std::vector<AxisState>& x_states, double x_counts_per_mm) {
  std::vector<Time> times;
  times.reserve(lines.size());
  for (const RecordedLine& l : lines) times.push_back(l.received);
  const std::vector<CubeLinePosition> at = cube_line_positions(times, x_states);
  std::ostringstream out;
  out << "line,frame_id,camera_time_ns,t_s,x_counts,x_mm,paused\n";
  std::int64_t paused = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    // Counts fall along the scan (scan_position_mm in spot_target.h).
    const double x_mm = (at[0].x_counts - at[i].x_counts) / x_counts_per_mm;
    out << i << ',' << lines[i].frame_id << ',' << lines[i].camera_time_ns << ','
        << format_number(to_seconds(lines[i].received)) << ',' << format_number(at[i].x_counts)
        << ',' << format_number(x_mm) << ',' << (at[i].repeat ? 1 : 0) << '\n';
    paused += at[i].repeat ? 1 : 0;
  }
  write_file_atomically(path, out.str());
  return paused;
}

CubeLinesOfRun write_cube_lines_of_run(const std::filesystem::path& run_dir,
                                       double x_counts_per_mm) {
  const std::filesystem::path header = run_dir / "cube.hdr";
  std::ifstream hdr(header);
  if (!hdr) throw InputError(header.string() + ": cannot open the cube's header");
  CubeLinesOfRun out;
  bool counted = false;
  for (std::string row; std::getline(hdr, row);) {
    const auto eq = row.find('=');
    if (eq == std::string::npos || row.compare(0, 5, "lines") != 0 ||
        row.find_first_not_of(' ', 5) != eq) {
      continue;
    }
    try {
      out.cube_lines = std::stoll(row.substr(eq + 1));
      counted = out.cube_lines >= 0;
    } catch (const std::exception&) {
    }
  }
  if (!counted) throw InputError(header.string() + ": no 'lines = N' in the cube's header");
  std::vector<RecordedLine> lines = read_cube_line_times(run_dir / "cube_line_times.csv");
  if (static_cast<std::int64_t>(lines.size()) > out.cube_lines) {
    lines.resize(static_cast<std::size_t>(out.cube_lines));
  }
  const EventLog log = read_event_log((run_dir / "events.jsonl").string());
  out.lines = static_cast<std::int64_t>(lines.size());
  out.paused =
      write_cube_lines(run_dir / "cube_lines.csv", lines, x_states_in(log), x_counts_per_mm);
  return out;
}

}  // namespace lf::hw

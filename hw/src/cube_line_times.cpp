#include "lf/hw/cube_line_times.h"

#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "lf/core/input_error.h"
#include "lf/log/event_format.h"

namespace lf::hw {
namespace {

constexpr const char* kHeader = "line,frame_id,camera_time_ns,t_s";

template <typename T>
bool parse_field(const std::string& text, T& value) {
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, value);
  return r.ec == std::errc() && r.ptr == end;
}

}  // namespace

CubeLineTimesJournal::CubeLineTimesJournal(const std::filesystem::path& path)
    : path_(path), out_(path, std::ios::binary | std::ios::trunc) {
  out_ << kHeader << '\n';
  flush();
}

void CubeLineTimesJournal::append(const RecordedLine& line) {
  out_ << lines_++ << ',' << line.frame_id << ',' << line.camera_time_ns << ','
       << format_number(to_seconds(line.received)) << '\n';
}

void CubeLineTimesJournal::flush() {
  out_.flush();
  if (!out_) throw std::runtime_error(path_.string() + ": write failed");
}

std::vector<RecordedLine> read_cube_line_times(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open the camera's line journal");
  std::ostringstream all;
  all << in.rdbuf();
  const std::string text = all.str();
  const auto where = [&](std::size_t line_no) {
    return path.string() + ":" + std::to_string(line_no) + ": ";
  };
  std::vector<RecordedLine> lines;
  std::size_t start = 0, line_no = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    ++line_no;
    if (end == std::string::npos) break;  // the last row, cut short when the program died
    const std::string row = text.substr(start, end - start);
    start = end + 1;
    if (line_no == 1) {
      if (row != kHeader) throw InputError(where(1) + "expected the header '" + kHeader + "'");
      continue;
    }
    std::string field[4];
    std::size_t from = 0;
    for (int k = 0; k < 4; ++k) {
      const std::size_t comma = k < 3 ? row.find(',', from) : row.size();
      if (comma == std::string::npos) throw InputError(where(line_no) + "expected 4 fields");
      field[k] = row.substr(from, comma - from);
      from = comma + 1;
    }
    std::int64_t index = 0;
    RecordedLine l;
    double t_s = 0.0;
    if (!parse_field(field[0], index) || index != static_cast<std::int64_t>(lines.size())) {
      throw InputError(where(line_no) + "line: expected " + std::to_string(lines.size()) +
                       ", read '" + field[0] + "'");
    }
    if (!parse_field(field[1], l.frame_id)) {
      throw InputError(where(line_no) + "frame_id: expected a whole number, read '" + field[1] +
                       "'");
    }
    if (!parse_field(field[2], l.camera_time_ns)) {
      throw InputError(where(line_no) + "camera_time_ns: expected a whole number, read '" +
                       field[2] + "'");
    }
    if (!parse_field(field[3], t_s) || !std::isfinite(t_s)) {
      throw InputError(where(line_no) + "t_s: expected seconds, read '" + field[3] + "'");
    }
    l.received = time_from_seconds(t_s);
    lines.push_back(l);
  }
  if (line_no == 0) throw InputError(where(1) + "empty: expected the header '" + kHeader + "'");
  return lines;
}

}  // namespace lf::hw

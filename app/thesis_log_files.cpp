#include "thesis_log_files.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <type_traits>

#include "lf/core/input_error.h"
#include "lf/core/thesis_log_replay.h"
#include "lf/io/ild1302.h"

namespace lf::app {
namespace {

namespace fs = std::filesystem;

struct CsvRow {
  int line = 0;  ///< 1-based line in the file
  std::map<std::string, std::string> fields;
};

/// Fields of one line; quoted fields may hold commas and doubled quotes.
std::vector<std::string> split_line(const std::string& line, const std::string& where) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        out.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        out.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else if (c != '\r') {
      out.back() += c;
    }
  }
  if (quoted) throw InputError(where + ": unterminated quoted field");
  return out;
}

std::vector<CsvRow> read_csv(const fs::path& path, const std::vector<std::string>& required) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot open");
  std::string text;
  if (!std::getline(in, text)) throw InputError(path.string() + ":1: empty file (no header)");
  // A spreadsheet's UTF-8 byte order mark is not part of the first column's name.
  if (text.starts_with("\xEF\xBB\xBF")) text.erase(0, 3);
  const auto header = split_line(text, path.string() + ":1");
  for (const auto& col : required) {
    if (std::find(header.begin(), header.end(), col) == header.end()) {
      throw InputError(path.string() + ":1: missing column '" + col + "'");
    }
  }
  std::vector<CsvRow> rows;
  for (int line = 2; std::getline(in, text); ++line) {
    if (text.empty() || text == "\r") continue;
    const std::string where = path.string() + ":" + std::to_string(line);
    const auto f = split_line(text, where);
    if (f.size() != header.size()) {
      throw InputError(where + ": " + std::to_string(f.size()) + " fields, the header has " +
                       std::to_string(header.size()));
    }
    CsvRow row{line, {}};
    for (std::size_t i = 0; i < f.size(); ++i) row.fields[header[i]] = f[i];
    rows.push_back(std::move(row));
  }
  return rows;
}

std::string where(const fs::path& path, const CsvRow& row, const std::string& col) {
  return path.string() + ":" + std::to_string(row.line) + ": " + col;
}

template <typename T>
std::optional<T> optional_number(const fs::path& path, const CsvRow& row, const std::string& col) {
  const std::string& s = row.fields.at(col);
  if (s.empty()) return std::nullopt;
  T v{};
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  bool ok = r.ec == std::errc() && r.ptr == s.data() + s.size();
  if constexpr (std::is_floating_point_v<T>) ok = ok && std::isfinite(v);
  if (!ok) throw InputError(where(path, row, col) + ": '" + s + "' is not a number");
  return v;
}

template <typename T>
T number(const fs::path& path, const CsvRow& row, const std::string& col) {
  const auto v = optional_number<T>(path, row, col);
  if (!v) throw InputError(where(path, row, col) + ": empty");
  return *v;
}

/// v unless it lies outside [lo, hi]; `why` says where the range comes from.
template <typename T>
T in_range(const fs::path& path, const CsvRow& row, const std::string& col, T v, double lo,
           double hi, const std::string& why) {
  if (!(static_cast<double>(v) >= lo && static_cast<double>(v) <= hi)) {
    std::ostringstream os;
    os.precision(12);
    os << where(path, row, col) << ": " << v << " is out of range, must be " << lo << " to " << hi
       << " (" << why << ")";
    throw InputError(os.str());
  }
  return v;
}

template <typename T>
std::optional<T> in_range(const fs::path& path, const CsvRow& row, const std::string& col,
                          std::optional<T> v, double lo, double hi, const std::string& why) {
  if (v) in_range(path, row, col, *v, lo, hi, why);
  return v;
}

/// Rows numbered 1, 2, ... in file order, as the README says they are.
void check_index(const fs::path& path, const CsvRow& row, int index, int previous) {
  if (index != previous + 1) {
    throw InputError(where(path, row, "index") + ": " + std::to_string(index) + " after " +
                     std::to_string(previous) + " (rows are numbered 1, 2, ... in log order)");
  }
}

fs::path sibling(const fs::path& prefix, const std::string& suffix) {
  return prefix.parent_path() / (prefix.filename().string() + suffix);
}

/// The run's name, object and speed from <dir>/<object>_<speed>.
ThesisRunLog run_named(const fs::path& prefix) {
  ThesisRunLog log;
  log.name = prefix.filename().string();
  const auto us = log.name.rfind('_');
  log.object = us == std::string::npos ? log.name : log.name.substr(0, us);
  log.speed = us == std::string::npos ? "" : log.name.substr(us + 1);
  if (log.speed != "normal" && log.speed != "high") {
    throw InputError(prefix.string() + ": a thesis run is named <object>_normal or <object>_high");
  }
  return log;
}

/// The printed distance is the raw count's, to cout's 6 significant digits.
void check_printed_distance(const fs::path& cal, const CsvRow& row, const ThesisCalibrationRow& r) {
  const double from_raw = thesis_sensor_distance_mm(r.raw_count);
  const double half_digit = 0.5 * std::pow(10.0, std::floor(std::log10(from_raw)) - 5);
  if (!(std::abs(r.displacement_mm - from_raw) <= half_digit * (1 + 1e-9))) {
    std::ostringstream os;
    os.precision(9);
    os << where(cal, row, "displacement_mm") << ": " << r.displacement_mm
       << " is not the distance of raw_count " << r.raw_count << " (" << from_raw
       << " mm, printed to 6 digits)";
    throw InputError(os.str());
  }
}

ThesisCalibrationRow calibration_row(const fs::path& cal, const CsvRow& row, int previous_index) {
  ThesisCalibrationRow r;
  r.index = number<int>(cal, row, "index");
  check_index(cal, row, r.index, previous_index);
  r.displacement_mm = number<double>(cal, row, "displacement_mm");
  // The Standa controller counts steps from 0 in a signed 32-bit register; the positions
  // start at 1000000 (docs/rig.md).
  r.zstage_steps =
      in_range(cal, row, "zstage_steps", number<std::int64_t>(cal, row, "zstage_steps"), 0,
               2147483647.0, "a Z stage position in steps");
  r.raw_count = in_range(cal, row, "raw_count", number<int>(cal, row, "raw_count"),
                         ild1302::kRawMin, ild1302::kRawMax, "the sensor's valid 12-bit counts");
  check_printed_distance(cal, row, r);
  r.flag = row.fields.at("flag");
  return r;
}

std::vector<ThesisCalibrationRow> read_calibration_rows(const fs::path& cal) {
  std::vector<ThesisCalibrationRow> rows;
  for (const auto& row :
       read_csv(cal, {"index", "displacement_mm", "zstage_steps", "raw_count", "flag"})) {
    rows.push_back(calibration_row(cal, row, rows.empty() ? 0 : rows.back().index));
  }
  return rows;
}

ThesisRefocusRow refocus_row(const fs::path& ref, const CsvRow& row, int previous_index) {
  ThesisRefocusRow r;
  r.index = number<int>(ref, row, "index");
  check_index(ref, row, r.index, previous_index);
  // The X stage's 490 mm travel; the Z stage's 100 mm (docs/rig.md).
  r.x_mm = in_range(ref, row, "x_mm", optional_number<double>(ref, row, "x_mm"), -490, 490,
                    "a scan position on the X stage's 490 mm travel");
  r.adjust_mm = in_range(ref, row, "adjust_mm", optional_number<double>(ref, row, "adjust_mm"),
                         -100, 100, "an adjustment on the Z stage's 100 mm travel");
  // V = int(0.75 * tv): the speed the program sent, a count of steps per second
  // (docs/thesis-method.md).
  r.velocity = in_range(ref, row, "velocity", optional_number<std::int64_t>(ref, row, "velocity"),
                        0, 1e6, "a printed stage speed");
  r.flag = row.fields.at("flag");
  // Without the audit: clean rows only (fixed rows may have used the law).
  r.testable = r.flag.empty() && r.adjust_mm && r.velocity;
  return r;
}

std::vector<ThesisRefocusRow> read_refocus_rows(const fs::path& ref) {
  std::vector<ThesisRefocusRow> rows;
  for (const auto& row : read_csv(ref, {"index", "x_mm", "adjust_mm", "velocity", "flag"})) {
    rows.push_back(refocus_row(ref, row, rows.empty() ? 0 : rows.back().index));
  }
  return rows;
}

/// The audit's verdict on each of this run's refocus rows, by index.
std::map<int, bool> audited_testable(const fs::path& audit, const std::string& run) {
  std::map<int, bool> testable;
  for (const auto& row : read_csv(audit, {"run", "index", "testable"})) {
    if (row.fields.at("run") != run) continue;
    const std::string& t = row.fields.at("testable");
    if (t != "True" && t != "False") {
      throw InputError(where(audit, row, "testable") + ": expected True or False, got '" + t + "'");
    }
    testable[number<int>(audit, row, "index")] = t == "True";
  }
  return testable;
}

/// An audit that names the run replaces the clean-rows guess; one that does not leaves it.
void apply_audit(const fs::path& audit, ThesisRunLog& log) {
  const std::map<int, bool> testable = audited_testable(audit, log.name);
  if (testable.empty()) return;
  for (auto& r : log.refocus) {
    const auto it = testable.find(r.index);
    r.testable = it != testable.end() && it->second && r.adjust_mm && r.velocity;
  }
  log.testable_from = "audit_refocus.csv";
}

void read_printed_z_steps_per_mm(const fs::path& summary, ThesisRunLog& log) {
  for (const auto& row : read_csv(summary, {"run", "printed_zsteps_per_mm"})) {
    if (row.fields.at("run") == log.name) {
      log.printed_z_steps_per_mm = in_range(
          summary, row, "printed_zsteps_per_mm", number<int>(summary, row, "printed_zsteps_per_mm"),
          1, 100000, "Z steps per mm, 1555 on the thesis's flat table");
    }
  }
}

/// Steps per mm need two readings; a run without refocus rows has nothing to replay.
void check_replayable(const ThesisRunLog& log, const fs::path& cal, const fs::path& ref) {
  if (log.calibration.size() < 2) {
    throw InputError(
        cal.string() + ": " +
        (log.calibration.empty() ? std::string("no rows") : std::string("a single row")) +
        ": the pre-run's Z steps per mm need at least two");
  }
  if (log.refocus.empty()) throw InputError(ref.string() + ": no rows (no refocus events)");
}

}  // namespace

bool is_thesis_run(const fs::path& prefix) {
  std::error_code ec;
  return fs::is_regular_file(sibling(prefix, "_calibration.csv"), ec);
}

std::vector<std::string> thesis_runs_in(const fs::path& dir) {
  std::vector<std::string> runs;
  std::error_code ec;
  const std::string suffix = "_calibration.csv";
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.size() > suffix.size() && name.ends_with(suffix) && !name.starts_with("audit")) {
      runs.push_back(name.substr(0, name.size() - suffix.size()));
    }
  }
  // By object, the normal-speed run first (the order they ran in and the README's).
  auto key = [](const std::string& run) {
    const auto us = run.rfind('_');
    const std::string speed = us == std::string::npos ? "" : run.substr(us + 1);
    return std::pair(run.substr(0, us), speed == "normal" ? 0 : speed == "high" ? 1 : 2);
  };
  std::sort(runs.begin(), runs.end(),
            [&](const std::string& a, const std::string& b) { return key(a) < key(b); });
  return runs;
}

ThesisRunLog read_thesis_run(const fs::path& prefix) {
  ThesisRunLog log = run_named(prefix);
  const fs::path calibration_csv = sibling(prefix, "_calibration.csv");
  const fs::path refocus_csv = sibling(prefix, "_refocus.csv");
  log.calibration = read_calibration_rows(calibration_csv);
  log.refocus = read_refocus_rows(refocus_csv);
  log.testable_from = "clean rows (no audit_refocus.csv)";
  const fs::path dir = prefix.parent_path();
  std::error_code ec;
  if (const fs::path audit = dir / "audit_refocus.csv"; fs::is_regular_file(audit, ec)) {
    apply_audit(audit, log);
  }
  if (const fs::path summary = dir / "summary.csv"; fs::is_regular_file(summary, ec)) {
    read_printed_z_steps_per_mm(summary, log);
  }
  check_replayable(log, calibration_csv, refocus_csv);
  return log;
}

}  // namespace lf::app

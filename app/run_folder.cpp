#include "run_folder.h"

#include <fcntl.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <set>
#include <stdexcept>
#include <system_error>

#include "lf/core/input_error.h"
#include "lf/log/atomic_file.h"

namespace lf::app {
namespace {

namespace fs = std::filesystem;

// Every file a scan's run folder can hold: the run's own (run_writer.cpp, scan_command.cpp,
// rig_scan.cpp, the rig camera's journal), the plots scripts/plot_run.py adds, and
// `rig cube-lines`' table.
const std::set<std::string>& scan_run_files() {
  static const std::set<std::string> files = {"config.yaml",
                                              "rig.yaml",
                                              "harness.yaml",
                                              "events.jsonl",
                                              "lines.csv",
                                              "refocus.csv",
                                              "prerun.yaml",
                                              "metrics.yaml",
                                              "cube.hdr",
                                              "cube.raw",
                                              "cube.hdr.tmp",
                                              "quicklook.png",
                                              "focus_band.png",
                                              "track.png",
                                              "defocus.png",
                                              "excerpt.png",
                                              "cube_line_times.csv",
                                              "cube_lines.csv"};
  return files;
}

std::string foreign_in_scan_run(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(fs::symlink_status(dir, ec))) return dir.filename().string();
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    // A scan's initial focus sweep keeps its own log there (config.yaml, events.jsonl).
    if (name == "focus" && entry.is_directory(ec) && !entry.is_symlink(ec)) {
      const std::string inner = foreign_in_scan_run(entry.path());
      if (!inner.empty()) return "focus/" + inner;
      continue;
    }
    if (entry.is_symlink(ec) || !entry.is_regular_file(ec) ||
        (!scan_run_files().count(name) && !is_atomic_temp_name(name))) {
      return name;
    }
  }
  if (ec) return "(unreadable: " + ec.message() + ")";
  return {};
}

// "a/" names the folder a; "a/." and "a/b/.." too.
fs::path normalised(const fs::path& p) {
  fs::path n = p.lexically_normal();
  if (n.has_filename() || !n.has_parent_path()) return n;
  return n.parent_path();
}

// Replacing the folder the program runs in, or one that holds it, would remove it under our feet.
bool holds_current_folder(const fs::path& p) {
  std::error_code ec;
  const fs::path target = fs::weakly_canonical(fs::absolute(p, ec), ec);
  const fs::path here = fs::current_path(ec);
  if (ec) return false;
  auto t = target.begin();
  for (auto h = here.begin(); t != target.end(); ++t, ++h) {
    if (h == here.end() || *t != *h) return false;
  }
  return true;
}

bool exists_at(const fs::path& p) {
  std::error_code ec;
  return fs::exists(fs::symlink_status(p, ec));
}

// May `p`, which exists, be replaced? Throws InputError naming it when not.
void check_replaceable(const fs::path& p, bool replace_previous, const OutputKind& kind,
                       const char* role) {
  std::error_code ec;
  if (!fs::is_directory(fs::symlink_status(p, ec))) {
    throw InputError(p.string() + ": exists and is not a folder; not replaced, even with --force");
  }
  if (!replace_previous) {
    throw InputError(p.string() + ": exists" + role +
                     "; choose another name, remove it, or pass --force to replace a previous " +
                     kind.what);
  }
  const std::string foreign = kind.foreign_entry(p);
  if (!foreign.empty()) {
    throw InputError(p.string() + ": exists and is not a " + kind.what + " of ours (it holds '" +
                     foreign + "'); not replaced, even with --force");
  }
}

bool starts_ends(const std::string& s, const std::string& head, const std::string& tail) {
  return s.size() >= head.size() + tail.size() && s.compare(0, head.size(), head) == 0 &&
         s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// compare_command.cpp writes the tables, scripts/plot_compare.py the plots.
std::string foreign_in_compare(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(fs::symlink_status(dir, ec))) return dir.filename().string();
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name == "runs" && entry.is_directory(ec) && !entry.is_symlink(ec)) {
      for (const auto& run : fs::directory_iterator(entry.path(), ec)) {
        const std::string inner = foreign_in_scan_run(run.path());
        if (!inner.empty()) return "runs/" + run.path().filename().string() + "/" + inner;
      }
      continue;
    }
    const bool ours = name == "compare.csv" || name == "compare.md" || name == "compare_bars.png" ||
                      starts_ends(name, "excerpts_", ".png") || is_atomic_temp_name(name);
    if (!ours || !entry.is_regular_file(ec)) return name;
  }
  if (ec) return "(unreadable: " + ec.message() + ")";
  return {};
}

}  // namespace

const OutputKind& scan_run_kind() {
  static const OutputKind kind{"run folder", foreign_in_scan_run};
  return kind;
}

const OutputKind& compare_kind() {
  static const OutputKind kind{"compare folder", foreign_in_compare};
  return kind;
}

fs::path first_free_name(const fs::path& path) {
  const fs::path base = normalised(path);
  auto free = [](const fs::path& p) {
    return !exists_at(p) && !exists_at(p.string() + ".partial");
  };
  if (free(base)) return base;
  for (int k = 2;; ++k) {
    const fs::path candidate = base.string() + "_" + std::to_string(k);
    if (free(candidate)) return candidate;
  }
}

RunFolder::RunFolder(fs::path final_path, bool replace_previous, const OutputKind& kind)
    : kind_(kind), replace_previous_(replace_previous) {
  if (final_path.empty()) throw InputError("--out: empty path; name the folder to write");
  final_ = normalised(final_path);
  work_ = final_.string() + ".partial";
  if (holds_current_folder(final_)) {
    throw InputError(final_path.string() +
                     ": is the current folder or holds it; name a new folder to write the " +
                     kind.what + " in");
  }
  if (exists_at(final_)) check_replaceable(final_, replace_previous, kind, "");
  if (exists_at(work_)) {
    check_replaceable(work_, replace_previous, kind, " (an unfinished run, kept for inspection)");
    std::error_code ec;
    fs::remove_all(work_, ec);
    if (ec) throw std::runtime_error(work_.string() + ": cannot remove: " + ec.message());
  }
  std::error_code ec;
  if (final_.has_parent_path()) fs::create_directories(final_.parent_path(), ec);
  if (!ec && !fs::create_directory(work_, ec) && !ec) {
    ec = std::make_error_code(std::errc::file_exists);
  }
  if (ec)
    throw std::runtime_error(work_.string() + ": cannot create the " + kind.what + ": " +
                             ec.message());
}

RunFolder::~RunFolder() = default;  // an uncommitted folder keeps its .partial name on purpose

void RunFolder::commit() {
  if (!exists_at(final_)) {
    std::error_code ec;
    fs::rename(work_, final_, ec);
    if (ec)
      throw std::runtime_error(final_.string() + ": cannot finish the " + kind_.what + ": " +
                               ec.message());
    return;
  }
  // The final name appeared or was there (--force): look again, it may have changed meanwhile.
  check_replaceable(final_, replace_previous_, kind_, "");
  // One atomic exchange: the final name holds the old folder, then the new one, never neither.
  if (::renameat2(AT_FDCWD, work_.c_str(), AT_FDCWD, final_.c_str(), RENAME_EXCHANGE) != 0) {
    throw std::runtime_error(final_.string() + ": cannot replace the previous " + kind_.what +
                             ": " + std::strerror(errno) + " (the new one is in " + work_.string() +
                             ")");
  }
  std::error_code ec;
  fs::remove_all(work_, ec);  // now the previous folder
  if (ec) {
    throw std::runtime_error(work_.string() + ": the previous " + kind_.what +
                             " was replaced but not removed: " + ec.message());
  }
}

}  // namespace lf::app

#pragma once
// A run folder is written under a temporary name and renamed when the run has finished, so a
// folder with the final name is always complete. A failed run leaves "<name>.partial".
//
// Nothing the user owns is ever removed. A final name (or its .partial) that exists is refused
// unless the caller passes replace_previous (the --force option), and even then only a previous
// output of the same kind is replaced: a folder that holds nothing but the files such an output
// writes. A foreign file anywhere in it keeps the whole folder.
#include <filesystem>
#include <functional>
#include <string>

namespace lf::app {

/// Which folders a RunFolder may replace: the name of the kind, for messages, and a test that a
/// folder holds only what an output of that kind writes (the name of the first foreign entry,
/// or empty when there is none).
struct OutputKind {
  std::string what;  ///< "run folder", "compare folder" ...
  std::function<std::string(const std::filesystem::path&)> foreign_entry;
};

/// A scan's run folder (scan, rig scan, each run of compare): config.yaml, events.jsonl, lines.csv,
/// the cube, the plots ...
const OutputKind& scan_run_kind();

/// A compare's folder: compare.csv, compare.md, the plots, and runs/ holding run folders only.
const OutputKind& compare_kind();

/// `path`, or the first of path_2, path_3 ... whose folder and .partial are both free: a rerun
/// under a default name gets a new folder rather than replacing the last one.
std::filesystem::path first_free_name(const std::filesystem::path& path);

class RunFolder {
 public:
  /// Checks the target and creates <final>.partial. Throws lf::InputError (exit 2), naming the
  /// path, when it is empty, is the current folder or one of its parents, or exists and may not
  /// be replaced (see above).
  RunFolder(std::filesystem::path final_path, bool replace_previous,
            const OutputKind& kind = scan_run_kind());
  ~RunFolder();
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;

  std::filesystem::path file(const std::string& name) const { return work_ / name; }
  /// Moves the finished folder to its final name. Where a previous output of the same kind is
  /// there (replace_previous), the two are exchanged in one step and the old one removed, so the
  /// final name never points to a half-written or missing folder.
  void commit();
  const std::filesystem::path& final_path() const { return final_; }
  const std::filesystem::path& work_path() const { return work_; }

 private:
  std::filesystem::path final_;
  std::filesystem::path work_;
  const OutputKind& kind_;
  bool replace_previous_;
};

}  // namespace lf::app

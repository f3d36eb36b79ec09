#pragma once
// A run folder is written under a temporary name and renamed when the run has finished, so a
// folder with the final name is always complete. A failed run leaves "<name>.partial".
#include <filesystem>
#include <string>

namespace lf::app {

class RunFolder {
 public:
  /// Creates <final>.partial (removing a stale one).
  explicit RunFolder(std::filesystem::path final_path);
  ~RunFolder();
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;

  std::filesystem::path file(const std::string& name) const { return work_ / name; }
  /// Replaces any previous folder of the final name with this one.
  void commit();
  const std::filesystem::path& final_path() const { return final_; }
  const std::filesystem::path& work_path() const { return work_; }

 private:
  std::filesystem::path final_;
  std::filesystem::path work_;
  bool committed_ = false;
};

}  // namespace lf::app

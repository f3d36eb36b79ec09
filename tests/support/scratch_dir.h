#pragma once
// A fresh, empty directory for one test's files under the system's temporary directory. It is
// removed when the test's scope ends, also when an ASSERT returns early, so that repeated runs do
// not fill the temporary directory.
#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace lf::test {

class ScratchDir {
 public:
  // The pid keeps concurrent runs (two build trees, parallel ctest) out of each other's files.
  explicit ScratchDir(const std::string& name)
      : path_(std::filesystem::temp_directory_path() /
              ("lf_test_" + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ignored;  // a destructor must not throw; a leftover is only untidy
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  std::filesystem::path operator/(const std::string& file) const { return path_ / file; }

 private:
  std::filesystem::path path_;
};

}  // namespace lf::test

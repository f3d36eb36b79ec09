// `--plots` runs the scripts with the first Python that has matplotlib and numpy
// ($LINEFOCUS_PYTHON, else python3 on the PATH, else /usr/bin/python3), and where none has them
// the scan still succeeds with one line naming the missing module and the Debian package.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "run_cli.h"

namespace lf {
namespace {

namespace fs = std::filesystem;

bool debian_python_has_the_modules() {
  return std::system("/usr/bin/python3 -c 'import matplotlib, numpy' >/dev/null 2>&1") == 0;
}

// The lines of `text` that start with `prefix`.
int lines_starting_with(const std::string& text, const std::string& prefix) {
  int n = 0;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t end = text.find('\n', at);
    if (text.compare(at, prefix.size(), prefix) == 0) ++n;
    if (end == std::string::npos) break;
    at = end + 1;
  }
  return n;
}

class PlotPython : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(LF_BINARY_DIR) / "test-work" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "bin");
    // A python3 that runs but, without its site packages, imports neither module: what a
    // pyenv, conda or venv interpreter without Debian's packages looks like.
    const fs::path fake = dir_ / "bin" / "python3";
    std::ofstream(fake) << "#!/bin/sh\nexec /usr/bin/python3 -S \"$@\"\n";
    fs::permissions(fake, fs::perms::owner_all);
    fake_python_ = fake.string();
  }
  void TearDown() override {
    unsetenv("LINEFOCUS_PYTHON");
    if (!saved_path_.empty()) setenv("PATH", saved_path_.c_str(), 1);
  }
  test::CliResult scan_with_plots() {
    return test::run_linefocus(
        "scan '" + std::string(LF_SOURCE_DIR) + "/scenes/flat.yaml' --no-cube --plots --out run",
        dir_.string());
  }
  void put_fake_python_first_on_the_path() {
    saved_path_ = std::getenv("PATH") ? std::getenv("PATH") : "";
    setenv("PATH", ((dir_ / "bin").string() + ":/usr/bin:/bin").c_str(), 1);
  }
  fs::path dir_;
  std::string fake_python_;
  std::string saved_path_;
};

TEST_F(PlotPython, ANamedPythonWithoutTheModulesIsOneLineAndTheScanSucceeds) {
  if (!fs::exists("/usr/bin/python3")) GTEST_SKIP() << "no /usr/bin/python3";
  setenv("LINEFOCUS_PYTHON", fake_python_.c_str(), 1);
  const auto r = scan_with_plots();
  EXPECT_EQ(r.exit_code, 0) << r.stderr_text;
  EXPECT_EQ(lines_starting_with(r.stderr_text, "linefocus: no plots:"), 1) << r.stderr_text;
  EXPECT_NE(r.stderr_text.find("LINEFOCUS_PYTHON=" + fake_python_), std::string::npos)
      << r.stderr_text;
  EXPECT_NE(r.stderr_text.find("has no module matplotlib"), std::string::npos) << r.stderr_text;
  EXPECT_EQ(r.stderr_text.find("Traceback"), std::string::npos) << r.stderr_text;
  EXPECT_TRUE(fs::exists(dir_ / "run" / "metrics.yaml"));
  EXPECT_FALSE(fs::exists(dir_ / "run" / "track.png"));
}

TEST_F(PlotPython, ANamedPythonThatDoesNotRunIsSaid) {
  setenv("LINEFOCUS_PYTHON", (dir_ / "no-such-python").c_str(), 1);
  const auto r = scan_with_plots();
  EXPECT_EQ(r.exit_code, 0) << r.stderr_text;
  EXPECT_NE(r.stderr_text.find("does not run"), std::string::npos) << r.stderr_text;
  EXPECT_EQ(lines_starting_with(r.stderr_text, "linefocus: no plots:"), 1) << r.stderr_text;
}

TEST_F(PlotPython, APython3WithoutTheModulesOnThePathDoesNotHideDebians) {
  if (!debian_python_has_the_modules()) {
    GTEST_SKIP() << "/usr/bin/python3 lacks matplotlib or numpy (python3-matplotlib, -numpy)";
  }
  put_fake_python_first_on_the_path();
  const auto r = scan_with_plots();
  EXPECT_EQ(r.exit_code, 0) << r.stderr_text;
  EXPECT_EQ(r.stderr_text.find("no plots"), std::string::npos) << r.stderr_text;
  EXPECT_TRUE(fs::exists(dir_ / "run" / "track.png")) << r.stderr_text;
  EXPECT_TRUE(fs::exists(dir_ / "run" / "defocus.png")) << r.stderr_text;
}

TEST_F(PlotPython, WithoutTheModulesAnywhereTheLineNamesTheDebianPackage) {
  if (debian_python_has_the_modules()) {
    GTEST_SKIP() << "/usr/bin/python3 has matplotlib and numpy here";
  }
  put_fake_python_first_on_the_path();
  const auto r = scan_with_plots();
  EXPECT_EQ(r.exit_code, 0) << r.stderr_text;
  EXPECT_EQ(lines_starting_with(r.stderr_text, "linefocus: no plots:"), 1) << r.stderr_text;
  EXPECT_NE(r.stderr_text.find("sudo apt-get install python3"), std::string::npos) << r.stderr_text;
}

}  // namespace
}  // namespace lf

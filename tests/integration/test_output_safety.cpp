// Nothing the user owns is lost: --out never removes a foreign file, a rerun does not replace the
// last run, a failed write leaves no file under its final name, and a run killed at any moment
// leaves a cube whose header agrees with its data and logs made of whole records.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "run_cli.h"
#include "scratch_dir.h"

extern char** environ;

namespace lf {
namespace {

namespace fs = std::filesystem;

const std::string kLego = std::string(LF_SOURCE_DIR) + "/scenes/lego.yaml";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void put(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// Any temporary file the atomic writer leaves (".NAME.PID.tmp") or any .partial, anywhere below.
std::vector<std::string> leftovers(const fs::path& dir) {
  std::vector<std::string> found;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.ends_with(".tmp") || name.ends_with(".partial")) found.push_back(e.path().string());
  }
  return found;
}

test::CliResult scan(const std::string& args, const fs::path& dir) {
  return test::run_linefocus("scan " + kLego + " --no-cube " + args, dir.string());
}

TEST(OutputSafety, OutOnAFolderWithAForeignFileKeepsIt) {
  const test::ScratchDir dir("out_foreign");
  fs::create_directories(dir / "d");
  put(dir / "d" / "marker.txt", "x\n");
  for (const char* force : {"", " --force"}) {
    const auto r = scan(std::string("--out d") + force, dir / "");
    EXPECT_EQ(r.exit_code, 2) << force << r.stderr_text;
    EXPECT_NE(r.stderr_text.find("d: exists"), std::string::npos) << r.stderr_text;
    EXPECT_EQ(slurp(dir / "d" / "marker.txt"), "x\n") << force;
    EXPECT_EQ(entries(dir / "d"), std::vector<std::string>{"marker.txt"});
    EXPECT_FALSE(fs::exists(dir / "d.partial")) << force;
  }
  // A run folder of ours with one foreign file in it is not ours to remove either.
  ASSERT_EQ(scan("--out run", dir / "").exit_code, 0);
  put(dir / "run" / "notes.txt", "mine\n");
  const auto r = scan("--out run --force", dir / "");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.stderr_text.find("notes.txt"), std::string::npos) << r.stderr_text;
  EXPECT_EQ(slurp(dir / "run" / "notes.txt"), "mine\n");
  EXPECT_TRUE(fs::exists(dir / "run" / "lines.csv"));
}

TEST(OutputSafety, OutOnAFileOrTheCurrentFolderIsRefused) {
  const test::ScratchDir dir("out_file");
  fs::copy_file(kLego, dir / "lego.yaml");
  const std::string scene = slurp(dir / "lego.yaml");
  for (const char* out : {"lego.yaml", ".", "..", "./", "''"}) {
    for (const char* force : {"", " --force"}) {
      const auto r = test::run_linefocus(
          std::string("scan lego.yaml --no-cube --out ") + out + force, (dir / "").string());
      EXPECT_EQ(r.exit_code, 2) << out << force << ": " << r.stderr_text;
      EXPECT_EQ(slurp(dir / "lego.yaml"), scene) << out << force;
    }
  }
  // Only the scene and the captured output streams: nothing written, nothing removed.
  EXPECT_EQ(entries(dir / ""), (std::vector<std::string>{".stderr", ".stdout", "lego.yaml"}));
}

TEST(OutputSafety, TrailingSlashNamesTheFolderItself) {
  const test::ScratchDir dir("out_slash");
  ASSERT_EQ(scan("--out a/", dir / "").exit_code, 0);
  EXPECT_TRUE(fs::exists(dir / "a" / "events.jsonl"));
  EXPECT_FALSE(fs::exists(dir / "a" / ".partial"));
  const auto again = scan("--out a/", dir / "");
  EXPECT_EQ(again.exit_code, 2) << again.stderr_text;
  EXPECT_TRUE(fs::exists(dir / "a" / "events.jsonl"));
  EXPECT_TRUE(leftovers(dir / "").empty());
}

TEST(OutputSafety, ForceReplacesAPreviousRunFolderWhole) {
  const test::ScratchDir dir("out_force");
  ASSERT_EQ(scan("--seed 1 --out r", dir / "").exit_code, 0);
  ASSERT_EQ(scan("--seed 2 --out q", dir / "").exit_code, 0);
  const auto r = scan("--seed 2 --out r --force", dir / "");
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  // The replaced folder is the seed-2 run, file for file (an independent run of the same seed).
  for (const char* f : {"lines.csv", "events.jsonl", "metrics.yaml"}) {
    EXPECT_EQ(slurp(dir / "r" / f), slurp(dir / "q" / f)) << f;
  }
  EXPECT_TRUE(leftovers(dir / "").empty());
}

TEST(OutputSafety, RerunUnderTheDefaultNameGetsANewFolder) {
  const test::ScratchDir dir("out_default");
  ASSERT_EQ(scan("--seed 1", dir / "").exit_code, 0);
  const fs::path first = dir / "runs" / "lego-thesis-normal-1";
  ASSERT_TRUE(fs::exists(first / "lines.csv"));
  put(first / "lines.csv", "kept\n");  // what a rerun must not touch
  const auto r = scan("--seed 1", dir / "");
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  EXPECT_NE(r.stdout_text.find("runs/lego-thesis-normal-1_2"), std::string::npos) << r.stdout_text;
  EXPECT_EQ(slurp(first / "lines.csv"), "kept\n");
  EXPECT_TRUE(fs::exists(dir / "runs" / "lego-thesis-normal-1_2" / "lines.csv"));
}

TEST(OutputSafety, ComparePolicyIsTheSame) {
  const test::ScratchDir dir("out_compare");
  const std::string args = "compare " + kLego + " --controllers none --speeds normal";
  fs::create_directories(dir / "c");
  put(dir / "c" / "paper.tex", "draft\n");
  const auto foreign = test::run_linefocus(args + " --out c --force", (dir / "").string());
  EXPECT_EQ(foreign.exit_code, 2) << foreign.stderr_text;
  EXPECT_EQ(slurp(dir / "c" / "paper.tex"), "draft\n");
  ASSERT_EQ(test::run_linefocus(args + " --out d", (dir / "").string()).exit_code, 0);
  EXPECT_EQ(test::run_linefocus(args + " --out d", (dir / "").string()).exit_code, 2);
  const auto forced = test::run_linefocus(args + " --out d --force", (dir / "").string());
  EXPECT_EQ(forced.exit_code, 0) << forced.stderr_text;
  EXPECT_TRUE(fs::exists(dir / "d" / "compare.csv"));
  EXPECT_TRUE(fs::exists(dir / "d" / "runs" / "lego-none-normal-1" / "lines.csv"));
  EXPECT_TRUE(leftovers(dir / "").empty());
}

// Runs linefocus with no room to write files (RLIMIT_FSIZE 0, its signal ignored, so that every
// write to a file fails as on a full disk); its messages go through a pipe, which the limit does
// not touch.
test::CliResult run_on_full_disk(const std::string& args, const fs::path& dir) {
  const fs::path script = dir / ".full_disk.sh", log = dir / ".full_disk_log";
  put(script, "cd '" + dir.string() + "' || exit 99\n(trap '' XFSZ; ulimit -f 0; exec '" +
                  test::linefocus_binary() + "' " + args + ") 2>&1 | cat > '" + log.string() +
                  "'\nexit ${PIPESTATUS[0]}\n");
  const int status = std::system(("bash '" + script.string() + "'").c_str());
  test::CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.stderr_text = slurp(log);
  fs::remove(log);
  fs::remove(script);
  return r;
}

TEST(OutputSafety, AFullDiskLeavesNoFinalNameAndNoTemporaryFile) {
  const test::ScratchDir dir("out_full_disk");
  ASSERT_EQ(scan("--out run", dir / "").exit_code, 0);
  struct Case {
    std::string args;
    std::string output;  // must not exist afterwards
  };
  const std::vector<Case> cases = {
      {"replay run -o report.yaml", "report.yaml"},
      {"replay --to-scene run -o scene.yaml", "scene.yaml"},
      {"sweep " + kLego + " --vary controller.deadband_mm=0.5 --out sw", "sw/sweep.csv"},
      {"compare " + kLego + " --controllers none --speeds normal --out cmp", "cmp"},
      {"calibrate x-steps --calibration cal.yaml", "cal.yaml"},
      {"passive " + std::string(LF_SOURCE_DIR) + "/scenes/tilted_wood.yaml --out pas",
       "pas/passive.csv"},
      {"replay " + std::string(LF_SOURCE_DIR) + "/data/thesis-logs/stone_normal -o thesis.yaml",
       "thesis.yaml"},
  };
  for (const Case& c : cases) {
    const auto r = run_on_full_disk(c.args, dir / "");
    EXPECT_NE(r.exit_code, 0) << c.args << ": " << r.stderr_text;
    EXPECT_FALSE(fs::exists(dir / c.output)) << c.args << " left " << c.output;
    // The failure is the write's, said as such (EFBIG reads "File too large").
    EXPECT_NE(r.stderr_text.find("File too large"), std::string::npos)
        << c.args << ": " << r.stderr_text;
  }
  for (const auto& f : leftovers(dir / "")) {
    // A compare that could not write keeps its unfinished folder, as a failed scan does; no file
    // of the atomic writer may stay behind.
    EXPECT_FALSE(f.ends_with(".tmp")) << f;
  }
}

struct EnviHeader {
  long long samples = -1, lines = -1, bands = -1;
};

EnviHeader read_header(const fs::path& p) {
  EnviHeader h;
  std::istringstream in(slurp(p));
  for (std::string line; std::getline(in, line);) {
    auto value = [&](const char* key, long long& v) {
      const std::string k = std::string(key) + " = ";
      if (line.rfind(k, 0) == 0) v = std::stoll(line.substr(k.size()));
    };
    value("samples", h.samples);
    value("lines", h.lines);
    value("bands", h.bands);
  }
  return h;
}

// Every line of a text log is whole: it ends with a newline and, for CSV, has the header's
// number of fields; for JSON lines, it is an object.
void expect_whole_records(const fs::path& p, bool csv, const std::string& context) {
  const std::string text = slurp(p);
  if (text.empty()) return;
  EXPECT_EQ(text.back(), '\n') << context << ": " << p.filename() << " ends mid-record";
  std::istringstream in(text);
  std::string line;
  std::size_t fields = 0, row = 0;
  while (std::getline(in, line)) {
    const std::size_t commas = static_cast<std::size_t>(std::count(line.begin(), line.end(), ','));
    if (csv) {
      if (row == 0) fields = commas;
      EXPECT_EQ(commas, fields) << context << ": " << p.filename() << " row " << row;
    } else {
      EXPECT_TRUE(line.front() == '{' && line.back() == '}')
          << context << ": " << p.filename() << " record " << row;
    }
    ++row;
  }
}

pid_t spawn_linefocus(const std::vector<std::string>& args, const fs::path& dir) {
  std::vector<std::string> argv_text = {test::linefocus_binary()};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  const fs::path here = fs::current_path();
  fs::current_path(dir);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  fs::current_path(here);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

TEST(OutputSafety, ACubeScanKilledAtAnyMomentStaysConsistent) {
  const test::ScratchDir dir("kill_cube");
  // A small cube keeps each scan short; what is checked does not depend on its size.
  const std::vector<std::string> base = {
      "scan", kLego, "--speed", "high", "--set", "camera.bands=8", "--set", "camera.pixels=400"};
  auto args_for = [&](const std::string& out) {
    std::vector<std::string> a = base;
    a.insert(a.end(), {"--out", out});
    return a;
  };
  // One whole run gives the scan's duration, over which the kills are spread.
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t full = spawn_linefocus(args_for("full"), dir / "");
  ASSERT_GT(full, 0);
  int status = 0;
  waitpid(full, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  const double run_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "one whole scan took " << run_s << " s\n";

  std::mt19937 rng(20261225);
  std::uniform_real_distribution<double> when(0.05 * run_s, 0.95 * run_s);
  constexpr int kKills = 24;
  int with_cube_lines = 0;
  for (int k = 0; k < kKills; ++k) {
    const std::string out = std::string("k").append(std::to_string(k));  // GCC 12 warns on "k" +
    const pid_t pid = spawn_linefocus(args_for(out), dir / "");
    ASSERT_GT(pid, 0);
    std::this_thread::sleep_for(std::chrono::duration<double>(when(rng)));
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    const fs::path folder = dir / (out + ".partial");
    const std::string context = std::string("kill ").append(std::to_string(k));
    if (!fs::exists(folder / "cube.hdr")) continue;  // killed before the cube was opened
    const EnviHeader h = read_header(folder / "cube.hdr");
    ASSERT_GT(h.samples, 0) << context;
    ASSERT_EQ(h.bands, 8) << context;
    const auto line_bytes = static_cast<std::uintmax_t>(h.samples * h.bands * 2);
    const std::uintmax_t raw = fs::file_size(folder / "cube.raw");
    // The header's lines are all in the raw file; at most one line more (perhaps part of it).
    EXPECT_GE(raw, static_cast<std::uintmax_t>(h.lines) * line_bytes) << context;
    EXPECT_LE(raw, static_cast<std::uintmax_t>(h.lines + 1) * line_bytes) << context;
    expect_whole_records(folder / "lines.csv", true, context);
    expect_whole_records(folder / "events.jsonl", false, context);
    if (h.lines > 0) ++with_cube_lines;
  }
  // Most kills must land while the cube is being written, or the test has shown little.
  EXPECT_GE(with_cube_lines, kKills / 2);
}

}  // namespace
}  // namespace lf

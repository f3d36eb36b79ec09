// `linefocus rig --emulate` end to end: the program runs the digital twin behind the protocol
// emulators and the real drivers, so these tests drive the binary (no test target links both
// lf_sim and lf_hw). Scans are shortened (high speed, a 3 mm scan, a short pre-run Z move) to
// take seconds of wall clock.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "lf/hw/cube_line_times.h"
#include "lf/log/event_log_reader.h"

namespace {

namespace fs = std::filesystem;

const std::string kShort =
    " --speed high --set controller.scan_length_mm=3 --set controller.prerun_z_travel_counts=3000"
    " --set camera.bands=8 --calibration none";

struct Ran {
  int code = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path work(const std::string& name) {
  const fs::path dir = fs::path(LF_BINARY_DIR) / "test-work" / "rig" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

Ran run(const std::string& args, const fs::path& dir) {
  const std::string cmd = "cd '" + dir.string() + "' && '" + LF_LINEFOCUS_BIN + "' " + args +
                          " > out.txt 2> err.txt";
  const int status = std::system(cmd.c_str());
  Ran r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(dir / "out.txt");
  r.err = slurp(dir / "err.txt");
  return r;
}

std::string scene(const std::string& name) { return std::string(LF_SOURCE_DIR) + "/scenes/" + name; }

/// A value of harness.yaml's emulator section ("  key: value").
std::string emulator_value(const fs::path& harness, const std::string& key) {
  const std::string text = slurp(harness);
  std::smatch m;
  if (std::regex_search(text, m, std::regex("\\n  " + key + ": ([^\\n]*)"))) return m[1];
  return "";
}

int header_int(const std::string& hdr, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(hdr, m, std::regex("\\n" + key + " = ([0-9]+)"))) return -1;
  return std::stoi(m[1]);
}

TEST(RigEmulate, ScanCompletesWritesTheRunFolderAndReplays) {
  const fs::path dir = work("scan");
  const Ran r = run("rig --emulate scan " + scene("lego.yaml") + kShort + " --out run", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("in DOF"), std::string::npos) << r.out;
  for (const char* f : {"config.yaml", "rig.yaml", "events.jsonl", "lines.csv", "refocus.csv",
                        "prerun.yaml", "metrics.yaml", "harness.yaml", "cube.hdr", "cube.raw"}) {
    EXPECT_TRUE(fs::exists(dir / "run" / f)) << f;
  }
  EXPECT_EQ(emulator_value(dir / "run" / "harness.yaml", "z_moves_outside_safe_range"), "0");
  EXPECT_EQ(emulator_value(dir / "run" / "harness.yaml", "z_moving_at_end"), "false");
  // A scan within the X travel commands nothing the safe range has to clamp (the thesis's
  // 400000-count scan move would be clamped, with a warning, at every scan).
  EXPECT_EQ(r.err.find("outside the safe range"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(dir / "run" / "harness.yaml").find("outside the safe range"), std::string::npos);
  // The controller worked inside the rig's safe Z range (the thesis rig's 1000000 +- 45 mm x
  // 1561 counts/mm, narrower than its own default travel of +- 50 mm), as config.yaml records.
  const std::string config = slurp(dir / "run" / "config.yaml");
  for (const auto& [key, counts] : {std::pair{"z_low_counts: ", 1000000 - 45 * 1561},
                                    std::pair{"z_high_counts: ", 1000000 + 45 * 1561}}) {
    EXPECT_NE(config.find(key + std::to_string(counts)), std::string::npos) << key;
  }
  // The run replays through a fresh controller with identical outputs.
  const Ran replay = run("replay run", dir);
  EXPECT_EQ(replay.code, 0) << replay.err;
  EXPECT_NE(replay.out.find("outputs identical"), std::string::npos) << replay.out;
  EXPECT_EQ(replay.out.find("differ"), std::string::npos) << replay.out;
}

TEST(RigEmulate, UnpluggedLaserMidScanStopsZAndKeepsEverythingBefore) {
  const fs::path dir = work("unplug");
  const Ran r = run("rig --emulate scan " + scene("lego.yaml") + kShort +
                        " --set controller.scan_length_mm=20 --fault laser-unplug:1 --out run",
                    dir);
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("rig scan stopped: laser"), std::string::npos) << r.err;
  const fs::path partial = dir / "run.partial";
  ASSERT_TRUE(fs::exists(partial));
  EXPECT_FALSE(fs::exists(dir / "run"));
  // Z got a stop and is at rest.
  EXPECT_NE(emulator_value(partial / "harness.yaml", "z_stops"), "0");
  EXPECT_EQ(emulator_value(partial / "harness.yaml", "z_moving_at_end"), "false");
  EXPECT_EQ(emulator_value(partial / "harness.yaml", "x_moving_at_end"), "false");
  // The log reads back whole; the lines before the fault are there, and the cube holds
  // exactly that many whole lines.
  const lf::EventLog log = lf::read_event_log((partial / "events.jsonl").string());
  EXPECT_GT(log.records.size(), 100u);
  EXPECT_FALSE(log.truncated_final_record);
  const std::string csv = slurp(partial / "lines.csv");
  const auto rows = std::count(csv.begin(), csv.end(), '\n') - 1;
  EXPECT_GT(rows, 10);
  const std::string hdr = slurp(partial / "cube.hdr");
  const int samples = header_int(hdr, "samples"), bands = header_int(hdr, "bands");
  ASSERT_GT(samples, 0);
  ASSERT_GT(bands, 0);
  const auto line_bytes = static_cast<std::uintmax_t>(samples) * static_cast<std::uintmax_t>(bands) * 2;
  EXPECT_EQ(fs::file_size(partial / "cube.raw"), line_bytes * static_cast<std::uintmax_t>(rows));
}

TEST(RigEmulate, TheLinesOverGroundAlreadyScannedAreTheOnesTheLoggedXPositionsFlag) {
  // On real ports the camera's cube has no ground truth: cube_lines.csv flags the lines over
  // ground already scanned (X standing, backing up, running up again) from the X positions in
  // events.jsonl and each line's arrival time in the camera's journal. Here the twin's own record
  // (lines.csv 'paused') checks that rule on a pause before the first lego step: its line times
  // become the journal of a camera that recorded every line, and 'rig cube-lines' flags them.
  const fs::path dir = work("pause");
  const Ran r = run("rig --emulate scan " + scene("lego.yaml") + kShort +
                        " --no-cube --controller pause-and-adjust"
                        " --set controller.scan_length_mm=22 --out run",
                    dir);
  ASSERT_EQ(r.code, 0) << r.err;
  std::vector<lf::Time> times;
  std::vector<bool> twin_paused;
  std::istringstream csv(slurp(dir / "run" / "lines.csv"));
  std::string row;
  std::getline(csv, row);
  ASSERT_EQ(row.substr(0, 5), "line,");
  ASSERT_EQ(row.substr(row.size() - 7), ",paused");
  while (std::getline(csv, row)) {
    const std::size_t t0 = row.find(',') + 1;
    times.push_back(lf::time_from_seconds(std::stod(row.substr(t0, row.find(',', t0) - t0))));
    twin_paused.push_back(row.back() == '1');
  }
  {
    lf::hw::CubeLineTimesJournal journal(dir / "run" / "cube_line_times.csv");
    for (std::size_t i = 0; i < times.size(); ++i) journal.append({i, 0, times[i]});
    journal.flush();
    std::ofstream(dir / "run" / "cube.hdr") << "ENVI\nlines = " << times.size() << "\n";
  }
  const Ran rebuilt = run("rig cube-lines run", dir);
  ASSERT_EQ(rebuilt.code, 0) << rebuilt.err;
  EXPECT_NE(rebuilt.out.find(std::to_string(times.size()) + " lines"), std::string::npos)
      << rebuilt.out;
  struct Flag {
    double x_counts = 0.0;
    bool repeat = false;
  };
  std::vector<Flag> flagged;
  std::istringstream cube_lines(slurp(dir / "run" / "cube_lines.csv"));
  std::getline(cube_lines, row);
  ASSERT_EQ(row, "line,frame_id,camera_time_ns,t_s,x_counts,x_mm,paused");
  while (std::getline(cube_lines, row)) {
    std::vector<std::string> f;
    std::istringstream fields(row);
    for (std::string v; std::getline(fields, v, ',');) f.push_back(v);
    ASSERT_EQ(f.size(), 7u) << row;
    flagged.push_back({std::stod(f[4]), f[6] == "1"});
  }
  ASSERT_EQ(flagged.size(), times.size());
  // X's samples and the lines' arrival are stamped on the host's clock, which lags by a
  // millisecond or so on a busy machine, and at high speed X moves 40 counts a line: the line
  // next to where the twin's marks begin or end may go either way, once at each end of the stop.
  // Any other line flagged is a fault of the rule.
  const auto next_to_twin_mark = [&](std::size_t i) {
    return (i > 0 && twin_paused[i - 1]) || (i + 1 < times.size() && twin_paused[i + 1]);
  };
  std::int64_t twin = 0, found = 0, wrong = 0, at_mark_ends = 0;
  std::ostringstream wrong_lines;
  for (std::size_t i = 0; i < times.size(); ++i) {
    twin += twin_paused[i] ? 1 : 0;
    found += flagged[i].repeat ? 1 : 0;
    if (!flagged[i].repeat || twin_paused[i]) continue;
    ++(next_to_twin_mark(i) ? at_mark_ends : wrong);
    wrong_lines << " line " << i << " at " << lf::to_seconds(times[i]) << " s, x "
                << flagged[i].x_counts << " counts, twin/rule flags around it:";
    for (std::size_t k = i > 2 ? i - 2 : 0; k < std::min(times.size(), i + 3); ++k)
      wrong_lines << ' ' << twin_paused[k] << '/' << flagged[k].repeat;
  }
  ASSERT_GT(twin, 100) << "no pause in this scan";
  EXPECT_EQ(wrong, 0) << wrong_lines.str();
  EXPECT_LE(at_mark_ends, 2) << wrong_lines.str();
  // X is sampled every 100 ms tick and lines come every 10 ms: the tick around the stop and the
  // one around the start are not flagged, at most 20 lines.
  EXPECT_GE(found, twin - 20) << found << " of " << twin;
  // A run the program did not survive: the log's last record cut short, the cube's header as
  // last rewritten, fewer lines than the journal has.
  const std::string events = slurp(dir / "run" / "events.jsonl");
  std::ofstream(dir / "run" / "events.jsonl", std::ios::trunc)
      << events.substr(0, events.size() - 30);
  std::ofstream(dir / "run" / "cube.hdr") << "ENVI\nlines = " << times.size() - 5 << "\n";
  const Ran died = run("rig cube-lines run", dir);
  ASSERT_EQ(died.code, 0) << died.err;
  EXPECT_NE(died.out.find(std::to_string(times.size() - 5) + " lines"), std::string::npos)
      << died.out;
  const std::string rows = slurp(dir / "run" / "cube_lines.csv");
  EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), static_cast<long>(times.size() - 5 + 1));
  // Without a folder, or with one that is not a run's: a one-line error, exit code 2.
  EXPECT_EQ(run("rig cube-lines", dir).code, 2);
  const Ran missing = run("rig cube-lines no-such-run", dir);
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("no-such-run: no such run folder"), std::string::npos) << missing.err;
}

TEST(RigEmulate, StageLimitSwitchStopsTheScan) {
  const fs::path dir = work("limit");
  const Ran r = run("rig --emulate scan " + scene("lego.yaml") + kShort +
                        " --no-cube --set controller.scan_length_mm=20 --fault z-limit:0.5 --out run",
                    dir);
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("Z stage"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("limit switch"), std::string::npos) << r.err;
  EXPECT_EQ(emulator_value(dir / "run.partial" / "harness.yaml", "z_moving_at_end"), "false");
}

TEST(RigEmulate, JogMovesOneAxisAndPrintsThePosition) {
  const fs::path dir = work("jog");
  const Ran r = run("rig --emulate jog z --by 1 --mm", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  // The thesis rig's Z: 1561 counts per mm from 1000000.
  EXPECT_NE(r.out.find("z: 1001561 counts"), std::string::npos) << r.out;
  const Ran outside = run("rig --emulate jog z --to 2000000", dir);
  EXPECT_EQ(outside.code, 2);
  EXPECT_NE(outside.err.find("z_safe_range"), std::string::npos) << outside.err;
}

TEST(RigFile, UnknownKeyIsAnErrorWithFileLineAndKey) {
  const fs::path dir = work("rigfile");
  std::ofstream(dir / "bad.yaml") << "laser:\n  port: /dev/null\nz:\n  speeed: 3\n";
  const Ran r = run("rig --config bad.yaml scan", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("bad.yaml:4: z.speeed: unknown key"), std::string::npos) << r.err;
  std::ofstream(dir / "range.yaml") << "z_safe_range:\n  min_counts: 900000\n";
  const Ran range = run("rig --config range.yaml scan", dir);
  EXPECT_EQ(range.code, 2);
  EXPECT_NE(range.err.find("z_safe_range"), std::string::npos) << range.err;
  const Ran example = run("rig --config " + std::string(LF_SOURCE_DIR) +
                              "/rig/thesis_rig.yaml --emulate jog x --by 100", dir);
  EXPECT_EQ(example.code, 0) << example.err;
}

TEST(RigFile, CameraKeysAreCheckedAndReachTheCameraBackend) {
  const fs::path dir = work("rigcamera");
  std::ofstream(dir / "webcam.yaml") << "camera:\n  type: webcam\n";
  const Ran bad = run("rig --config webcam.yaml scan", dir);
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("webcam.yaml:2: camera.type: 'webcam' is not one of aravis | none"),
            std::string::npos)
      << bad.err;
  std::ofstream(dir / "none.yaml") << "camera: none\n";
  const Ran none = run("rig --config none.yaml --emulate jog x --by 100", dir);
  EXPECT_EQ(none.code, 0) << none.err;
  // On real ports the camera is opened before any serial port: a missing one is named.
  std::ofstream(dir / "missing.yaml")
      << "camera:\n  type: aravis\n  device: \"Fake_no_such_camera\"\n";
  const Ran missing = run("rig --config missing.yaml scan", dir);
  EXPECT_NE(missing.code, 0);
#if LF_WITH_ARAVIS
  EXPECT_NE(missing.err.find("Fake_no_such_camera"), std::string::npos) << missing.err;
#else
  EXPECT_NE(missing.err.find("built without Aravis"), std::string::npos) << missing.err;
#endif
}

}  // namespace

namespace {

TEST(RigEmulate, CalibrateRunsTheProcedureThroughTheDriversSavesItAndTheLogReplays) {
  const fs::path dir = work("calibrate");
  const Ran r = run("rig --emulate calibrate laser-offset --calibration cal.yaml --logs logs", dir);
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  // The twin's 13.65 mm laser-to-FOV distance, found through the real-time loop as on the twin
  // (within the 0.05 mm the twin's calibration test allows).
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.out, m, std::regex("laser-to-FOV +([0-9.]+) \\+- ([0-9.]+) mm")))
      << r.out;
  EXPECT_NEAR(std::stod(m[1]), 13.65, 0.05) << r.out;
  const std::string file = slurp(dir / "cal.yaml");
  EXPECT_NE(file.find("laser_offset_mm:"), std::string::npos) << file;
  EXPECT_NE(file.find("laser_delay_s:"), std::string::npos) << file;
  // The log replays record for record.
  const std::string events = slurp(dir / "logs" / "laser-offset" / "events.jsonl");
  const auto records = std::count(events.begin(), events.end(), '\n');
  ASSERT_GT(records, 100);
  const Ran replay = run("replay logs/laser-offset", dir);
  ASSERT_EQ(replay.code, 0) << replay.out << replay.err;
  const std::string n = std::to_string(records);
  EXPECT_NE(replay.out.find(n + "/" + n + " outputs identical"), std::string::npos) << replay.out;
}

TEST(RigFile, CalibrateOnRealPortsAsksTheOperatorFirst) {
  const fs::path dir = work("calibrate-ask");
  // No terminal to answer on: refused before any port is opened, and the file is not touched.
  const Ran r = run("rig --config " + std::string(LF_SOURCE_DIR) +
                        "/rig/thesis_rig.yaml calibrate x-steps --calibration cal.yaml < /dev/null",
                    dir);
  EXPECT_EQ(r.code, 2) << r.out << r.err;
  EXPECT_NE(r.out.find("gauge block"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("no answer on the terminal (pass --yes"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "cal.yaml"));
}

}  // namespace

namespace {

TEST(RigEmulate, FocusSweepsThroughTheDriversWithTheCamerasWindowsAndReplays) {
  const fs::path dir = work("focus");
  // 1 mm above focus, a 4 mm sweep and 5 ms frames: seconds of wall clock.
  const Ran r = run("rig --emulate focus " + scene("flat.yaml") +
                        " --set rig.focus_offset_mm=1 --set camera.frame_period_s=0.005"
                        " --range-mm -2:2 --log sweep",
                    dir);
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  std::smatch m;
  ASSERT_TRUE(
      std::regex_search(r.out, m, std::regex("focal plane +([-+0-9.]+) mm from the surface")))
      << r.out;
  // As close as the twin's own sweep gets (InitialFocus: 0.2 mm).
  EXPECT_LE(std::abs(std::stod(m[1])), 0.2) << r.out;
  const std::string events = slurp(dir / "sweep" / "events.jsonl");
  const auto records = std::count(events.begin(), events.end(), '\n');
  const Ran replay = run("replay sweep", dir);
  ASSERT_EQ(replay.code, 0) << replay.out << replay.err;
  const std::string n = std::to_string(records);
  EXPECT_NE(replay.out.find(n + "/" + n + " outputs identical"), std::string::npos) << replay.out;
  // Real ports: refused, nothing opened.
  const Ran real =
      run("rig --config " + std::string(LF_SOURCE_DIR) + "/rig/thesis_rig.yaml focus", dir);
  EXPECT_EQ(real.code, 2);
  EXPECT_NE(real.err.find("use --emulate"), std::string::npos) << real.err;
}

}  // namespace

namespace {

TEST(RigEmulate, WhereReadsBothAxesInCountsAndMm) {
  const fs::path dir = work("where");
  const Ran r = run("rig --emulate where", dir);
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  // The twin's stages start at 1000000 counts: 1000000 / 631 and 1000000 / 1561 counts per mm.
  EXPECT_NE(r.out.find("x: 1000000 counts (1584.786 mm at 631 counts/mm), at rest, limit "
                       "switches open"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("z: 1000000 counts (640.615 mm at 1561 counts/mm)"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("z_safe_range 929755..1070245 counts"), std::string::npos) << r.out;
}

}  // namespace

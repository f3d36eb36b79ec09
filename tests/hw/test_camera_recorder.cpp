// CameraRecorder: the controller's camera start/stop drive a LineSource, every line ends up in
// the ENVI cube in order, dropped frames are counted, a failing camera ends only the recording.
#include <gtest/gtest.h>

#include <chrono>
#include <deque>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "envi_read_back.h"
#include "lf/core/input_error.h"
#include "lf/hw/camera_recorder.h"
#include "lf/hw/cube_line_times.h"
#include "scratch_dir.h"

namespace lf::hw {
namespace {

namespace fs = std::filesystem;

constexpr int kPixels = 5;
constexpr int kBands = 3;

std::uint16_t sample(int line, int band, int pixel) {
  return static_cast<std::uint16_t>(1000 * line + 10 * band + pixel);
}

/// Plays a script of grab results; every grab after the script times out.
class ScriptedSource final : public LineSource {
 public:
  explicit ScriptedSource(std::deque<GrabStatus> script, bool throw_at_end = false)
      : script_(std::move(script)), throw_at_end_(throw_at_end) {}
  int pixels() const override { return kPixels; }
  int bands() const override { return kBands; }
  void start() override {
    std::lock_guard lock(mutex_);
    ++starts_;
  }
  void stop() override {
    std::lock_guard lock(mutex_);
    ++stops_;
  }
  GrabStatus grab(Duration timeout, CameraLine& out) override {
    std::unique_lock lock(mutex_);
    if (script_.empty()) {
      exhausted_ = true;
      if (throw_at_end_) throw std::runtime_error("camera unplugged");
      lock.unlock();
      if (timeout > Duration::zero()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      return GrabStatus::kTimeout;
    }
    const GrabStatus status = script_.front();
    script_.pop_front();
    if (status == GrabStatus::kLine) {
      out.frame_id = static_cast<std::uint64_t>(next_line_);
      out.bil.resize(kPixels * kBands);
      for (int b = 0; b < kBands; ++b) {
        for (int p = 0; p < kPixels; ++p) out.bil[b * kPixels + p] = sample(next_line_, b, p);
      }
      ++next_line_;
    }
    return status;
  }
  bool exhausted() const {
    std::lock_guard lock(mutex_);
    return exhausted_;
  }
  int starts() const {
    std::lock_guard lock(mutex_);
    return starts_;
  }
  int stops() const {
    std::lock_guard lock(mutex_);
    return stops_;
  }

 private:
  mutable std::mutex mutex_;
  std::deque<GrabStatus> script_;
  bool throw_at_end_;
  bool exhausted_ = false;
  int next_line_ = 0;
  int starts_ = 0, stops_ = 0;
};

// A clock that moves 10 ms on at every reading: the stamps tell which reading each line got.
class SteppingClock {
 public:
  Time now() {
    std::lock_guard lock(mutex_);
    return Time(std::chrono::milliseconds(10 * ++readings_));
  }

 private:
  std::mutex mutex_;
  int readings_ = 0;
};

// Waits for the recorder's thread to reach the end of the script; a guard against a hang, not
// a timing requirement.
void wait_until_exhausted(const ScriptedSource& source) {
  for (int i = 0; i < 5000 && !source.exhausted(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ASSERT_TRUE(source.exhausted()) << "the recorder never consumed the script";
}

TEST(CameraRecorder, RecordsEveryLineInOrderAndCountsDroppedFrames) {
  const lf::test::ScratchDir dir("recorder_order");
  std::deque<GrabStatus> script;
  for (int i = 0; i < 7; ++i) {
    script.push_back(GrabStatus::kLine);
    if (i == 2) script.push_back(GrabStatus::kBadFrame);
    if (i == 4) script.push_back(GrabStatus::kTimeout);
  }
  ScriptedSource source(script);
  CameraRecorderStats stats;
  std::vector<RecordedLine> recorded;
  SteppingClock clock;
  {
    EnviWriter cube((dir / "cube").string(), kPixels, kBands, {500, 600, 700}, "recorder");
    CubeLineTimesJournal journal(dir / "cube_line_times.csv");
    CameraRecorder recorder(source, cube, journal, [&clock] { return clock.now(); });
    recorder.command(CameraCommand{CameraCommand::Kind::kStart}, Time{});
    recorder.command(CameraCommand{CameraCommand::Kind::kStart}, Time{});  // ignored
    wait_until_exhausted(source);
    recorder.command(CameraCommand{CameraCommand::Kind::kStop}, Time{});
    stats = recorder.stats();
    cube.finish();
  }
  recorded = read_cube_line_times(dir / "cube_line_times.csv");
  EXPECT_EQ(stats.lines, 7);
  // The journal: one stamp per line, read as it arrived (the dropped frame and the timeout take
  // none).
  ASSERT_EQ(recorded.size(), 7u);
  for (std::size_t l = 0; l < recorded.size(); ++l) {
    EXPECT_EQ(recorded[l].frame_id, l);
    EXPECT_EQ(recorded[l].received, Time(std::chrono::milliseconds(10 * (l + 1))));
  }
  EXPECT_EQ(stats.bad_frames, 1);
  EXPECT_FALSE(stats.error);
  EXPECT_EQ(source.starts(), 1);
  EXPECT_EQ(source.stops(), 1);

  const auto header = test::read_envi_header(dir / "cube.hdr");
  EXPECT_EQ(header.at("samples"), "5");
  EXPECT_EQ(header.at("bands"), "3");
  EXPECT_EQ(header.at("lines"), "7");
  const auto raw = test::read_envi_raw(dir / "cube.raw");
  ASSERT_EQ(raw.size(), 7u * kBands * kPixels);
  for (int l = 0; l < 7; ++l) {
    for (int b = 0; b < kBands; ++b) {
      for (int p = 0; p < kPixels; ++p) {
        ASSERT_EQ(raw[(l * kBands + b) * kPixels + p], sample(l, b, p))
            << "line " << l << " band " << b << " pixel " << p;
      }
    }
  }
}

TEST(CameraRecorder, AFailingCameraEndsTheRecordingWithItsReason) {
  const lf::test::ScratchDir dir("recorder_fail");
  ScriptedSource source({GrabStatus::kLine, GrabStatus::kLine}, /*throw_at_end=*/true);
  EnviWriter cube((dir / "cube").string(), kPixels, kBands, {500, 600, 700}, "");
  CubeLineTimesJournal journal(dir / "cube_line_times.csv");
  CameraRecorder recorder(source, cube, journal, [] { return Time{}; });
  recorder.command(CameraCommand{CameraCommand::Kind::kStart}, Time{});
  wait_until_exhausted(source);
  recorder.command(CameraCommand{CameraCommand::Kind::kStop}, Time{});
  const CameraRecorderStats stats = recorder.stats();
  EXPECT_EQ(stats.lines, 2);
  ASSERT_TRUE(stats.error);
  EXPECT_EQ(*stats.error, "camera unplugged");
  EXPECT_EQ(source.stops(), 1);  // acquisition is switched off even after the failure
  EXPECT_EQ(cube.lines(), 2);
  EXPECT_EQ(read_cube_line_times(dir / "cube_line_times.csv").size(), 2u);
}

TEST(CameraRecorder, TheJournalOnDiskCoversEveryLineTheCubesHeaderCounts) {
  // A program that dies mid-scan leaves the cube's header as last updated (after every line)
  // and the journal as last flushed: read while the recorder still runs, the journal must hold
  // at least as many lines as the header says.
  const lf::test::ScratchDir dir("recorder_journal");
  ScriptedSource source(std::deque<GrabStatus>(70, GrabStatus::kLine));
  EnviWriter cube((dir / "cube").string(), kPixels, kBands, {500, 600, 700}, "");
  CubeLineTimesJournal journal(dir / "cube_line_times.csv");
  SteppingClock clock;
  CameraRecorder recorder(source, cube, journal, [&clock] { return clock.now(); });
  recorder.command(CameraCommand{CameraCommand::Kind::kStart}, Time{});
  wait_until_exhausted(source);
  const auto header_lines = std::stoll(test::read_envi_header(dir / "cube.hdr").at("lines"));
  // The source is spent once the recorder has taken its last line: that one may still be on its
  // way to the disk.
  EXPECT_GE(header_lines, 69);
  EXPECT_LE(header_lines, 70);
  const auto on_disk = read_cube_line_times(dir / "cube_line_times.csv");
  EXPECT_GE(static_cast<std::int64_t>(on_disk.size()), header_lines);
  for (std::size_t l = 0; l < on_disk.size(); ++l) {
    EXPECT_EQ(on_disk[l].received, Time(std::chrono::milliseconds(10 * (l + 1)))) << l;
  }
  recorder.command(CameraCommand{CameraCommand::Kind::kStop}, Time{});
  EXPECT_EQ(read_cube_line_times(dir / "cube_line_times.csv").size(), 70u);
}

TEST(CubeLineTimes, ReadsBackWhatWasWrittenAndDropsARowCutShort) {
  const lf::test::ScratchDir dir("recorder_times");
  const fs::path path = dir / "cube_line_times.csv";
  {
    CubeLineTimesJournal journal(path);
    journal.append({7, 1000, Time(std::chrono::nanoseconds(123456789012))});
    journal.append({8, 2000, Time(std::chrono::nanoseconds(123466789013))});
    journal.flush();
  }
  std::ofstream(path, std::ios::app) << "2,9,30";  // the program died writing this row
  const auto lines = read_cube_line_times(path);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[1].frame_id, 8u);
  EXPECT_EQ(lines[1].camera_time_ns, 2000u);
  EXPECT_EQ(lines[1].received, Time(std::chrono::nanoseconds(123466789013)));
}

TEST(CubeLineTimes, AMalformedRowIsNamedByFileLineAndField) {
  const lf::test::ScratchDir dir("recorder_times-bad");
  const fs::path path = dir / "cube_line_times.csv";
  std::ofstream(path) << "line,frame_id,camera_time_ns,t_s\n0,1,2,0.5\n1,x,3,0.6\n";
  try {
    read_cube_line_times(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              path.string() + ":3: frame_id: expected a whole number, read 'x'");
  }
  std::ofstream(path) << "line,t_s\n";
  EXPECT_THROW(read_cube_line_times(path), InputError);
  EXPECT_THROW(read_cube_line_times(dir / "missing.csv"), InputError);
}

TEST(CameraRecorder, RejectsACubeOfAnotherSize) {
  const lf::test::ScratchDir dir("recorder_size");
  ScriptedSource source({});
  EnviWriter cube((dir / "cube").string(), kPixels + 1, kBands, {500, 600, 700}, "");
  CubeLineTimesJournal journal(dir / "cube_line_times.csv");
  EXPECT_THROW(CameraRecorder(source, cube, journal, [] { return Time{}; }), std::invalid_argument);
}

}  // namespace
}  // namespace lf::hw

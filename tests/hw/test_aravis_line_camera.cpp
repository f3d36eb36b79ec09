// The Aravis backend against Aravis's in-process fake GenICam camera ("Fake_1"). The expected
// pixel values are the fake camera's documented test pattern, a diagonal ramp (Aravis 0.8
// src/arvfakecamera.c, arv_fake_camera_diagonal_ramp): with gain 0 and a 10000 us exposure the
// scale factor 1 + gain + log10(exposure_us / 10000) is exactly 1, and
//   Mono16: value(x, y) = 256 * (x + y + frame_id) mod 65535
//   Mono8:  value(x, y) = (x + y + frame_id) mod 255
// where x is the column (spatial pixel), y the row (band) and frame_id the 16-bit frame counter
// (1..65535, 0 skipped). The cube is read back by hand and compared with that formula.
#include <gtest/gtest.h>

#if LF_WITH_ARAVIS

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <thread>

#include "envi_read_back.h"
#include "lf/hw/aravis_line_camera.h"
#include "lf/hw/camera_recorder.h"
#include "lf/hw/cube_line_times.h"
#include "lf/hw/realtime_clock.h"
#include "lf/log/envi_writer.h"
#include "scratch_dir.h"

namespace lf::hw {
namespace {

namespace fs = std::filesystem;

constexpr int kPixels = 48;
constexpr int kBands = 10;

AravisCameraConfig fake_config(CameraPixelFormat format) {
  AravisCameraConfig c;
  c.device_id = "Fake_1";
  c.pixels = kPixels;
  c.bands = kBands;
  c.pixel_format = format;
  c.line_rate_hz = 200.0;  // the fake's default is 25 frames/s
  c.exposure_us = 10000.0;  // makes the ramp's scale factor exactly 1
  return c;
}

std::uint16_t ramp16(std::uint64_t frame_id, int band, int pixel) {
  return static_cast<std::uint16_t>((256 * (static_cast<std::uint64_t>(pixel) + band + frame_id)) %
                                    65535);
}
std::uint16_t ramp8(std::uint64_t frame_id, int band, int pixel) {
  return static_cast<std::uint16_t>((static_cast<std::uint64_t>(pixel) + band + frame_id) % 255);
}
std::uint64_t next_frame_id(std::uint64_t id) { return id == 65535 ? 1 : id + 1; }

std::vector<CameraLine> grab_lines(AravisLineCamera& camera, std::size_t n) {
  std::vector<CameraLine> lines;
  CameraLine line;
  int empty_grabs = 0;
  camera.start();
  while (lines.size() < n && empty_grabs < 20) {  // 20 s without a frame: the fake is broken
    if (camera.grab(std::chrono::seconds(1), line) == GrabStatus::kLine) {
      lines.push_back(line);
    } else {
      ++empty_grabs;
    }
  }
  camera.stop();
  return lines;
}

std::vector<double> wavelengths_nm() {
  std::vector<double> w(kBands);
  for (int b = 0; b < kBands; ++b) w[b] = 400.0 + 60.0 * b;
  return w;
}

TEST(AravisLineCamera, OpensTheFakeCameraWithTheRequestedLayout) {
  AravisLineCamera camera(fake_config(CameraPixelFormat::kMono16));
  EXPECT_EQ(camera.pixels(), kPixels);
  EXPECT_EQ(camera.bands(), kBands);
  EXPECT_NE(camera.description().find("Fake"), std::string::npos) << camera.description();
}

TEST(AravisLineCamera, Mono16FramesAreTheFakeRampAndBecomeTheCube) {
  constexpr std::size_t kLines = 40;
  const lf::test::ScratchDir dir("aravis_mono16");
  AravisLineCamera camera(fake_config(CameraPixelFormat::kMono16));
  const std::vector<CameraLine> lines = grab_lines(camera, kLines);
  ASSERT_EQ(lines.size(), kLines);
  {
    EnviWriter cube((dir / "cube").string(), kPixels, kBands, wavelengths_nm(), "aravis fake");
    for (const auto& l : lines) cube.append_line(l.bil);
  }

  const auto header = test::read_envi_header(dir / "cube.hdr");
  EXPECT_EQ(header.at("samples"), std::to_string(kPixels));
  EXPECT_EQ(header.at("bands"), std::to_string(kBands));
  EXPECT_EQ(header.at("lines"), std::to_string(kLines));
  EXPECT_EQ(header.at("data type"), "12");
  EXPECT_EQ(header.at("interleave"), "bil");
  const auto raw = test::read_envi_raw(dir / "cube.raw");
  ASSERT_EQ(raw.size(), kLines * kBands * kPixels);

  std::uint16_t lo = 65535, hi = 0;
  for (std::size_t l = 0; l < kLines; ++l) {
    // A stream with enough buffers delivers every frame, in order.
    if (l > 0) {
      EXPECT_EQ(lines[l].frame_id, next_frame_id(lines[l - 1].frame_id)) << "line " << l;
    }
    for (int b = 0; b < kBands; ++b) {
      for (int p = 0; p < kPixels; ++p) {
        const std::uint16_t v = raw[(l * kBands + b) * kPixels + p];
        ASSERT_EQ(v, ramp16(lines[l].frame_id, b, p))
            << "line " << l << " band " << b << " pixel " << p << " frame " << lines[l].frame_id;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    }
  }
  EXPECT_GT(hi - lo, 256 * (kPixels + kBands - 2));  // a real ramp, not a constant frame
}

TEST(AravisLineCamera, Mono8IsWidenedWithoutScaling) {
  AravisLineCamera camera(fake_config(CameraPixelFormat::kMono8));
  const std::vector<CameraLine> lines = grab_lines(camera, 5);
  ASSERT_EQ(lines.size(), 5u);
  for (const auto& line : lines) {
    ASSERT_EQ(line.bil.size(), static_cast<std::size_t>(kPixels * kBands));
    for (int b = 0; b < kBands; ++b) {
      for (int p = 0; p < kPixels; ++p) {
        ASSERT_EQ(line.bil[b * kPixels + p], ramp8(line.frame_id, b, p))
            << "band " << b << " pixel " << p;
      }
    }
  }
}

TEST(AravisLineCamera, RecorderWritesConsecutiveFakeFramesToTheCube) {
  const lf::test::ScratchDir dir("aravis_recorder");
  AravisLineCamera camera(fake_config(CameraPixelFormat::kMono16));
  CameraRecorderStats stats;
  std::vector<RecordedLine> recorded;
  {
    EnviWriter cube((dir / "cube").string(), kPixels, kBands, wavelengths_nm(), "recorder");
    const RealtimeClock clock;
    CubeLineTimesJournal journal(dir / "cube_line_times.csv");
    CameraRecorder recorder(camera, cube, journal, [&clock] { return clock.now(); });
    recorder.command(CameraCommand{CameraCommand::Kind::kStart}, Time{});
    // Waits for a handful of lines; a guard against a hang, not a timing requirement.
    for (int i = 0; i < 2000 && recorder.stats().lines < 10; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    recorder.command(CameraCommand{CameraCommand::Kind::kStop}, Time{});
    stats = recorder.stats();
    cube.finish();
  }
  recorded = read_cube_line_times(dir / "cube_line_times.csv");
  ASSERT_FALSE(stats.error) << *stats.error;
  ASSERT_GE(stats.lines, 10);
  ASSERT_EQ(recorded.size(), static_cast<std::size_t>(stats.lines));
  EXPECT_EQ(stats.bad_frames, 0);
  const auto header = test::read_envi_header(dir / "cube.hdr");
  EXPECT_EQ(header.at("lines"), std::to_string(stats.lines));
  const auto raw = test::read_envi_raw(dir / "cube.raw");
  ASSERT_EQ(raw.size(), static_cast<std::size_t>(stats.lines) * kBands * kPixels);
  // The frame id is not in the cube: recover it from the first sample of each line (the ramp at
  // x = y = 0 is 256 * frame_id mod 65535), then the whole line must be that frame's ramp and
  // the ids must follow each other.
  std::uint64_t previous = 0;
  for (std::int64_t l = 0; l < stats.lines; ++l) {
    const std::size_t base = static_cast<std::size_t>(l) * kBands * kPixels;
    std::uint64_t id = 0;
    for (std::uint64_t candidate = 1; candidate <= 65535; ++candidate) {
      if (ramp16(candidate, 0, 0) == raw[base]) {
        id = candidate;
        break;
      }
    }
    ASSERT_NE(id, 0u) << "line " << l << " does not start like a ramp";
    // 256 * id mod 65535 repeats every 65535 / gcd(256, 65535) = 65535 ids: the id is unique.
    if (l > 0) {
      EXPECT_EQ(id, next_frame_id(previous)) << "line " << l;
      // Stamped as they arrived, in the cube's order.
      EXPECT_GE(recorded[static_cast<std::size_t>(l)].received,
                recorded[static_cast<std::size_t>(l) - 1].received)
          << "line " << l;
    }
    EXPECT_EQ(recorded[static_cast<std::size_t>(l)].frame_id, id) << "line " << l;
    previous = id;
    for (int b = 0; b < kBands; ++b) {
      for (int p = 0; p < kPixels; ++p) {
        ASSERT_EQ(raw[base + b * kPixels + p], ramp16(id, b, p))
            << "line " << l << " band " << b << " pixel " << p;
      }
    }
  }
}

TEST(AravisLineCamera, AnUnknownDeviceIsAnErrorNamingIt) {
  AravisCameraConfig c = fake_config(CameraPixelFormat::kMono16);
  c.device_id = "Fake_no_such_camera";
  try {
    AravisLineCamera camera(c);
    FAIL() << "opened a camera that does not exist";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("Fake_no_such_camera"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace lf::hw

#else

TEST(AravisLineCamera, NeedsAravis) {
  GTEST_SKIP() << "built without the Aravis camera backend (LF_WITH_ARAVIS=OFF): install "
                  "libaravis-dev and reconfigure to run the GenICam camera tests";
}

#endif

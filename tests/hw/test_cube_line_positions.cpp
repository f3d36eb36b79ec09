// cube_line_positions: each cube line's X position between the logged X samples, and which lines
// were taken over ground already scanned (X standing away from the scan's start, backing up,
// running up again), on hand-made timelines.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "lf/hw/cube_line_positions.h"
#include "lf/hw/cube_lines_csv.h"
#include "scratch_dir.h"

namespace lf::hw {
namespace {

Time at_ms(int ms) { return Time(std::chrono::milliseconds(ms)); }

AxisState x_sample(int ms, std::int64_t counts, bool moving) {
  AxisState s;
  s.axis = AxisId::kX;
  s.position_counts = counts;
  s.moving = moving;
  s.t_sample = at_ms(ms);
  return s;
}

TEST(CubeLinePositions, LinesBetweenTwoStillSamplesAwayFromTheStartAreFlagged) {
  // Still at the start (1000) until 1.2 s, moving, stopped at 975 from 1.5 to 1.7 s, moving on.
  const std::vector<AxisState> x{x_sample(1000, 1000, false), x_sample(1100, 1000, false),
                                 x_sample(1200, 1000, false), x_sample(1300, 990, true),
                                 x_sample(1400, 980, true),   x_sample(1500, 975, false),
                                 x_sample(1600, 975, false),  x_sample(1700, 975, false),
                                 x_sample(1800, 970, true),   x_sample(1900, 960, true)};
  const std::vector<Time> lines{at_ms(1050), at_ms(1150), at_ms(1250), at_ms(1350), at_ms(1450),
                                at_ms(1550), at_ms(1650), at_ms(1750), at_ms(1850), at_ms(1950)};
  const auto p = cube_line_positions(lines, x);
  ASSERT_EQ(p.size(), lines.size());
  // Half-way between samples: the mean of the two positions.
  const double expected_counts[] = {1000, 1000, 995, 985, 977.5, 975, 975, 972.5, 965, 960};
  // Only between two samples still at 975: a line next to a moving sample may have moved.
  const bool expected_repeat[] = {false, false, false, false, false,
                                  true,  true,  false, false, false};
  for (std::size_t i = 0; i < lines.size(); ++i) {
    EXPECT_DOUBLE_EQ(p[i].x_counts, expected_counts[i]) << "line " << i;
    EXPECT_EQ(p[i].repeat, expected_repeat[i]) << "line " << i;
  }
}

TEST(CubeLinePositions, LinesWhileXBacksUpAndRunsUpAgainAreFlaggedUntilItPassesTheStop) {
  // Forward to a stop at 975 (counts fall along the scan), back up to 985, forward again.
  const std::vector<AxisState> x{x_sample(1000, 1000, true), x_sample(1100, 975, false),
                                 x_sample(1200, 975, false), x_sample(1300, 985, true),
                                 x_sample(1400, 985, false), x_sample(1500, 985, false),
                                 x_sample(1600, 975, true),  x_sample(1700, 965, true)};
  const std::vector<Time> lines{at_ms(1050), at_ms(1090), at_ms(1150), at_ms(1250),
                                at_ms(1350), at_ms(1450), at_ms(1550), at_ms(1650)};
  const auto p = cube_line_positions(lines, x);
  ASSERT_EQ(p.size(), lines.size());
  const double expected_counts[] = {987.5, 977.5, 975, 980, 985, 985, 980, 970};
  // Forward to 977.5; 975 stood; going back (980), standing behind (985), running up over it
  // (980); then past the furthest line.
  const bool expected_repeat[] = {false, false, true, true, true, true, true, false};
  for (std::size_t i = 0; i < lines.size(); ++i) {
    EXPECT_DOUBLE_EQ(p[i].x_counts, expected_counts[i]) << "line " << i;
    EXPECT_EQ(p[i].repeat, expected_repeat[i]) << "line " << i;
  }
}

TEST(CubeLinePositions, InterpolatesByTimeAndHoldsTheEndsOutsideTheSamples) {
  const std::vector<AxisState> x{x_sample(100, 500, true), x_sample(200, 400, true)};
  const auto p = cube_line_positions({at_ms(50), at_ms(125), at_ms(190), at_ms(250)}, x);
  ASSERT_EQ(p.size(), 4u);
  EXPECT_DOUBLE_EQ(p[0].x_counts, 500);  // before the first sample
  EXPECT_DOUBLE_EQ(p[1].x_counts, 475);  // a quarter of the way
  EXPECT_DOUBLE_EQ(p[2].x_counts, 410);
  EXPECT_DOUBLE_EQ(p[3].x_counts, 400);  // after the last
  for (const auto& l : p) EXPECT_FALSE(l.repeat);
}

TEST(CubeLinePositions, WithoutXSamplesNoLineStood) {
  const auto p = cube_line_positions({at_ms(0), at_ms(10)}, {});
  ASSERT_EQ(p.size(), 2u);
  EXPECT_FALSE(p[0].repeat || p[1].repeat);
  EXPECT_EQ(p[0].x_counts, 0.0);
}

TEST(CubeLinesCsv, OneRowPerCubeLineWithItsPositionAlongTheScanAndThePausedFlag) {
  // The log as the harness writes it: X samples among other inputs.
  EventLog log;
  const AxisState x[] = {x_sample(0, 10000, true), x_sample(100, 9900, false),
                         x_sample(200, 9900, false), x_sample(300, 9800, true)};
  AxisState z = x_sample(50, 123, false);
  z.axis = AxisId::kZ;
  log.records.push_back({0, x[0], {}});
  log.records.push_back({1, z, {}});
  log.records.push_back({2, TimerTick{at_ms(60)}, {}});
  for (int i = 1; i < 4; ++i) log.records.push_back({static_cast<std::uint64_t>(i + 2), x[i], {}});
  const std::vector<AxisState> states = x_states_in(log);
  ASSERT_EQ(states.size(), 4u);  // Z and the tick are not X

  const std::vector<RecordedLine> lines{
      {7, 1000, at_ms(50)}, {8, 2000, at_ms(150)}, {9, 3000, at_ms(250)}};
  const lf::test::ScratchDir dir("cube_lines");
  const auto path = dir / "cube_lines.csv";
  // 50 counts per mm: the first line at 9950 counts, the second 50 counts on = 1 mm.
  EXPECT_EQ(write_cube_lines(path, lines, states, 50.0), 1);
  std::ifstream in(path);
  std::vector<std::string> rows;
  for (std::string row; std::getline(in, row);) rows.push_back(row);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0], "line,frame_id,camera_time_ns,t_s,x_counts,x_mm,paused");
  // line,frame_id,camera_time_ns,t_s,x_counts,x_mm,paused; t_s in seconds, to the bit.
  const auto fields = [](const std::string& row) {
    std::vector<std::string> f;
    std::stringstream ss(row);
    for (std::string v; std::getline(ss, v, ',');) f.push_back(v);
    return f;
  };
  const std::vector<std::vector<std::string>> expected{{"0", "7", "1000", "9950", "0", "0"},
                                                       {"1", "8", "2000", "9900", "1", "1"},
                                                       {"2", "9", "3000", "9850", "2", "0"}};
  for (std::size_t r = 0; r < expected.size(); ++r) {
    auto f = fields(rows[r + 1]);
    ASSERT_EQ(f.size(), 7u) << rows[r + 1];
    EXPECT_EQ(std::stod(f[3]), to_seconds(lines[r].received)) << rows[r + 1];
    f.erase(f.begin() + 3);
    EXPECT_EQ(f, expected[r]) << rows[r + 1];
  }
}

}  // namespace
}  // namespace lf::hw

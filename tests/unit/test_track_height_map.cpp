// The robust map of the track ahead, on readings whose right answer is worked out by hand.
#include <gtest/gtest.h>

#include "lf/core/track_height_map.h"

namespace lf {
namespace {

// The hand computations below use a 0.6 mm window (the edge window; the default is wider).
TrackMapParams params() {
  TrackMapParams p;
  p.half_window_mm = 0.6;
  return p;
}

TEST(TrackHeightMap, MedianIgnoresASingleFalseReading) {
  TrackHeightMap map(params());
  for (int i = 0; i <= 20; ++i) map.add_valid(0.2 * i, i == 5 ? 5000.0 : 1000.0);
  // Readings at 0.4..1.6 support s = 1.0; the 5000 at s = 1.0 is one of seven.
  EXPECT_DOUBLE_EQ(*map.z_counts_at(1.0), 1000.0);
  EXPECT_EQ(map.valid_readings(), 21);
}

TEST(TrackHeightMap, HampelDropsAnOutlierEvenWhereItIsTheMiddleValue) {
  TrackHeightMap map(params());
  // Four readings: 1000, 1000, 1010, 9000. Median 1005, MAD 5 -> limit 3 * max(7.4, 150) = 450:
  // the 9000 goes, and the median of 1000, 1000, 1010 is 1000.
  map.add_valid(0.0, 1000.0);
  map.add_valid(0.1, 1000.0);
  map.add_valid(0.2, 1010.0);
  map.add_valid(0.3, 9000.0);
  map.add_valid(5.0, 1000.0);  // maps beyond the four
  EXPECT_DOUBLE_EQ(*map.z_counts_at(0.15), 1000.0);
}

TEST(TrackHeightMap, ShortDropoutIsBridgedByAStraightLine) {
  TrackHeightMap map(params());
  map.add_valid(0.0, 1000.0);
  for (double s = 0.2; s < 3.0; s += 0.2) map.add_invalid(s);
  map.add_valid(3.0, 2000.0);
  map.add_valid(4.0, 2000.0);
  // No valid reading within 0.6 mm of 1.5: halfway between the two sides (3 mm <= bridge).
  EXPECT_NEAR(*map.z_counts_at(1.5), 1500.0, 1e-9);
  EXPECT_FALSE(map.in_gap(1.5));
  EXPECT_TRUE(map.gaps().empty());
}

TEST(TrackHeightMap, LongDropoutHoldsTheLastHeightAndIsReported) {
  TrackHeightMap map(params());
  map.add_valid(0.0, 1000.0);
  for (double s = 0.2; s < 5.2; s += 0.2) map.add_invalid(s);
  map.add_valid(5.2, 3000.0);
  map.add_valid(6.0, 3000.0);
  EXPECT_DOUBLE_EQ(*map.z_counts_at(2.5), 1000.0);
  EXPECT_TRUE(map.in_gap(2.5));
  ASSERT_EQ(map.gaps().size(), 1u);
  EXPECT_DOUBLE_EQ(map.gaps()[0].from_mm, 0.0);
  EXPECT_DOUBLE_EQ(map.gaps()[0].to_mm, 5.2);
}

TEST(TrackHeightMap, StretchWithoutAnyReadingTakesTheLowerSide) {
  TrackHeightMap map(params());
  // A step up: the table (1000 counts) up to 0, then the top (500 counts: higher, fewer counts)
  // from 2.0. The beam skipped 0-2 mm without a reading: what it hid is table.
  map.add_valid(-0.2, 1000.0);
  map.add_valid(0.0, 1000.0);
  map.add_valid(2.0, 500.0);
  map.add_valid(3.0, 500.0);
  EXPECT_DOUBLE_EQ(*map.z_counts_at(1.2), 1000.0);
}

TEST(TrackHeightMap, MapsUpToHalfAWindowBeforeTheNewestReading) {
  TrackHeightMap map(params());
  EXPECT_FALSE(map.mapped_until_mm());
  EXPECT_FALSE(map.z_counts_at(0.0));
  map.add_valid(0.0, 1000.0);
  map.add_valid(2.0, 1000.0);
  map.add_invalid(3.0);  // the spot went on, without a distance
  EXPECT_DOUBLE_EQ(*map.mapped_until_mm(), 3.0 - 0.6);
  EXPECT_TRUE(map.z_counts_at(2.4));
  EXPECT_FALSE(map.z_counts_at(2.5));
}

TEST(TrackHeightMap, ReadingsBetweenAreTheValidOnesInRangeByPositionWithHowTheyWereTaken) {
  TrackHeightMap map(params());
  map.add_valid(2.0, 1200.0);
  map.add_valid(0.5, 1000.0);
  map.add_invalid(1.0);
  map.add_valid(1.5, 1100.0, true);
  map.add_valid(3.5, 1300.0);
  const auto r = map.readings_between(0.5, 2.0);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].s_mm, 0.5);
  EXPECT_EQ(r[1].s_mm, 1.5);
  EXPECT_TRUE(r[1].x_stood);
  EXPECT_FALSE(r[0].x_stood);
  EXPECT_EQ(r[2].z_counts, 1200.0);
  EXPECT_TRUE(map.readings_between(2.1, 3.4).empty());
}

TEST(TrackHeightMap, ReadingsTakenWhileXStoodCountOnlyWhereNoOtherReadingIs) {
  TrackHeightMap map(params());
  // Moving readings every 0.2 mm at 1000 counts; a pause left eight at 3000 around s = 1.0 (Z
  // moving the spot while the sensor averaged). Around 1.0 (0.4..1.6) there are 7 moving readings
  // and 8 stood ones: with them the median would be 3000.
  for (int i = 0; i <= 20; ++i) map.add_valid(0.2 * i, 1000.0);
  for (int i = 0; i < 8; ++i) map.add_valid(0.9 + 0.025 * i, 3000.0, true);
  EXPECT_DOUBLE_EQ(*map.z_counts_at(1.0), 1000.0);
  EXPECT_DOUBLE_EQ(*map.z_counts_at_edge(1.0), 1000.0);
  // Where only stood readings are (past the moving ones), they are the map.
  for (int i = 0; i < 3; ++i) map.add_valid(6.0 + 0.1 * i, 2000.0, true);
  map.add_valid(8.0, 2000.0, true);
  EXPECT_DOUBLE_EQ(*map.z_counts_at(6.1), 2000.0);
}

}  // namespace
}  // namespace lf

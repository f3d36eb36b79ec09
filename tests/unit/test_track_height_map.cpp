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

// A flank's readings lie closer than the table's (the tilted beam spaces them by the slope). On a
// straight rise z = 1000 + 1000 s, seven readings 0.1 mm apart at s 0.4-1.0 and one at 1.4: the
// eight in the window [0.4, 1.6] around s = 1.0.
void add_uneven_rise(TrackHeightMap& map, bool with_first) {
  for (const double s : {0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.4}) {
    if (s == 0.4 && !with_first) continue;
    map.add_valid(s, 1000.0 + 1000.0 * s);
  }
  map.add_valid(5.0, 6000.0);  // maps the window without an end line
}

TEST(TrackHeightMap, UnevenlySpacedReadingsAreWeighedByTheStretchTheyStandFor) {
  TrackHeightMap map(params());
  add_uneven_rise(map, true);
  // Plain, the median of eight is between the 4th and 5th (1700, 1800): 1750, the surface at
  // s = 0.75. Each reading's share of the window, up to half-way to its neighbours: 0.05 (0.4),
  // 0.1 each (0.5-0.9), 0.25 (1.0: 0.95-1.2), 0.4 (1.4), 1.2 in all. Half of it (0.6) is passed
  // with the reading at 1.0 (0.55 below it, 0.8 with it): 2000, the surface at s = 1.0.
  EXPECT_DOUBLE_EQ(*map.z_counts_at(1.0), 2000.0);
}

TEST(TrackHeightMap, AFewReadingsKeepThePlainMedian) {
  TrackHeightMap map(params());
  add_uneven_rise(map, false);
  // Seven readings (fewer than length_weighted_min_readings): the 4th, 1800. Weighted it would
  // still be 2000 (0.15 for 0.5 from the window's start, 0.1 each for 0.6-0.9: 0.55 below 1.0).
  EXPECT_DOUBLE_EQ(*map.z_counts_at(1.0), 1800.0);
  TrackMapParams fewer = params();
  fewer.length_weighted_min_readings = 7;
  TrackHeightMap weighted(fewer);
  add_uneven_rise(weighted, false);
  EXPECT_DOUBLE_EQ(*weighted.z_counts_at(1.0), 2000.0);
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

// A slope of 300 counts per mm read every 0.2 mm (normal speed's spacing), from 0 to `to_mm`.
void add_slope(TrackHeightMap& map, double to_mm, double spacing_mm = 0.2) {
  for (int i = 0; i * spacing_mm <= to_mm + 1e-9; ++i) {
    const double s = i * spacing_mm;
    map.add_valid(s, 1000.0 + 300.0 * s);
  }
}

TEST(TrackHeightMap, OnASlopeTheMapEndsAtTheNewestReadingOnTheLineThroughTheLastOnes) {
  TrackHeightMap map{TrackMapParams{}};  // the default 1.1 mm window
  add_slope(map, 10.0);
  EXPECT_DOUBLE_EQ(map.mapped_until_mm().value(), 10.0);
  // On the line: 1000 + 300 s. The one-sided median at 9.5 (readings 8.4-10.0, middle 9.2) would
  // say 3760.
  EXPECT_NEAR(map.z_counts_at(9.5).value(), 3850.0, 1e-6);
  EXPECT_NEAR(map.z_counts_at(10.0).value(), 4000.0, 1e-6);
  EXPECT_NEAR(map.z_counts_at_edge(9.9).value(), 3970.0, 1e-6);
  // Half a window back the median is two-sided again, and on a line it is the line's value.
  EXPECT_NEAR(map.z_counts_at(8.8).value(), 3640.0, 1e-6);
}

TEST(TrackHeightMap, AnEdgeInTheLastHalfWindowEndsTheMapHalfAWindowShort) {
  TrackHeightMap map{TrackMapParams{}};
  add_slope(map, 9.6);
  for (double s = 9.8; s <= 10.01; s += 0.2) map.add_valid(s, 1000.0 + 300.0 * s + 2000.0);
  EXPECT_NEAR(*map.mapped_until_mm(), 10.0 - 1.1, 1e-9);
  EXPECT_FALSE(map.z_counts_at(9.5));
}

TEST(TrackHeightMap, TooFewReadingsForALineEndTheMapHalfAWindowShort) {
  TrackHeightMap map{TrackMapParams{}};
  add_slope(map, 9.6, 0.6);  // high speed: two readings in the last 1.1 mm
  EXPECT_NEAR(*map.mapped_until_mm(), 9.6 - 1.1, 1e-9);
}

TEST(TrackHeightMap, ReadingsThatStopShortOfTheEndGiveNoLine) {
  TrackHeightMap map{TrackMapParams{}};
  add_slope(map, 10.0, 0.05);
  // The spot went on 0.8 mm without a distance: seven valid readings in the last 1.1 mm, but
  // none in its second half.
  for (double s = 10.1; s <= 10.81; s += 0.1) map.add_invalid(s);
  EXPECT_NEAR(*map.mapped_until_mm(), 10.8 - 1.1, 1e-9);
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

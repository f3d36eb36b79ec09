// Ramps the laser spot blurs steps into, put back as steps; worked out by hand on short series.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "lf/core/step_sharpening.h"

namespace lf {
namespace {

// The functions on a map of heights f every ds_mm (from 0 mm for sharpen_grid, from from_mm for
// the others), made from readings.
void sharpen_grid(std::vector<double>& f, double ds_mm, SharpenRamps which,
                  std::vector<HeightReading> readings = {}) {
  MapCells map{f, 0.0, ds_mm, std::move(readings)};
  sharpen_steps(map, which);
  f = map.height_mm;
}

void place_rises_on(std::vector<double>& f, double from_mm, double ds_mm,
                    std::vector<HeightReading> readings, double tan_tilt) {
  MapCells map{f, from_mm, ds_mm, std::move(readings)};
  place_rises(map, tan_tilt);
  f = map.height_mm;
}

void sharpen_falls_on(std::vector<double>& f, double from_mm, double ds_mm,
                      std::vector<HeightReading> readings, double blur_mm) {
  MapCells map{f, from_mm, ds_mm, std::move(readings)};
  sharpen_vertical_falls(map, blur_mm);
  f = map.height_mm;
}

TEST(StepSharpening, ARiseBecomesAStepWhereTheReadingsReachTheUpperSide) {
  // 0 -> 9 mm over 2 mm (0.5 mm spacing): 9 * 0.9 = 8.1, first reached at 8.5 (index 5).
  std::vector<double> f{0, 0, 2, 4, 6, 8.5, 9, 9};
  sharpen_grid(f, 0.5, SharpenRamps::kRises);
  EXPECT_EQ(f, (std::vector<double>{0, 0, 0, 0, 0, 9, 9, 9}));
}

TEST(StepSharpening, AFallIsLeftAloneUnlessAskedAndThenSplitAtHalfHeight) {
  const std::vector<double> fall{9, 9, 7, 5, 3, 1, 0, 0};
  std::vector<double> f = fall;
  sharpen_grid(f, 0.5, SharpenRamps::kRises);
  EXPECT_EQ(f, fall);  // a face the beam saw may be a real flank
  sharpen_grid(f, 0.5, SharpenRamps::kRisesAndFalls);
  EXPECT_EQ(f, (std::vector<double>{9, 9, 9, 9, 0, 0, 0, 0}));  // half height 4.5
}

TEST(StepSharpening, SlopesWideRampsAndSmallStepsStay) {
  // 17 deg (0.3 mm/mm), a 9 mm rise over 7 mm (wider than the spot plus its shadow), and a
  // 0.8 mm step (below the 1 mm that counts).
  std::vector<double> slope{0, 0.15, 0.3, 0.45, 0.6, 0.75};
  std::vector<double> wide;
  for (int i = 0; i <= 14; ++i) wide.push_back(9.0 * i / 14);
  std::vector<double> small{0, 0, 0.4, 0.8, 0.8};
  const auto s0 = slope, w0 = wide, m0 = small;
  sharpen_grid(slope, 0.5, SharpenRamps::kRisesAndFalls);
  sharpen_grid(wide, 0.5, SharpenRamps::kRisesAndFalls);
  sharpen_grid(small, 0.5, SharpenRamps::kRisesAndFalls);
  EXPECT_EQ(slope, s0);
  EXPECT_EQ(wide, w0);
  EXPECT_EQ(small, m0);
}

TEST(StepSharpening, ARiseAtTheEndOfAGentleSlopeIsStillAStep) {
  // On the map's 0.05 mm grid: a 0.2 mm/mm slope as sparse readings leave it, 0.1 mm steps every
  // 10 cells (cells 0-119, 0 to 1.1); a flat 2 mm at 1.2 (120-159); the spot's ramp up to 8.4
  // over 2.4 mm (160-208, 0.15 per cell); the top. Changes under 0.05 mm do not end a monotonic
  // run, so the run from the first stair (cell 9) to the top is 10 mm wide, wider than a step's
  // ramp can be. Its steep part, judged over 0.5 mm (10 cells) against 0.5 mm/mm (0.25 mm): from
  // cell 152 (f[162] - f[152] = 0.3) to 208. That is a step, 7.2 mm over 2.8 mm, split at
  // 1.2 + 0.9 * 7.2 = 7.68, first reached at cell 160 + 44 = 204 (7.8).
  std::vector<double> f;
  for (int i = 0; i < 120; ++i) f.push_back(0.1 * (i / 10));
  for (int i = 120; i < 160; ++i) f.push_back(1.2);
  for (int k = 0; k <= 48; ++k) f.push_back(1.2 + 0.15 * k);
  for (int i = 0; i < 20; ++i) f.push_back(8.4);
  std::vector<double> expected = f;
  for (std::size_t i = 160; i < 204; ++i) expected[i] = 1.2;
  for (std::size_t i = 204; i < 208; ++i) expected[i] = f[208];  // the ramp's end is the top
  sharpen_grid(f, 0.05, SharpenRamps::kRises);
  EXPECT_EQ(f, expected);
}

TEST(StepSharpening, ARiseThatGoesOnIntoAGentleBumpIsStillAStep) {
  // On the 0.05 mm grid: flat 0 (cells 0-39); the spot's ramp up to 6.4 over 3.2 mm (40-104,
  // 0.1 per cell); the top, flat for 5 mm (105-204); then a bump 1.2 mm up over 2 mm as the
  // map's medians leave it, a staircase of 0.3 mm every 10 cells (to 7.6 at 244); flat. All of it
  // is one monotonic run from cell 40 to 244, 10.2 mm wide. Judged over 10 cells against
  // 0.25 mm, the ramp is steep from cell 40 to 111 (f[111] - f[101] = 0.3, f[112] - f[102] =
  // 0.2), and every window of the staircase that holds a stair is steep too, 5 mm further on
  // (farther than the 2.1 mm spot: another part). The ramp is a step, 6.4 mm over 3.55 mm, split
  // at 0.9 * 6.4 = 5.76, first reached at cell 98 (5.8); the staircase, 1.2 mm over some 2.5 mm,
  // is a slope and stays.
  std::vector<double> f;
  for (int i = 0; i < 40; ++i) f.push_back(0.0);
  for (int i = 40; i <= 104; ++i) f.push_back(0.1 * (i - 40));
  for (int i = 105; i <= 204; ++i) f.push_back(6.4);
  for (int i = 205; i <= 244; ++i) f.push_back(6.4 + 0.3 * ((i - 204) / 10));
  for (int i = 245; i < 265; ++i) f.push_back(7.6);
  std::vector<double> expected = f;
  for (std::size_t i = 41; i < 98; ++i) expected[i] = 0.0;
  for (std::size_t i = 98; i <= 104; ++i) expected[i] = 6.4;
  sharpen_grid(f, 0.05, SharpenRamps::kRises);
  EXPECT_EQ(f, expected);
}

TEST(StepSharpening, TwoRisesWhoseRampsMeetAreTwoStepsWhereReadingsLieOnTheLedgeBetween) {
  // On the 0.05 mm grid: flat 0 (cells 0-39); a ramp up to 3.01 (40-83, 0.07 per cell); a
  // ledge, 3.01 (84-98) then 3.03 (99-113); a ramp up to 8.53 (114-157, 0.125 per cell); the
  // top. Changes under 0.05 mm do not end a monotonic run, so cells 40-157 are one, 5.85 mm wide
  // and 8.53 mm high: as one step it splits at 0.9 * 8.53 = 7.677, first reached at cell 151.
  std::vector<double> f(200, 8.53);
  for (std::size_t i = 0; i < 40; ++i) f[i] = 0.0;
  for (std::size_t i = 40; i <= 83; ++i) f[i] = 0.07 * (static_cast<double>(i) - 40.0);
  for (std::size_t i = 84; i <= 113; ++i) f[i] = i < 99 ? 3.01 : 3.03;
  for (std::size_t i = 114; i <= 157; ++i) f[i] = 3.03 + 0.125 * (static_cast<double>(i) - 113.0);
  const std::vector<double> map = f;
  // Seven readings 0.2 mm apart on the ledge (4.2-5.65 mm): the ledge is real, and the steps
  // are the run's steep parts (judged over 10 cells against 0.25 mm): cells 40-89, 3.01 high,
  // split at 2.709 (first reached at cell 79), and cells 105-157, 5.5 high from 3.03, split at
  // 3.03 + 4.95 = 7.98 (first reached at cell 153).
  std::vector<HeightReading> on_ledge;
  for (int k = 0; k < 7; ++k) on_ledge.push_back({4.3 + 0.2 * k, k < 4 ? 3.01 : 3.03});
  sharpen_grid(f, 0.05, SharpenRamps::kRises, on_ledge);
  std::vector<double> expected(200, 8.53);
  for (std::size_t i = 0; i <= 78; ++i) expected[i] = 0.0;
  for (std::size_t i = 79; i <= 98; ++i) expected[i] = 3.01;
  for (std::size_t i = 99; i <= 152; ++i) expected[i] = 3.03;
  EXPECT_EQ(f, expected);
  // One reading there is a mix the spot took across a single step's ramp (the median alone
  // holds level behind it at high speed): one step.
  f = map;
  sharpen_grid(f, 0.05, SharpenRamps::kRises, {{4.9, 3.02}});
  std::vector<double> one_step(200, 8.53);
  for (std::size_t i = 0; i <= 150; ++i) one_step[i] = 0.0;
  EXPECT_EQ(f, one_step);
}

// A shadowed rise as the tilted sensor reads it: with the beam at the top's height at u, the
// share a of the Gaussian spot beyond the edge lights the top and the rest the floor; the reading
// is the centroid of the light (the top's counting rho times the floor's: mixed_rise_fit.h), and
// the tilt tags it (top - h) * tan(tilt) nearer the camera.
std::vector<HeightReading> rise_readings(double edge_mm, double low_mm, double top_mm,
                                         double first_u_mm, double spacing_mm, double tan_tilt,
                                         double rho = 1.0) {
  const double sigma_mm = 0.57;  // a 2.2 mm spot (1/e^2) seen through a 15 deg tilt
  std::vector<HeightReading> r;
  for (double u = first_u_mm; u < edge_mm + 4.0; u += spacing_mm) {
    const double a = 0.5 * std::erfc(-(u - edge_mm) / (sigma_mm * std::numbers::sqrt2));
    const double h = low_mm + rho * a / (rho * a + 1.0 - a) * (top_mm - low_mm);
    r.push_back({u - (top_mm - h) * tan_tilt, h});
  }
  return r;
}

// The map as sharpen_steps leaves a rise: low up to just before index `top_from`, then top.
std::vector<double> sharpened(std::size_t n, std::size_t top_from, double low, double top) {
  std::vector<double> f(n, low);
  for (std::size_t i = top_from; i < n; ++i) f[i] = top;
  return f;
}

TEST(StepSharpening, ARiseIsPlacedWhereTheBeamAtTheTopsHeightReadHalfTheStep) {
  // Edge at 10.00 mm; map cells every 0.05 mm from 5 mm, the sharpened step 0.5 mm late (cell
  // 110 = 10.50 mm). Readings every 0.21 mm (10 Hz at 2.1 mm/s), at an arbitrary phase: the
  // first top cell must become the first at or past 10.00 mm (cell 100), give or take one.
  const double tan15 = std::tan(15.0 * std::numbers::pi / 180.0);
  for (const double phase : {0.0, 0.07, 0.14}) {
    std::vector<double> f = sharpened(200, 110, 0.0, 5.0);
    place_rises_on(f, 5.0, 0.05, rise_readings(10.0, 0.0, 5.0, 4.0 + phase, 0.21, tan15), tan15);
    std::size_t first_top = 0;
    while (f[first_top] < 5.0) ++first_top;
    EXPECT_NEAR(static_cast<double>(first_top), 100.0, 1.0) << "phase " << phase;
    EXPECT_EQ(f.front(), 0.0);
    EXPECT_EQ(f.back(), 5.0);
  }
}

TEST(StepSharpening, ARiseToABrighterOrDarkerTopIsStillPlacedAtItsEdge) {
  // Red ABS on a grey table reflects the 670 nm laser 1.9 times as well: the readings pass half
  // the step 0.23 mm (4.6 cells) before the edge (sigma * Phi^-1(1 / 2.9)); a dark top (0.5) as
  // far after it. The shape of the whole climb places the edge at 10.00 mm (cell 100) all the
  // same.
  const double tan15 = std::tan(15.0 * std::numbers::pi / 180.0);
  for (const double rho : {1.9, 0.5}) {
    for (const double phase : {0.0, 0.07, 0.14}) {
      std::vector<double> f = sharpened(200, 110, 0.0, 9.0);
      place_rises_on(f, 5.0, 0.05, rise_readings(10.0, 0.0, 9.0, 4.0 + phase, 0.21, tan15, rho),
                     tan15);
      std::size_t first_top = 0;
      while (f[first_top] < 9.0) ++first_top;
      EXPECT_NEAR(static_cast<double>(first_top), 100.0, 1.0)
          << "rho " << rho << " phase " << phase;
    }
  }
}

TEST(StepSharpening, ARiseMovesOnlyWithinItsFlatSides) {
  // Readings put the edge at 10 mm, but the map's low side only starts at 10.3 mm (a bump before
  // it): the rise may come no earlier than the low side's second cell.
  const double tan15 = std::tan(15.0 * std::numbers::pi / 180.0);
  std::vector<double> f = sharpened(200, 110, 0.0, 5.0);
  for (std::size_t i = 0; i < 106; ++i) f[i] = 0.3;
  place_rises_on(f, 5.0, 0.05, rise_readings(10.0, 0.0, 5.0, 4.0, 0.21, tan15), tan15);
  EXPECT_EQ(f[106], 0.0);
  EXPECT_EQ(f[107], 5.0);
  EXPECT_EQ(f[105], 0.3);
}

TEST(StepSharpening, ARiseWithoutReadingsOnItsRampAndAFallStayWhereTheyAre) {
  const double tan15 = std::tan(15.0 * std::numbers::pi / 180.0);
  const std::vector<double> rise = sharpened(200, 110, 0.0, 5.0);
  std::vector<double> f = rise;
  place_rises_on(f, 5.0, 0.05, {{4.0, 0.0}, {14.0, 5.0}}, tan15);  // none part-way up
  EXPECT_EQ(f, rise);
  std::vector<double> fall(200, 5.0);
  for (std::size_t i = 110; i < fall.size(); ++i) fall[i] = 0.0;
  const std::vector<double> fall0 = fall;
  place_rises_on(fall, 5.0, 0.05, rise_readings(10.0, 0.0, 5.0, 4.0, 0.21, tan15), tan15);
  EXPECT_EQ(fall, fall0);
}

TEST(StepSharpening, TwoRisesWithALedgeNarrowerThanTheSpotAreOneStep) {
  // One 9 mm rise at 10.00 mm read every 0.62 mm (high speed): the median map can show it as a
  // rise to 7 mm, a ledge, and a rise to 9 mm. A ledge of 0.8 mm (16 cells), narrower than the
  // 2.1 mm spot, is not the sensor's to resolve: one step, to the top, placed by the readings
  // at the edge, or where the first rise was when a single reading lies part-way up (phase 0.4).
  // The ledge dips a little, as the map's medians do.
  const double tan15 = std::tan(15.0 * std::numbers::pi / 180.0);
  for (const double phase : {0.0, 0.2, 0.4}) {
    std::vector<double> f = sharpened(200, 104, 0.0, 7.0);
    for (std::size_t i = 112; i < 120; ++i) f[i] = 6.95;
    for (std::size_t i = 120; i < f.size(); ++i) f[i] = 9.0;
    place_rises_on(f, 5.0, 0.05, rise_readings(10.0, 0.0, 9.0, 4.0 + phase, 0.62, tan15), tan15);
    std::size_t first_top = 0;
    while (f[first_top] < 9.0) ++first_top;
    EXPECT_NEAR(static_cast<double>(first_top), phase < 0.3 ? 100.0 : 104.0, 2.0)
        << "phase " << phase;
    for (std::size_t i = 0; i < first_top; ++i) ASSERT_EQ(f[i], 0.0) << "cell " << i;
  }
  // A ledge of 3.2 mm, wider than the spot: a staircase, two rises, each placed on its own.
  std::vector<HeightReading> stairs;
  for (const auto& r : rise_readings(10.0, 0.0, 7.0, 4.0, 0.62, tan15)) {
    if (r.s_mm < 11.6) stairs.push_back(r);
  }
  for (const auto& r : rise_readings(13.2, 7.0, 9.0, 4.0, 0.62, tan15)) {
    if (r.s_mm >= 11.6) stairs.push_back(r);
  }
  std::vector<double> wide = sharpened(300, 104, 0.0, 7.0);
  for (std::size_t i = 166; i < wide.size(); ++i) wide[i] = 9.0;
  place_rises_on(wide, 5.0, 0.05, stairs, tan15);
  EXPECT_EQ(wide[90], 0.0);
  EXPECT_EQ(wide[130], 7.0);  // on the ledge
  EXPECT_EQ(wide[200], 9.0);
}

// A 5 mm fall as the map's median blurs it: 5 mm down to 0 over cells 100..120 (0.05 mm each,
// from 5 mm: 10.0..11.0 mm), flat either side.
std::vector<double> blurred_fall() {
  std::vector<double> f(200, 5.0);
  for (std::size_t i = 100; i < f.size(); ++i)
    f[i] = i >= 120 ? 0.0 : 5.0 - 0.25 * (static_cast<double>(i) - 100.0);
  return f;
}

TEST(StepSharpening, AFallWhoseReadingsAllSitAtOnePlaceIsAVerticalFaceAndBecomesAStep) {
  // The beam runs down a face at 10.52 mm: four readings part-way down, tagged within 0.04 mm.
  std::vector<HeightReading> r{{9.0, 5.0},   {9.8, 5.0},   {10.50, 4.0}, {10.51, 3.0},
                               {10.53, 2.0}, {10.54, 1.0}, {11.2, 0.0},  {12.0, 0.0}};
  std::vector<double> f = blurred_fall();
  sharpen_falls_on(f, 5.0, 0.05, r, 1.1);
  // Cells before 10.52 mm (index 110.4) keep the top, the rest take the floor.
  for (std::size_t i = 0; i <= 110; ++i) EXPECT_EQ(f[i], 5.0) << i;
  for (std::size_t i = 111; i < f.size(); ++i) EXPECT_EQ(f[i], 0.0) << i;
}

TEST(StepSharpening, AFallWhoseReadingsSpreadAlongTheScanIsAFlankAndStays) {
  // The same heights 0.25 mm apart along the scan (a 4 mm/mm flank, steeper than 45 deg but not a
  // face): readings part-way down span 0.75 mm, more than a face's 0.5.
  std::vector<HeightReading> r{{9.0, 5.0},   {10.25, 4.0}, {10.5, 3.0},
                               {10.75, 2.0}, {11.0, 1.0},  {12.0, 0.0}};
  const std::vector<double> f0 = blurred_fall();
  std::vector<double> f = f0;
  sharpen_falls_on(f, 5.0, 0.05, r, 1.1);
  EXPECT_EQ(f, f0);
  // One reading part-way down tells a face from a flank no better: left as it is too.
  f = f0;
  sharpen_falls_on(f, 5.0, 0.05, {{9.0, 5.0}, {10.5, 2.5}, {12.0, 0.0}}, 1.1);
  EXPECT_EQ(f, f0);
}

}  // namespace
}  // namespace lf

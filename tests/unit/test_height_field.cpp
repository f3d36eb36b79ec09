#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "lf/sim/height_field.h"

namespace lf::sim {
namespace {

// 3 x 2 samples, 0.5 mm apart, origin (10, -2):
//   y = -2.0:  1  2  4
//   y = -1.5:  3  5  9
HeightField small_field() { return HeightField(3, 2, 10.0, -2.0, 0.5, {1, 2, 4, 3, 5, 9}); }

TEST(HeightField, BilinearBetweenFourSamples) {
  const HeightField f = small_field();
  // Cell 0 at tx = 0.5, ty = 0.4: low = 1.5, high = 4, 1.5 + 2.5 * 0.4 = 2.5.
  EXPECT_NEAR(f.at(10.25, -1.8), 2.5, 1e-12);
  // Cell 1 at tx = 0.25, ty = 0.8: low = 2.5, high = 6, 2.5 + 3.5 * 0.8 = 5.3.
  EXPECT_NEAR(f.at(10.625, -1.6), 5.3, 1e-12);
}

TEST(HeightField, ExactAtSamples) {
  const HeightField f = small_field();
  EXPECT_DOUBLE_EQ(f.at(10.0, -2.0), 1.0);
  EXPECT_DOUBLE_EQ(f.at(10.5, -1.5), 5.0);
  EXPECT_DOUBLE_EQ(f.at(11.0, -1.5), 9.0);  // the far corner, where the cell index clamps
  EXPECT_DOUBLE_EQ(f.sample_mm(2, 0), 4.0);
}

TEST(HeightField, ClampsToEdgeValuesOutside) {
  const HeightField f = small_field();
  EXPECT_DOUBLE_EQ(f.at(-100.0, -100.0), 1.0);  // beyond the (10, -2) corner
  EXPECT_DOUBLE_EQ(f.at(100.0, 100.0), 9.0);    // beyond the (11, -1.5) corner
  EXPECT_NEAR(f.at(10.25, -50.0), 1.5, 1e-12);  // below the first row: its interpolation
  EXPECT_NEAR(f.at(10.25, 50.0), 4.0, 1e-12);   // above the last row
  EXPECT_NEAR(f.at(50.0, -1.75), 6.5, 1e-12);   // right of the last column: (4 + 9) / 2
}

TEST(HeightField, NanCoordinatesStayInBounds) {
  const HeightField f = small_field();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double h = f.at(nan, nan);
  EXPECT_GE(h, 1.0);
  EXPECT_LE(h, 9.0);
}

TEST(HeightField, MinMaxAndBounds) {
  const HeightField f = small_field();
  EXPECT_DOUBLE_EQ(f.max_height_mm(), 9.0);
  EXPECT_DOUBLE_EQ(f.min_height_mm(), 1.0);
  EXPECT_DOUBLE_EQ(f.x_min_mm(), 10.0);
  EXPECT_DOUBLE_EQ(f.x_max_mm(), 11.0);
  EXPECT_DOUBLE_EQ(f.y_min_mm(), -2.0);
  EXPECT_DOUBLE_EQ(f.y_max_mm(), -1.5);
  EXPECT_EQ(f.nx(), 3);
  EXPECT_EQ(f.ny(), 2);
}

TEST(HeightField, DefaultIsZeroEverywhere) {
  const HeightField f;
  EXPECT_EQ(f.at(0.0, 0.0), 0.0);
  EXPECT_EQ(f.at(123.4, -56.7), 0.0);
  EXPECT_EQ(f.max_height_mm(), 0.0);
  EXPECT_EQ(f.min_height_mm(), 0.0);
}

TEST(HeightField, SingleRowInterpolatesAlongX) {
  const HeightField f(3, 1, 0.0, 0.0, 1.0, {0, 10, 20});
  EXPECT_NEAR(f.at(1.5, 0.0), 15.0, 1e-12);
  EXPECT_NEAR(f.at(1.5, 7.0), 15.0, 1e-12);  // one row: y does not matter
  const HeightField g(1, 1, 0.0, 0.0, 1.0, {4});
  EXPECT_EQ(g.at(-3.0, 8.0), 4.0);
}

TEST(HeightField, RejectsInconsistentConstruction) {
  EXPECT_THROW(HeightField(3, 2, 0.0, 0.0, 0.5, {1, 2, 3}), std::invalid_argument);
  EXPECT_THROW(HeightField(1, 1, 0.0, 0.0, 0.0, {1}), std::invalid_argument);
  EXPECT_THROW(HeightField(0, 1, 0.0, 0.0, 1.0, {}), std::invalid_argument);
}

}  // namespace
}  // namespace lf::sim

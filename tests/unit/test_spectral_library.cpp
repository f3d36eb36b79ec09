#include <gtest/gtest.h>

#include <string>

#include "lf/core/input_error.h"
#include "lf/sim/spectral_library.h"

namespace lf::sim {
namespace {

const Material kThreePoints{"test", {{400.0, 0.2}, {500.0, 0.6}, {700.0, 0.4}}};

TEST(SpectralLibrary, ExactAtControlPoint) {
  EXPECT_DOUBLE_EQ(kThreePoints.reflectance_at(500.0), 0.6);
  EXPECT_DOUBLE_EQ(kThreePoints.reflectance_at(700.0), 0.4);
}

TEST(SpectralLibrary, LinearBetweenControlPoints) {
  EXPECT_NEAR(kThreePoints.reflectance_at(450.0), 0.4, 1e-12);   // halfway 0.2 -> 0.6
  EXPECT_NEAR(kThreePoints.reflectance_at(650.0), 0.45, 1e-12);  // 3/4 of 0.6 -> 0.4
}

TEST(SpectralLibrary, ClampedOutsideTheControlPoints) {
  EXPECT_DOUBLE_EQ(kThreePoints.reflectance_at(300.0), 0.2);
  EXPECT_DOUBLE_EQ(kThreePoints.reflectance_at(1100.0), 0.4);
}

TEST(SpectralLibrary, SampleMatchesHandValues) {
  const std::vector<float> r = kThreePoints.sample({350.0, 450.0, 500.0, 650.0, 900.0});
  ASSERT_EQ(r.size(), 5u);
  EXPECT_FLOAT_EQ(r[0], 0.2f);
  EXPECT_FLOAT_EQ(r[1], 0.4f);
  EXPECT_FLOAT_EQ(r[2], 0.6f);
  EXPECT_FLOAT_EQ(r[3], 0.45f);
  EXPECT_FLOAT_EQ(r[4], 0.4f);
}

TEST(SpectralLibrary, EmptySpectrumIsBlack) { EXPECT_EQ(Material{}.reflectance_at(600.0), 0.0); }

TEST(SpectralLibrary, BuiltinsAreWellFormed) {
  const char* required[] = {"skin",         "wound",       "ketchup",   "mayonnaise", "wood",
                            "lego_red",     "lego_yellow", "lego_blue", "lego_white", "stone",
                            "stone_yellow", "paper_white", "paper_red", "black_ink",  "table"};
  for (const char* name : required) {
    SCOPED_TRACE(name);
    const Material& m = builtin_material(name);
    EXPECT_EQ(m.name, name);
    const auto& pts = m.spectrum_nm_reflectance;
    ASSERT_GE(pts.size(), 6u);
    EXPECT_LE(pts.size(), 12u);
    EXPECT_LE(pts.front().first, 400.0);  // covers the camera's VNIR range
    EXPECT_GE(pts.back().first, 1000.0);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      EXPECT_GE(pts[i].second, 0.0);
      EXPECT_LE(pts[i].second, 1.0);
      if (i > 0) {
        EXPECT_GT(pts[i].first, pts[i - 1].first);
      }
    }
  }
  EXPECT_EQ(builtin_materials().size(), std::size(required));
}

TEST(SpectralLibrary, PhysicalShapes) {
  // Haemoglobin absorbs near 540 and 575 nm: skin dips there relative to its neighbours.
  const Material& skin = builtin_material("skin");
  EXPECT_LT(skin.reflectance_at(540.0), skin.reflectance_at(500.0));
  EXPECT_LT(skin.reflectance_at(575.0), skin.reflectance_at(560.0));
  EXPECT_GT(skin.reflectance_at(800.0), skin.reflectance_at(600.0));
  // Ketchup is red: dark below 580 nm, bright in the red.
  const Material& ketchup = builtin_material("ketchup");
  EXPECT_LT(ketchup.reflectance_at(500.0), 0.1);
  EXPECT_GT(ketchup.reflectance_at(700.0), 0.3);
  // The stripes scene needs strong contrast at the 670 nm laser line.
  EXPECT_LT(builtin_material("black_ink").reflectance_at(670.0), 0.1);
  EXPECT_GT(builtin_material("paper_white").reflectance_at(670.0), 0.8);
}

TEST(SpectralLibrary, UnknownNameListsTheKnownOnes) {
  try {
    builtin_material("plutonium");
    FAIL() << "expected lf::InputError";
  } catch (const lf::InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("plutonium"), std::string::npos) << msg;
    EXPECT_NE(msg.find("skin"), std::string::npos) << msg;
    EXPECT_NE(msg.find("table"), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

}  // namespace
}  // namespace lf::sim

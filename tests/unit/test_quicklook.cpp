// RGB quicklook: band choice by hand and the PNG read back with OpenCV.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "lf/sim/camera_params.h"
#include "lf/sim/quicklook.h"
#include "scratch_dir.h"

namespace lf::sim {
namespace {

namespace fs = std::filesystem;

TEST(Quicklook, PicksTheNearestBands) {
  // 640 -> 630 (10 nm off, 700 is 60), 550 -> 552 (2, 545 is 5), 460 -> 455 (5, 470 is 10).
  const std::vector<double> wavelengths = {400, 455, 470, 545, 552, 700, 630};
  Quicklook q(4, 7, wavelengths);
  EXPECT_EQ(q.rgb_bands(), (std::array<int, 3>{6, 4, 1}));
}

TEST(Quicklook, TieKeepsTheLowerBand) {
  Quicklook q(4, 2, {450, 470});  // 460 is 10 nm from both
  EXPECT_EQ(q.rgb_bands()[2], 0);
}

TEST(Quicklook, DefaultCameraBands) {
  // 160 centres 400..1000 nm, step 600/159 = 3.7736 nm: 640 nm is band 63.6 -> 64,
  // 550 nm is 39.75 -> 40, 460 nm is 15.9 -> 16.
  const CameraParams params;
  Quicklook q(params.pixels, params.bands, band_wavelengths_nm(params));
  EXPECT_EQ(q.rgb_bands(), (std::array<int, 3>{64, 40, 16}));
}

TEST(Quicklook, WritesAStretchedBgrPng) {
  constexpr int kPixels = 20;
  constexpr int kLines = 7;
  Quicklook q(kPixels, 3, {460, 550, 640});  // bands: 0 blue, 1 green, 2 red
  for (int l = 0; l < kLines; ++l) {
    std::vector<std::uint16_t> line(3 * kPixels);
    for (int p = 0; p < kPixels; ++p) {
      line[0 * kPixels + p] = static_cast<std::uint16_t>(100 * (kPixels - 1 - p));  // blue falls
      line[1 * kPixels + p] = 5000;                                                 // green flat
      line[2 * kPixels + p] = static_cast<std::uint16_t>(100 * p);                  // red rises
    }
    q.add_line(line);
  }
  const test::ScratchDir dir("quicklook_stretch");
  const fs::path path = dir / "q.png";
  q.write_png(path.string());
  const cv::Mat image = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, kPixels);
  EXPECT_EQ(image.rows, kLines);
  EXPECT_EQ(image.type(), CV_8UC3);
  // One stretch for the three channels: 0 DN (the dark level) black, and white the 98th
  // percentile of all 420 samples, which is green's 5000 (the top 140 samples).
  const auto first = image.at<cv::Vec3b>(3, 0);
  const auto middle = image.at<cv::Vec3b>(3, 10);
  const auto last = image.at<cv::Vec3b>(3, kPixels - 1);
  EXPECT_EQ(first[2], 0);  // red, stored last (BGR)
  EXPECT_EQ(last[2], 97);  // 255 * 1900 / 5000 = 96.9
  EXPECT_EQ(middle[2], 51);  // 255 * 1000 / 5000
  EXPECT_EQ(first[0], 97);   // blue
  EXPECT_EQ(last[0], 0);
  EXPECT_EQ(middle[1], 255);  // green at the white point
}

TEST(Quicklook, AGreySceneStaysGreyBesideAColouredObject) {
  // A grey table (the same signal in all three bands) beside a red brick. A stretch per channel
  // maps the table near the bottom of red's range (the brick is far brighter in red) and near the
  // top of green's and blue's: the table came out cyan. One stretch keeps it grey.
  constexpr int kPixels = 64;
  constexpr int kGrey = 40;  // pixels 0..39 table, 40..63 brick
  constexpr int kLines = 200;
  constexpr double kNoiseDn = 150.0;
  Quicklook q(kPixels, 3, {460, 550, 640});  // bands: 0 blue, 1 green, 2 red
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, kNoiseDn);
  auto dn = [&](double mean) {
    return static_cast<std::uint16_t>(std::clamp(mean + noise(rng), 0.0, 65535.0) + 0.5);
  };
  for (int l = 0; l < kLines; ++l) {
    std::vector<std::uint16_t> line(3 * kPixels);
    for (int p = 0; p < kPixels; ++p) {
      const bool grey = p < kGrey;
      line[0 * kPixels + p] = dn(grey ? 12000 : 2500);   // blue
      line[1 * kPixels + p] = dn(grey ? 12000 : 3000);   // green
      line[2 * kPixels + p] = dn(grey ? 12000 : 30000);  // red
    }
    q.add_line(line);
  }
  const test::ScratchDir dir("quicklook_grey");
  const fs::path path = dir / "q.png";
  q.write_png(path.string());
  const cv::Mat image = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(image.type(), CV_8UC3);
  const cv::Scalar grey = cv::mean(image(cv::Rect(0, 0, kGrey, kLines)));  // B, G, R
  // Tolerance: the table's noise is 150 DN, about 1.3 levels of 8 bits at this stretch (white
  // near 30000 DN), so each channel's mean over 8000 pixels has a standard error of 0.014 levels
  // and the rounding to whole levels averages out under noise that wide; 0.25 level is over ten
  // standard errors of a difference, while a stretch per channel puts red about 100 levels below
  // green and blue.
  EXPECT_NEAR(grey[2], grey[1], 0.25) << "red vs green";
  EXPECT_NEAR(grey[0], grey[1], 0.25) << "blue vs green";
  // Mid grey, not stretched to black or white: 12000 DN at a white point near 30000 DN.
  EXPECT_GT(grey[1], 90.0);
  EXPECT_LT(grey[1], 115.0);
  // The brick stays red.
  const cv::Scalar brick = cv::mean(image(cv::Rect(kGrey, 0, kPixels - kGrey, kLines)));
  EXPECT_GT(brick[2], 240.0);
  EXPECT_LT(brick[1], 30.0);
}

TEST(Quicklook, DecimatesPixelsPastTheLineLimit) {
  Quicklook q(4, 1, {550});
  const std::vector<std::uint16_t> line = {0, 1000, 2000, 3000};
  for (int l = 0; l <= Quicklook::kDecimateAboveLines; ++l) q.add_line(line);
  EXPECT_EQ(q.width_px(), 2);
  const test::ScratchDir dir("quicklook_long");
  const fs::path path = dir / "q.png";
  q.write_png(path.string());
  const cv::Mat image = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  EXPECT_EQ(image.cols, 2);
  EXPECT_EQ(image.rows, Quicklook::kDecimateAboveLines + 1);
  // Pairs average to 500 and 2500: white at 2500 (the 98th percentile), 500 at a fifth of it.
  EXPECT_EQ(image.at<cv::Vec3b>(0, 0)[1], 51);
  EXPECT_EQ(image.at<cv::Vec3b>(0, 1)[1], 255);
  EXPECT_EQ(image.at<cv::Vec3b>(4000, 1)[1], 255);
}

TEST(Quicklook, ErrorsNameThePath) {
  Quicklook q(2, 1, {550});
  const test::ScratchDir dir("quicklook_empty");
  EXPECT_THROW(q.write_png((dir / "q.png").string()), std::runtime_error);
  q.add_line(std::vector<std::uint16_t>{1, 2});
  const std::string bad_path = "/nonexistent_dir/q.png";
  try {
    q.write_png(bad_path);
    FAIL() << "expected a throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(bad_path), std::string::npos) << e.what();
  }
  EXPECT_THROW(q.add_line(std::vector<std::uint16_t>{1}), std::invalid_argument);
}

}  // namespace
}  // namespace lf::sim

// The program's PNG files through libspng, read back with OpenCV's decoder (another
// implementation), and the height images it reads, written by OpenCV.
#include "lf/sim/png_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <string>

namespace lf::sim {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(LF_BINARY_DIR) / "test-work" / "png";
  fs::create_directories(dir);
  return dir / name;
}

TEST(PngFile, SixteenBitGreyReadsBackExactlyThroughAnotherDecoder) {
  cv::Mat image(3, 4, CV_16UC1);
  const std::uint16_t values[12] = {0, 1, 255, 256, 4095, 32768, 65535, 7, 8, 9, 1000, 60000};
  for (int i = 0; i < 12; ++i) image.at<std::uint16_t>(i / 4, i % 4) = values[i];
  const fs::path path = scratch("grey16.png");
  write_png_file(image, path.string());
  const cv::Mat back = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(back.type(), CV_16UC1);
  ASSERT_EQ(back.size(), image.size());
  EXPECT_EQ(cv::countNonZero(back != image), 0);
  const GrayPng own = read_gray_png(path.string());
  ASSERT_EQ(own.width, 4u);
  ASSERT_EQ(own.height, 3u);
  EXPECT_EQ(own.bit_depth, 16);
  for (int i = 0; i < 12; ++i) EXPECT_EQ(own.samples[static_cast<std::size_t>(i)], values[i]);
}

TEST(PngFile, ColourKeepsItsChannelOrder) {
  // Blue, green, red pixels in OpenCV's BGR order come back as written.
  cv::Mat image(1, 3, CV_8UC3);
  image.at<cv::Vec3b>(0, 0) = {255, 0, 0};
  image.at<cv::Vec3b>(0, 1) = {0, 255, 0};
  image.at<cv::Vec3b>(0, 2) = {10, 20, 250};
  const fs::path path = scratch("colour.png");
  write_png_file(image, path.string());
  const cv::Mat back = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(back.type(), CV_8UC3);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(back.at<cv::Vec3b>(0, c), image.at<cv::Vec3b>(0, c)) << c;
}

TEST(PngFile, AnEightBitGreyImageWrittenByAnotherEncoderReads) {
  cv::Mat image(2, 2, CV_8UC1);
  image.at<unsigned char>(0, 0) = 0;
  image.at<unsigned char>(0, 1) = 17;
  image.at<unsigned char>(1, 0) = 128;
  image.at<unsigned char>(1, 1) = 255;
  const fs::path path = scratch("grey8.png");
  ASSERT_TRUE(cv::imwrite(path.string(), image));
  const GrayPng own = read_gray_png(path.string());
  EXPECT_EQ(own.bit_depth, 8);
  ASSERT_EQ(own.samples.size(), 4u);
  EXPECT_EQ(own.samples[1], 17);
  EXPECT_EQ(own.samples[2], 128);
  EXPECT_EQ(own.samples[3], 255);
}

TEST(PngFile, AColourImageOrNoPngIsRefusedNamingTheFile) {
  const fs::path colour = scratch("refused-colour.png");
  ASSERT_TRUE(cv::imwrite(colour.string(), cv::Mat(2, 2, CV_8UC3, cv::Scalar(1, 2, 3))));
  try {
    read_gray_png(colour.string());
    FAIL() << "a colour PNG was read as a height image";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(colour.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("single-channel"), std::string::npos) << e.what();
  }
  const fs::path text = scratch("not-a.png");
  std::ofstream(text) << "not a PNG at all";
  EXPECT_THROW(read_gray_png(text.string()), std::runtime_error);
  EXPECT_THROW(read_gray_png(scratch("missing.png").string()), std::runtime_error);
}

}  // namespace
}  // namespace lf::sim

#pragma once
// PNG images the program writes (quicklook, focus band, passive image) and the height images a
// scene may load, through libspng: the program then loads no image-file library beyond it (the
// OpenCV image-file module pulls in GDAL, GDCM, HEIF, poppler and HDF5, most of the start-up).
// Written images are encoded in memory, then written with lf::write_file_atomically, so a crash
// or a full disk never leaves a truncated PNG under its final name.
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace lf::sim {

/// Writes image (8- or 16-bit, 1 or 3 channels, BGR) as a PNG at path. Throws std::runtime_error
/// naming the path and the cause.
void write_png_file(const cv::Mat& image, const std::string& path);

/// A single-channel PNG's samples, row by row.
struct GrayPng {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  int bit_depth = 0;  ///< 8 or 16
  std::vector<std::uint16_t> samples;
};

/// Reads a greyscale PNG of 8 or 16 bits per sample (the values as stored: no gamma). Throws
/// std::runtime_error naming the path and why (not a PNG, another colour type or depth, corrupt).
GrayPng read_gray_png(const std::string& path);

}  // namespace lf::sim

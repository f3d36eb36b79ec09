#pragma once
// PNG images the program writes (quicklook, focus band, passive image): encoded in memory, then
// written with lf::write_file_atomically, so a crash or a full disk never leaves a truncated PNG
// under its final name.
#include <opencv2/core.hpp>
#include <string>

namespace lf::sim {

/// Writes image (8- or 16-bit, 1 or 3 channels, BGR) as a PNG at path. Throws std::runtime_error
/// naming the path and the cause.
void write_png_file(const cv::Mat& image, const std::string& path);

}  // namespace lf::sim

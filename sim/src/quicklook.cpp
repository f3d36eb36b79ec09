#include "lf/sim/quicklook.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <opencv2/core.hpp>
#include <stdexcept>

#include "lf/sim/camera_params.h"
#include "lf/sim/png_file.h"

namespace lf::sim {
namespace {

constexpr double kWhitePercentile = 0.98;

std::uint16_t average_pair(std::uint16_t a, std::uint16_t b) {
  return static_cast<std::uint16_t>((static_cast<unsigned>(a) + b + 1u) / 2u);
}

// The smallest value whose cumulative share of all three channels' samples reaches the
// percentile; a histogram over all 65536 levels gives it exactly in one pass.
int percentile_of_all_channels(const std::vector<std::uint16_t>& rgb, double percentile) {
  std::vector<std::size_t> histogram(65536, 0);
  for (const std::uint16_t v : rgb) ++histogram[v];
  const auto count = std::max<std::size_t>(
      static_cast<std::size_t>(std::ceil(percentile * static_cast<double>(rgb.size()))), 1);
  std::size_t cumulative = 0;
  for (int v = 0; v < 65536; ++v) {
    cumulative += histogram[v];
    if (cumulative >= count) return v;
  }
  return 65535;
}

}  // namespace

Quicklook::Quicklook(int pixels, int bands, const std::vector<double>& wavelengths_nm,
                     double black_dn)
    : pixels_(pixels), bands_(bands), black_dn_(black_dn) {
  if (pixels_ <= 0 || bands_ <= 0 || wavelengths_nm.size() != static_cast<std::size_t>(bands_)) {
    throw std::invalid_argument("Quicklook: need pixels, bands > 0 and one wavelength per band");
  }
  rgb_bands_ = {nearest_band(wavelengths_nm, kRedNm), nearest_band(wavelengths_nm, kGreenNm),
                nearest_band(wavelengths_nm, kBlueNm)};
}

void Quicklook::add_line(std::span<const std::uint16_t> bil_line) {
  const auto pixels = static_cast<std::size_t>(pixels_);
  if (bil_line.size() != pixels * static_cast<std::size_t>(bands_)) {
    throw std::invalid_argument("Quicklook::add_line: expected " +
                                std::to_string(pixels * static_cast<std::size_t>(bands_)) +
                                " samples, got " + std::to_string(bil_line.size()));
  }
  if (!decimated_ && lines_ == kDecimateAboveLines) decimate_stored_lines();
  const std::size_t width = static_cast<std::size_t>(width_px());
  const std::size_t start = rgb_.size();
  rgb_.resize(start + width * 3);
  for (std::size_t c = 0; c < 3; ++c) {
    const std::uint16_t* band = bil_line.data() + static_cast<std::size_t>(rgb_bands_[c]) * pixels;
    std::uint16_t* dst = rgb_.data() + start + c;
    if (decimated_) {
      for (std::size_t i = 0; i < width; ++i)
        dst[3 * i] = average_pair(band[2 * i], band[2 * i + 1]);
    } else {
      for (std::size_t i = 0; i < width; ++i) dst[3 * i] = band[i];
    }
  }
  ++lines_;
}

void Quicklook::decimate_stored_lines() {
  const auto full = static_cast<std::size_t>(pixels_);
  const std::size_t half = full / 2;
  // In place: output line l, pixel i never lies after the input it reads from.
  for (std::size_t l = 0; l < static_cast<std::size_t>(lines_); ++l) {
    const std::size_t in_row = l * full * 3;
    const std::size_t out_row = l * half * 3;
    for (std::size_t i = 0; i < half; ++i) {
      for (std::size_t c = 0; c < 3; ++c) {
        rgb_[out_row + 3 * i + c] =
            average_pair(rgb_[in_row + 6 * i + c], rgb_[in_row + 6 * i + 3 + c]);
      }
    }
  }
  rgb_.resize(static_cast<std::size_t>(lines_) * half * 3);
  rgb_.shrink_to_fit();
  decimated_ = true;
}

void Quicklook::write_png(const std::string& path) const {
  if (lines_ == 0) throw std::runtime_error("quicklook " + path + ": no lines to write");
  const int width = width_px();
  // One gain for the three channels, so that a surface reflecting alike in the three bands comes
  // out grey (a stretch per channel tints it: the grey table turned cyan beside red bricks), and
  // black at the camera's level for no light, so that a near-grey scene keeps its own slight
  // tint instead of having it stretched into a colour.
  const double black = black_dn_;
  double white = percentile_of_all_channels(rgb_, kWhitePercentile);
  // A flat image (or one below the black level) would divide by zero: a one-level range.
  if (white <= black) white = black + 1.0;

  cv::Mat image(static_cast<int>(lines_), width, CV_8UC3);
  for (int row = 0; row < image.rows; ++row) {
    const std::uint16_t* src = rgb_.data() + static_cast<std::size_t>(row) * width * 3;
    auto* dst = image.ptr<std::uint8_t>(row);
    for (int i = 0; i < width; ++i) {
      for (int c = 0; c < 3; ++c) {
        const double scaled = 255.0 * (src[3 * i + c] - black) / (white - black);
        // OpenCV stores BGR: red (channel 0 here) goes last.
        dst[3 * i + (2 - c)] = static_cast<std::uint8_t>(std::clamp(scaled, 0.0, 255.0) + 0.5);
      }
    }
  }
  write_png_file(image, path);
}

}  // namespace lf::sim

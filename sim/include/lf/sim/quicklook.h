#pragma once
// A true-colour preview of a scan, collected while the lines stream to disk.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace lf::sim {

/// Keeps the bands nearest 640 / 550 / 460 nm of every line and writes them as an 8-bit PNG with one
/// stretch for all three channels: black_dn (the camera's dark level) black, the 98th percentile
/// of all three channels' samples white (robust to specular highlights and hot pixels). A grey
/// surface so stays grey, and colours keep their ratios.
/// Past kDecimateAboveLines lines, pixels are averaged in pairs (stored lines too, once) to bound
/// memory; every line is kept so line-to-line focus artefacts stay visible.
class Quicklook {
 public:
  static constexpr std::int64_t kDecimateAboveLines = 4000;
  static constexpr double kRedNm = 640.0;
  static constexpr double kGreenNm = 550.0;
  static constexpr double kBlueNm = 460.0;

  /// wavelengths_nm has one entry per band (std::invalid_argument otherwise).
  Quicklook(int pixels, int bands, const std::vector<double>& wavelengths_nm,
            double black_dn = 0.0);

  /// Band indices used for red, green, blue: the nearest wavelength, the lower band on a tie.
  const std::array<int, 3>& rgb_bands() const { return rgb_bands_; }
  std::int64_t lines() const { return lines_; }
  /// Width of the image write_png produces: pixels, or pixels / 2 once decimated.
  int width_px() const { return decimated_ ? pixels_ / 2 : pixels_; }

  /// One BIL line, pixels * bands samples, line[b * pixels + p].
  void add_line(std::span<const std::uint16_t> bil_line);
  /// Writes width_px() x lines() BGR 8-bit. Throws std::runtime_error naming the path on failure
  /// or if no line was added.
  void write_png(const std::string& path) const;

 private:
  void decimate_stored_lines();

  int pixels_;
  int bands_;
  double black_dn_;
  std::array<int, 3> rgb_bands_{};
  std::int64_t lines_ = 0;
  bool decimated_ = false;
  std::vector<std::uint16_t> rgb_;  // [line][pixel][r, g, b], width_px() pixels per line
};

}  // namespace lf::sim

#pragma once
// From a camera line to the samples a focus measure sees (thesis 2.3.4-2.3.5 and its prototype
// code, appendix 7.6.3): one band or the luminance of three (equation 11), each line divided by
// its mean so lamp brightness does not count as contrast, then cut to the focus window.
#include <cstdint>
#include <span>
#include <string>

namespace lf {

/// Which bands make the focus image.
struct BandSelection {
  enum class Kind { kLuminance, kSingle };
  Kind kind = Kind::kLuminance;
  /// Equation 11, Y = 0.299 R + 0.587 G + 0.114 B. Zero-based band indices; the defaults are the
  /// thesis's bands 55, 41, 12 (MATLAB, one-based) of 160: about 604, 551 and 442 nm.
  int red_band = 54;
  int green_band = 40;
  int blue_band = 11;
  int band = 40;  ///< kSingle
};

/// Pixel columns [first_px, end_px) of the line that the measures use.
struct FocusWindowPx {
  int first_px = 700;
  int end_px = 900;  ///< the thesis's window: 200 px around the middle of the 1600
  int width() const { return end_px - first_px; }
  /// Where the window's ground truth is taken (pixel index, may be a half pixel).
  double centre_px() const { return 0.5 * (first_px + end_px - 1); }
};

/// Parses "x0:x1" (pixels, x1 exclusive). Throws lf::InputError when malformed or x0 >= x1.
FocusWindowPx parse_focus_window(const std::string& text);

/// Turns one BIL line (bil[b * pixels + p], uint16 DN) into the window's samples.
///
/// With normalise, every sample is divided by the mean of the selected image over the whole line
/// (the thesis normalises full rows, then cuts the window), so samples are near 1 and
/// dimensionless; without, they stay in DN. A line whose mean is 0 is left in DN.
/// Throws std::invalid_argument when a band or the window lies outside the line, or the sizes do
/// not match.
class FocusLineExtractor {
 public:
  FocusLineExtractor(int pixels, int bands, const BandSelection& selection,
                     const FocusWindowPx& window, bool normalise);
  /// out must have window.width() elements.
  void extract(std::span<const std::uint16_t> bil, std::span<double> out) const;
  int window_width() const { return window_.width(); }

 private:
  double sample(std::span<const std::uint16_t> bil, int p) const;

  int pixels_, bands_;
  BandSelection selection_;
  FocusWindowPx window_;
  bool normalise_;
};

}  // namespace lf

#include "lf/core/focus_line.h"

#include <stdexcept>

#include "lf/core/input_error.h"

namespace lf {
namespace {

int parse_px(const std::string& text, const std::string& whole) {
  std::size_t used = 0;
  int v = 0;
  try {
    v = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (text.empty() || used != text.size()) {
    throw InputError("--window " + whole + ": expected x0:x1 in whole pixels");
  }
  return v;
}

}  // namespace

FocusWindowPx parse_focus_window(const std::string& text) {
  const auto colon = text.find(':');
  if (colon == std::string::npos) throw InputError("--window " + text + ": expected x0:x1");
  FocusWindowPx w;
  w.first_px = parse_px(text.substr(0, colon), text);
  w.end_px = parse_px(text.substr(colon + 1), text);
  if (w.first_px < 0 || w.end_px <= w.first_px) {
    throw InputError("--window " + text + ": need 0 <= x0 < x1");
  }
  return w;
}

FocusLineExtractor::FocusLineExtractor(int pixels, int bands, const BandSelection& selection,
                                       const FocusWindowPx& window, bool normalise)
    : pixels_(pixels), bands_(bands), selection_(selection), window_(window), normalise_(normalise) {
  auto check_band = [&](int b, const char* what) {
    if (b < 0 || b >= bands) {
      throw std::invalid_argument(std::string("focus line: ") + what + " band " +
                                  std::to_string(b) + " outside 0.." + std::to_string(bands - 1));
    }
  };
  if (selection.kind == BandSelection::Kind::kLuminance) {
    check_band(selection.red_band, "red");
    check_band(selection.green_band, "green");
    check_band(selection.blue_band, "blue");
  } else {
    check_band(selection.band, "focus");
  }
  if (window.first_px < 0 || window.end_px > pixels || window.width() < 1) {
    throw std::invalid_argument("focus line: window " + std::to_string(window.first_px) + ":" +
                                std::to_string(window.end_px) + " outside the line's " +
                                std::to_string(pixels) + " pixels");
  }
}

double FocusLineExtractor::sample(std::span<const std::uint16_t> bil, int p) const {
  const auto at = [&](int band) {
    return static_cast<double>(
        bil[static_cast<std::size_t>(band) * static_cast<std::size_t>(pixels_) +
            static_cast<std::size_t>(p)]);
  };
  if (selection_.kind == BandSelection::Kind::kSingle) return at(selection_.band);
  return 0.299 * at(selection_.red_band) + 0.587 * at(selection_.green_band) +
         0.114 * at(selection_.blue_band);
}

void FocusLineExtractor::extract(std::span<const std::uint16_t> bil, std::span<double> out) const {
  if (bil.size() != static_cast<std::size_t>(pixels_) * static_cast<std::size_t>(bands_) ||
      out.size() != static_cast<std::size_t>(window_.width())) {
    throw std::invalid_argument("focus line: got " + std::to_string(bil.size()) +
                                " samples and room for " + std::to_string(out.size()) +
                                ", need " + std::to_string(pixels_ * bands_) + " and " +
                                std::to_string(window_.width()));
  }
  for (int p = window_.first_px; p < window_.end_px; ++p) {
    out[static_cast<std::size_t>(p - window_.first_px)] = sample(bil, p);
  }
  if (!normalise_) return;
  double sum = 0.0;
  for (int p = 0; p < pixels_; ++p) sum += sample(bil, p);
  const double mean = sum / pixels_;
  if (mean == 0.0) return;
  for (double& v : out) v /= mean;
}

}  // namespace lf

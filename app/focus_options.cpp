#include "focus_options.h"

#include <cmath>

#include "lf/core/input_error.h"

namespace lf::app {

double parse_number(const std::string& option, const std::string& text) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (text.empty() || used != text.size() || !std::isfinite(v)) {
    throw InputError(option + " " + text + ": not a number");
  }
  return v;
}

std::pair<double, double> parse_range_mm(const std::string& option, const std::string& text) {
  const auto colon = text.find(':', 1);  // from 1: the first number may carry a minus sign
  if (colon == std::string::npos) throw InputError(option + " " + text + ": expected a:b in mm");
  const double a = parse_number(option, text.substr(0, colon));
  const double b = parse_number(option, text.substr(colon + 1));
  if (!(a < b)) throw InputError(option + " " + text + ": need a < b");
  return {a, b};
}

bool parse_focus_image_option(const std::vector<std::string>& args, std::size_t& i,
                              sim::FocusImageConfig& image) {
  const std::string& a = args[i];
  auto value = [&]() -> const std::string& {
    if (i + 1 >= args.size()) throw InputError(a + ": missing value");
    return args[++i];
  };
  if (a == "--window") {
    image.window = parse_focus_window(value());
  } else if (a == "--band") {
    const std::string& v = value();
    const double b = parse_number(a, v);
    if (b < 1 || b != std::floor(b)) throw InputError("--band " + v + ": a band number from 1");
    image.bands.kind = BandSelection::Kind::kSingle;
    image.bands.band = static_cast<int>(b) - 1;
  } else if (a == "--no-normalise") {
    image.normalise_rows = false;
  } else {
    return false;
  }
  return true;
}

const char* focus_image_options_help() {
  return R"(  --window X0:X1      focus window, pixel columns X0 (inclusive) to X1 (exclusive) of the
                      1600                                              (default 700:900)
  --band N            measure on band N (1..160) instead of the luminance of bands 55, 41, 12
                      (thesis equation 11: Y = 0.299 R + 0.587 G + 0.114 B)
  --no-normalise      keep DN instead of dividing each line by its mean (thesis 7.6.3)
)";
}

std::string describe(const sim::FocusImageConfig& image) {
  std::string s = "window " + std::to_string(image.window.first_px) + ":" +
                  std::to_string(image.window.end_px) + ", ";
  const BandSelection& b = image.bands;
  if (b.kind == BandSelection::Kind::kSingle) {
    s += "band " + std::to_string(b.band + 1);
  } else {
    s += "luminance of bands " + std::to_string(b.red_band + 1) + "/" +
         std::to_string(b.green_band + 1) + "/" + std::to_string(b.blue_band + 1);
  }
  return s + (image.normalise_rows ? ", rows normalised" : ", DN");
}

}  // namespace lf::app

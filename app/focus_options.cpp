#include "focus_options.h"

#include <algorithm>
#include <climits>

#include "cli_args.h"
#include "cli_options.h"

namespace lf::app {
namespace {

std::string window_text(const FocusWindowPx& w) {
  return std::to_string(w.first_px) + ":" + std::to_string(w.end_px);
}

}  // namespace

void add_focus_image_options(CLI::App& app, sim::FocusImageConfig& image) {
  add_value(
      app, "--window", [&image](const std::string& v) { image.window = parse_focus_window(v); },
      "X0:X1", "focus window, pixel columns X0 (inclusive) to X1 (exclusive) of the 1600")
      ->default_str(window_text(image.window));
  const BandSelection& b = image.bands;
  add_value(
      app, "--band",
      [&image](const std::string& v) {
        image.bands.kind = BandSelection::Kind::kSingle;
        // Beyond the camera's bands: refused with them when the camera is built.
        const long long band = parse_whole("--band", v, 1, LLONG_MAX);
        image.bands.band = static_cast<int>(std::min<long long>(band, INT_MAX)) - 1;
      },
      "N",
      "measure on band N (1..160) instead of the luminance of bands " +
          std::to_string(b.red_band + 1) + ", " + std::to_string(b.green_band + 1) + ", " +
          std::to_string(b.blue_band + 1) +
          " (thesis equation 11: Y = 0.299 R + 0.587 G + 0.114 B)");
  app.add_flag_callback(
      "--no-normalise", [&image] { image.normalise_rows = false; },
      "keep DN instead of dividing each line by its mean (thesis 7.6.3)");
}

std::string describe(const sim::FocusImageConfig& image) {
  std::string s = "window " + window_text(image.window) + ", ";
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

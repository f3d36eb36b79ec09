#pragma once
// Command-line options shared by `linefocus focus`, `passive` and `scan --initial-focus`: how
// camera lines become focus samples, and number parsing for them.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "lf/sim/focus_camera.h"

namespace lf::app {

/// A number, or lf::InputError naming the option.
double parse_number(const std::string& option, const std::string& text);
/// "a:b" in mm with a < b.
std::pair<double, double> parse_range_mm(const std::string& option, const std::string& text);

/// Consumes --window x0:x1, --band N and --no-normalise at args[i] (advancing i past a value);
/// returns false when args[i] is none of them. Throws lf::InputError on a bad value.
bool parse_focus_image_option(const std::vector<std::string>& args, std::size_t& i,
                              sim::FocusImageConfig& image);
/// The help lines of those options.
const char* focus_image_options_help();
/// "window 700:900, luminance of bands 55/41/12, rows normalised" (bands one-based as printed).
std::string describe(const sim::FocusImageConfig& image);

}  // namespace lf::app

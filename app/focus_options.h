#pragma once
// The options `linefocus focus` and `passive` share: how camera lines become focus samples.
#include <CLI/CLI.hpp>
#include <string>

#include "lf/sim/focus_camera.h"

namespace lf::app {

/// Adds --window X0:X1, --band N and --no-normalise to app, storing into image (which must
/// outlive the parse); the defaults shown are image's values when called.
void add_focus_image_options(CLI::App& app, sim::FocusImageConfig& image);

/// "window 700:900, luminance of bands 55/41/12, rows normalised" (bands one-based as printed).
std::string describe(const sim::FocusImageConfig& image);

}  // namespace lf::app

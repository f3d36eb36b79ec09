#pragma once
#include <string_view>

namespace lf::app {

/// Which way a metric improves: +1 higher is better (in-DOF fractions, sharpness), -1 lower is
/// better (defocus, jitter, distortion, out-of-focus stretches), 0 neither (counts such as
/// adjustments, speeds, lines: a change there is not by itself better or worse).
inline int metric_direction(std::string_view name) {
  if (name.starts_with("in_dof") || name == "sharpness_ratio") return 1;
  if (name.find("defocus") != std::string_view::npos || name.find("jitter") != std::string_view::npos ||
      name.find("distortion") != std::string_view::npos || name == "artifact_lines" ||
      name.starts_with("longest_out_of_focus_mm")) {
    return -1;
  }
  return 0;
}

}  // namespace lf::app

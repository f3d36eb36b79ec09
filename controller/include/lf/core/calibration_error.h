#pragma once
#include <stdexcept>
#include <string>

namespace lf {

/// A calibration's data do not support a result (no edge seen, too few samples, a stage that did
/// not move). The message says what was missing and what to check on the rig.
class CalibrationError : public std::runtime_error {
 public:
  explicit CalibrationError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace lf

#pragma once
#include <stdexcept>
#include <string>

namespace lf {

/// Bad user input: a config, scene, log or command-line value. The message is one line that names
/// what is wrong and where (file:line: key: problem); the program exits with code 2 on it.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace lf

#pragma once
// Ctrl-C during a hardware run: the handler only sets a flag; the harness loop sees it and stops
// every axis before the program exits (a signal handler must not touch a serial port).
#include <atomic>

namespace lf::app {

/// Installs the SIGINT handler (once) and returns the flag it sets.
const std::atomic<bool>& install_interrupt_flag();

}  // namespace lf::app

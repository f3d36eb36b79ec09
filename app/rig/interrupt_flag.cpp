#include "interrupt_flag.h"

#include <csignal>

namespace lf::app {
namespace {

// The one static of the program: a signal handler can reach nothing else. Lock-free, so
// setting it from the handler is safe.
std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void on_sigint(int /*signal*/) { g_interrupted.store(true); }

}  // namespace

const std::atomic<bool>& install_interrupt_flag() {
  std::signal(SIGINT, on_sigint);
  return g_interrupted;
}

}  // namespace lf::app

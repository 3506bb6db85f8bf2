#include "core/interrupt.hpp"

#include <atomic>
#include <csignal>

namespace trestle {

namespace {

// Lock-free, so that the handler may store it (a plain std::atomic<int> is on every target
// Trestle builds for; the static_assert says so).
std::atomic<int> requested{0};
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void record_signal(int signal) {
  requested.store(signal, std::memory_order_relaxed);
  std::signal(signal, SIG_DFL);  // a second Ctrl-C ends a run that does not stop
}

}  // namespace

void install_interrupt_handlers() {
  std::signal(SIGINT, record_signal);
  std::signal(SIGTERM, record_signal);
}

int interrupt_signal() { return requested.load(std::memory_order_relaxed); }
void request_interrupt(int signal) { requested.store(signal, std::memory_order_relaxed); }
void clear_interrupt() { requested.store(0, std::memory_order_relaxed); }

}  // namespace trestle

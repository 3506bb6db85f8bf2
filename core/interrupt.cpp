#include "core/interrupt.hpp"

#include <atomic>
#include <csignal>

namespace trestle {

namespace {

// Lock-free, so that the handler may read and store them (a plain std::atomic<int> is on every
// target Trestle builds for; the static_assert says so).
std::atomic<int> requested{0};
std::atomic<int> open_sections{0};
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void on_signal(int signal) {
  std::signal(signal, SIG_DFL);  // a second signal ends a run that does not stop
  if (open_sections.load(std::memory_order_relaxed) > 0) {
    requested.store(signal, std::memory_order_relaxed);
    return;
  }
  // Nothing polls: end the process now, as if no handler had been installed.
  std::raise(signal);
}

}  // namespace

void install_interrupt_handlers() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

int interrupt_signal() { return requested.load(std::memory_order_relaxed); }
void request_interrupt(int signal) { requested.store(signal, std::memory_order_relaxed); }
void clear_interrupt() { requested.store(0, std::memory_order_relaxed); }

InterruptibleSection::InterruptibleSection() { open_sections.fetch_add(1, std::memory_order_relaxed); }
InterruptibleSection::~InterruptibleSection() { open_sections.fetch_sub(1, std::memory_order_relaxed); }
bool interrupt_is_polled() { return open_sections.load(std::memory_order_relaxed) > 0; }

}  // namespace trestle

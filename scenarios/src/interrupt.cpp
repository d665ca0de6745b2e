#include "footfall/scenarios/interrupt.hpp"

#include <signal.h>

#include <cstring>

namespace footfall::scenarios {
namespace {

std::atomic<int> g_stop{0};
static_assert(std::atomic<int>::is_always_lock_free,
              "the signal handler needs a lock-free atomic (async-signal-safe)");

extern "C" void on_stop_signal(int sig) { g_stop.store(sig, std::memory_order_relaxed); }

}  // namespace

std::atomic<int>& stop_flag() { return g_stop; }

void install_stop_handlers() {
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND | SA_RESTART;  // a second signal: the default action
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

}  // namespace footfall::scenarios

#include "footfall/scenarios/interrupt.hpp"

#include <signal.h>

#include <cstring>

#include "footfall/scenarios/output.hpp"

namespace footfall::scenarios {
namespace {

std::atomic<int> g_stop{0};
static_assert(std::atomic<int>::is_always_lock_free,
              "the signal handler needs a lock-free atomic (async-signal-safe)");

void set_handler(int sig, void (*handler)(int)) {
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = handler;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  sigaction(sig, &sa, nullptr);
}

// Dies by the signal (the default action, so the parent sees the usual status) after removing
// the temporaries of the outputs being written: unlink(2), sigaction(2) and raise(3) are
// async-signal-safe.
extern "C" void on_kill_signal(int sig) {
  remove_live_temporaries();
  set_handler(sig, SIG_DFL);
  raise(sig);
}

// The first signal asks the run to stop; a second one of the same kind kills (on_kill_signal).
extern "C" void on_stop_signal(int sig) {
  g_stop.store(sig, std::memory_order_relaxed);
  set_handler(sig, on_kill_signal);
}

bool ignored_at_start(int sig) {
  struct sigaction old;
  return sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN;
}

}  // namespace

std::atomic<int>& stop_flag() { return g_stop; }

void install_cleanup_handlers() {
  for (int sig : {SIGINT, SIGTERM, SIGHUP})
    if (!ignored_at_start(sig)) set_handler(sig, on_kill_signal);
}

void install_stop_handlers() {
  for (int sig : {SIGINT, SIGTERM}) set_handler(sig, on_stop_signal);
}

}  // namespace footfall::scenarios

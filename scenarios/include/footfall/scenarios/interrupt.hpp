// Stopping on SIGINT / SIGTERM. The handler only stores the signal number into a lock-free
// std::atomic<int> (async-signal-safe); the suite's workers and run_simulation poll it between
// samples, so a run in any thread stops at its next sample, finished results are kept, and the
// command exits with 128 + signal (130 for SIGINT, 143 for SIGTERM). The handlers are installed
// with SA_RESETHAND: a second signal of the same kind gets the default action (terminates at
// once; AtomicFile guarantees that no half-written file is left under a final name then either,
// only a temporary that the next suite run in that directory removes).
#pragma once

#include <atomic>

namespace footfall::scenarios {

// The process-wide stop flag: 0, or the number of the signal that asked to stop.
std::atomic<int>& stop_flag();
// Installs the SIGINT and SIGTERM handlers (idempotent).
void install_stop_handlers();
// Conventional exit code for a stop by signal `sig` (128 + sig).
inline int exit_code_for_signal(int sig) { return 128 + sig; }

}  // namespace footfall::scenarios

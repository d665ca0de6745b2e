// Stopping on SIGINT / SIGTERM. The handler only stores the signal number into a lock-free
// std::atomic<int> (async-signal-safe); the suite's workers and run_simulation poll it between
// samples, so a run in any thread stops at its next sample, finished results are kept, and the
// command exits with 128 + signal (130 for SIGINT, 143 for SIGTERM). A second signal of the same
// kind terminates at once, as does the first one in a command that does not poll the flag
// (stand, main, compare-observers, ...): the handler then removes the temporaries of the
// outputs being written (remove_live_temporaries, output.hpp) and dies by the signal, so no
// half-written file is left, neither under a final name nor as a temporary.
#pragma once

#include <atomic>

namespace footfall::scenarios {

// The process-wide stop flag: 0, or the number of the signal that asked to stop.
std::atomic<int>& stop_flag();
// SIGINT, SIGTERM, SIGHUP: remove the live temporaries, then the default action (a signal
// ignored when the process started, as a shell's `&` or nohup leave it, stays ignored).
void install_cleanup_handlers();
// SIGINT and SIGTERM set stop_flag(); the second one of a kind is handled as above
// (idempotent).
void install_stop_handlers();
// Conventional exit code for a stop by signal `sig` (128 + sig).
inline int exit_code_for_signal(int sig) { return 128 + sig; }

}  // namespace footfall::scenarios

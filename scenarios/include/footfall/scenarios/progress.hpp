// A progress line on stderr for one long run (stand, trot): samples done of the total,
// simulated time, rate (samples per wall second) and the estimated time left, e.g.
//   trot: 2301/6001 samples, t = 2.300 s, 1510 samples/s, ~2.5 s left
// or, counting other units (tune's recorded runs and evaluations, compare-observers' runs):
//   tune: evaluations: 45/300 evaluations, 12.3 evaluations/s, ~20.7 s left
// It reads an atomic counter the run updates (run_simulation / run_stand's samples_done) from
// its own thread, so it changes nothing the run computes or writes (outputs and traces are the
// same with and without it). Drawn first after 1 s of wall time, then every 0.25 s on a
// terminal (one line, redrawn with \r, cleared at the end; short runs print nothing), every
// 5 s as separate lines otherwise, where a last line with the final count follows when the
// line stops (so a log that asked for progress always holds one, however fast the run).
// The environment variable FOOTFALL_PROGRESS_PERIOD_S (a number in (0, 60]) replaces both the
// 1 s before the first line and the period, for every progress display (this line and the
// suite's bar): tests use it so that a line drawn while a run is going does not depend on how
// fast the machine is. Other values are ignored.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <string>
#include <thread>

namespace footfall::scenarios {

// Whether to show progress: `flag` > 0 (--progress) yes, < 0 (--no-progress) no, 0: only when
// stderr is a terminal.
bool progress_wanted(int flag);

// When a progress display draws: `first` after its start, then every `period` (the values
// above, or FOOTFALL_PROGRESS_PERIOD_S for both).
struct ProgressTiming {
  std::chrono::steady_clock::duration first, period;
};
ProgressTiming progress_timing(bool tty);

class ProgressLine {
 public:
  // `total`: samples of the run; `dt`: sample period [s]. Does nothing when !enabled.
  ProgressLine(std::string label, long long total, double dt, bool enabled,
               std::FILE* out = stderr);
  // Counts `unit`s (e.g. "runs", "evaluations") instead of samples: no simulated time.
  ProgressLine(std::string label, long long total, std::string unit, bool enabled,
               std::FILE* out = stderr);
  ~ProgressLine();  // stops the thread, clears the line
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;
  std::atomic<long long>* counter() { return &done_; }
  // The text of one line for `done` samples after `wall_s` seconds (for tests).
  static std::string format(const std::string& label, long long done, long long total, double dt,
                            double wall_s);
  static std::string format_count(const std::string& label, long long done, long long total,
                                  const std::string& unit, double wall_s);

 private:
  void loop();
  std::string label_;
  long long total_;
  double dt_;         // [s]; 0: counting unit_
  std::string unit_;  // empty: samples
  bool tty_;
  std::FILE* out_;
  std::atomic<long long> done_{0};
  std::mutex mu_;
  std::condition_variable cv_;
  bool stop_ = false, drawn_ = false;
  std::thread thread_;
};

}  // namespace footfall::scenarios

// The scenario suite: load every scenario file of a directory (sorted), validate them all
// first (any bad file: its messages, nothing is run, nothing written), then run every
// scenario x mode job in parallel on a std::thread pool (each run is independent and
// deterministic: its own Simbody models, sensors, estimator, controller). A progress line on
// stderr, a summary table on stdout, a JSON summary per run plus summary.json (and optionally
// CSV traces) written atomically into an output directory. The exit code is non-zero when any
// expected metric leaves its tolerance, a run fails, or the determinism check (one run
// repeated, traces compared bit for bit) finds a difference.
//
// Faults and interruption (scenarios/README.md, "Faults, interruption and resuming"):
//  - a run that stops early (CVODE failure, refused torques) is a failed run; its JSON and
//    trace are still written, marked "complete": false with the stop time and reason;
//  - summary.json is the suite's index: written when the suite starts and rewritten after
//    every finished run, it lists every run as done / failed / interrupted / running /
//    not_started, and says "complete": true only when the suite ran to its end;
//  - on the stop flag (SIGINT / SIGTERM via interrupt.hpp) no new run starts, running runs
//    stop at their next sample (status "interrupted"), finished results stay, and the exit
//    code is 128 + signal;
//  - re-running into the same --out resumes: a run whose <scenario>.<mode>.json is complete
//    and carries the same resume key (scenario file + URDF/FMU it uses + this binary + mode)
//    is read back instead of re-run (and its trace must be there, complete and with the same
//    key, when traces are asked for); every other run's old outputs are deleted before it
//    runs, so stale and new results never mix. --fresh deletes all earlier outputs first.
#pragma once

#include <atomic>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "footfall/scenarios/scenario_file.hpp"
#include "footfall/scenarios/simulation.hpp"

namespace footfall::scenarios {

// Exit codes of run_scenarios / run_suite / the CLI commands.
inline constexpr int kExitPass = 0;
inline constexpr int kExitFail = 1;      // a metric out of tolerance, a run error, determinism
inline constexpr int kExitBadInput = 2;  // a bad scenario file, an empty directory, bad options
                                         // or an output directory that cannot be created
// Stopped by a signal: 128 + the signal number (130 SIGINT, 143 SIGTERM); see interrupt.hpp.

struct SuiteOptions {
  std::string out_dir;          // "" = write nothing; created when needed
  int jobs = 0;                 // worker threads; 0 = std::thread::hardware_concurrency()
  bool write_traces = false;    // CSV trace per run (<out_dir>/<scenario>.<mode>.csv)
  bool determinism_check = false;
  // Which run to repeat: "<scenario>/<mode>" or "<scenario>" (its first mode); "" = the
  // shortest run of the suite.
  std::string determinism_run;
  std::vector<std::string> only;  // run only these scenario names (empty = all)
  bool progress = true;           // progress line on `err`
  std::ostream* out = nullptr;    // summary table; nullptr = std::cout
  std::ostream* err = nullptr;    // progress and messages; nullptr = std::cerr
  bool fresh = false;             // delete earlier outputs in out_dir first (default: resume)
  // Non-empty: every run (none resumed) also writes its estimator's input signals and the
  // in-process estimator's outputs for checking the FMU in another tool (fmu_signals.hpp).
  std::string fmu_inputs_dir;
  // Non-empty: a JUnit XML report of the runs is written there at the end (junit.hpp), whole
  // or not at all, also when runs fail or the suite is interrupted.
  std::string junit_path;
  // Keys set on every scenario file before it is validated (`--set KEY=VALUE`, `--legs`).
  ScenarioOverrides overrides;
  const std::atomic<int>* stop = nullptr;  // stop flag (interrupt.hpp); nullptr = never
};

enum class RunState : int { kNotStarted, kRunning, kDone, kFailed, kInterrupted };
// "not_started", "running", "done", "failed", "interrupted".
std::string_view run_state_name(RunState state);

struct RunReport {
  std::string scenario;  // ScenarioFile::name
  std::string file;
  control::ControlMode mode = control::ControlMode::kTimed;
  std::string run_name;  // "<scenario>/<mode>"
  double duration = 0;   // simulated time asked for [s]
  SimulationResult result;  // the trace is kept only for the determinism check
  std::vector<Check> checks;
  std::string error;     // what the run threw or why it stopped ("" = it completed)
  RunState state = RunState::kNotStarted;
  bool resumed = false;  // read back from an earlier invocation's results, not re-run
  std::string key;       // resume key ("" = none could be made: never resumed)
  std::string output_error;  // writing this run's outputs failed (the trace, then the JSON)
  // Done (complete) and every check held.
  bool passed() const;
};

struct SuiteReport {
  std::vector<std::string> file_errors;  // one message per bad file (then nothing ran)
  std::vector<RunReport> runs;           // file order, then mode order
  bool determinism_checked = false;
  bool determinism_ok = true;
  std::string determinism_run;           // the run repeated
  std::string determinism_detail;        // first difference, or "bit-identical (N samples)"
  std::vector<std::string> written;      // output files written
  std::string output_error;              // writing outputs failed (first error)
  int stop_signal = 0;                   // the signal that stopped the suite (0 = none)
  double wall_s = 0;
  int exit_code = kExitPass;
};

// *.yaml and *.yml files of `dir`, sorted by name. Throws std::runtime_error if `dir` is not
// a directory.
std::vector<std::string> list_scenario_files(const std::string& dir);

// Loads and validates every file (with `overrides` set on each); messages of bad files go to
// `errors` (one per file).
std::vector<ScenarioFile> load_scenario_files(const std::vector<std::string>& files,
                                              std::vector<std::string>& errors,
                                              const ScenarioOverrides& overrides = {});

// Runs the given scenario files (all validated first). Prints progress, the table and any
// failure details; writes the outputs.
SuiteReport run_scenarios(const std::vector<std::string>& files, const SuiteOptions& options);
// run_scenarios on list_scenario_files(dir).
SuiteReport run_suite(const std::string& dir, const SuiteOptions& options);

// The summary table (one line per run) and, below it, every failed check.
void print_summary(const SuiteReport& report, std::ostream& out);

// Bit-for-bit comparison of two traces (every double by its bit pattern, every flag and
// mode); on a difference, `where` names the first sample, leg and field.
bool traces_identical(const SimulationResult& a, const SimulationResult& b,
                      std::string* where = nullptr);

// JSON of one run (metrics, per-leg detection, force errors, locomotion, checks, how it
// ended, the resume key).
std::string run_json(const RunReport& run);
// Reads a run JSON's result back (what run_json wrote: metrics, detection, forces,
// locomotion, counters; not the trace). Throws std::runtime_error if it is not one.
SimulationResult result_from_run_json(const std::string& json_text);

// The resume key of a run: a hash over the scenario file's bytes, the URDF / FMU files the
// run uses, this executable's bytes and the mode. "" when a file cannot be read.
std::string run_resume_key(const ScenarioFile& file, control::ControlMode mode);
// FNV-1a 64 of a file's bytes as 16 hex digits; "" if it cannot be read.
std::string file_hash(const std::string& path);
// file_hash of this executable (/proc/self/exe), computed once.
const std::string& binary_hash();
// {"version": ..., "revision": ..., "id": build_id()} (build_info.hpp), for the JSON outputs.
std::string build_json();

// ---------------------------------------------------------------------------------------------
// Command-line entry points (scenarios/src/cli_commands.cpp) for scenarios/app/main.cpp.
// Both print "footfall: error: ..." on stderr for bad input and return an exit code above.

// `footfall run FILE`: one scenario file, all its modes.
int run_command(const std::string& file, const SuiteOptions& options);
// `footfall suite [DIR]`: every scenario of DIR ("" = default_suite_dir()).
int suite_command(const std::string& dir, const SuiteOptions& options);
// The suite shipped with footfall: <prefix>/share/footfall/suite when installed, else the
// source tree's scenarios/suite (model/data_paths.hpp).
std::string default_suite_dir();

}  // namespace footfall::scenarios

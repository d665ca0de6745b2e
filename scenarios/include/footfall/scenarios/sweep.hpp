// Parameter sweeps: one sweep file expands into many closed-loop runs (scenario x axis values
// x mode), run on one machine (`footfall sweep FILE --out DIR -j N`), one shard of them
// (`--shard I/N`, for a Slurm job array: sweep_slurm.hpp), and merged into one table with
// statistics (`footfall merge DIR`). The same sweep gives the same merged result whatever the
// number of shards, machines or threads and whatever the order runs finish in.
//
// The sweep file (YAML, strict like scenario files: unknown keys, wrong types and bad values
// are errors naming the file, line and key):
//
//   name: cutoffs                  # default: the file's stem; [A-Za-z0-9_.-], <= 64 chars
//   base: paper_flat_trot.yaml     # scenario file(s), relative to the sweep file; a list too
//   modes: [timed, event]          # default: each base's own modes
//   set:                           # fixed overrides of scenario keys (dotted paths)
//     duration: 4
//   grid:                          # a full grid over scenario keys (dotted paths) ...
//     seed: range(0, 10)           #   range(a, b[, step]): integers a, a + step, ... < b
//     estimator.cutoff_hz: [10, 15, 30]
//   random:                        # ... or a random design (not both)
//     samples: 100                 #   points
//     seed: 7                      #   of the design (exact arithmetic on 64-bit draws, so
//     axes:                        #   every shard on every machine expands the same design)
//       estimator.cutoff_hz: {uniform: [10, 30]}
//       seed: {integers: [0, 1000000]}      # inclusive
//       sensors.encoder_counts: {choice: [1024, 4096]}
//
// Every value is applied to the base scenario's YAML (creating maps as needed), `modes` is
// set to the run's one mode and `expect:` is dropped (a sweep measures; it asserts nothing);
// the result is the run's *resolved scenario*, validated by the scenario parser itself
// (scenario_file.hpp), so a bad axis value gets the parser's message with the sweep file's
// name. The run's id is a hash of the resolved scenario, the files it uses (URDF, FMU) and
// this executable (binary_hash): `<DIR>/runs/<id>.yaml` is the resolved scenario,
// `<DIR>/runs/<id>.json` its result (run_json plus the sweep's fields), each written whole.
// `<DIR>/sweep.json` is the manifest: sweep name and file hash, the binary, every run's id,
// base, mode and axis values, in expansion order.
//
// Shards: run i (expansion order) belongs to shard i mod N. --resume skips a run whose result
// file exists and carries the same id (the id changes with the binary, the scenario or any
// axis value, so stale results never count).
#pragma once

#include <atomic>
#include <cstdint>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include "footfall/control/locomotion.hpp"

namespace footfall::scenarios {

inline constexpr int kMaxSweepRuns = 1000000;  // runs one sweep file may expand to

struct SweepAxisValue {
  std::string key;    // dotted scenario key, e.g. "estimator.cutoff_hz"
  std::string value;  // as YAML scalar text, e.g. "15"
};

struct SweepRun {
  int index = 0;             // expansion order
  std::string id;            // 16 hex digits
  std::string base;          // the base scenario file (as resolved)
  std::string base_name;     // its `name:`
  control::ControlMode mode = control::ControlMode::kTimed;
  std::vector<SweepAxisValue> axes;  // the point's values, sweep file order
  std::string resolved_yaml;         // the resolved scenario
};

struct Sweep {
  std::string path, name, file_hash;  // the sweep file
  std::vector<std::string> axis_keys; // grid or random axes, file order
  std::vector<SweepRun> runs;         // expansion order
};

// Reads, expands and validates every run (throws ScenarioError naming the sweep file, or the
// base file, with line and key).
Sweep load_sweep(const std::string& path);

struct SweepOptions {
  std::string out_dir;       // required
  int jobs = 0;              // threads; 0 = all cores
  int shard = 0, shards = 1; // run this shard of shards
  bool resume = false;       // skip runs whose result carries the same id
  bool progress = true;      // one line per finished run on err
  const std::atomic<int>* stop = nullptr;
};

struct SweepReport {
  int ran = 0, resumed = 0, failed = 0;  // of this shard's runs
  std::vector<std::string> failed_ids;
  int exit_code = 0;  // 0, 1 (a run failed or a write failed), 2 (bad input), 128 + signal
};

// Runs this shard's runs of `sweep` (writing the manifest and each run's files).
SweepReport run_sweep(const Sweep& sweep, const SweepOptions& options, std::ostream& out,
                      std::ostream& err);

// "I/N" -> (I, N) with 0 <= I < N <= kMaxSweepRuns; throws std::invalid_argument.
std::pair<int, int> parse_shard(const std::string& text);

// ---- Slurm ----
// `footfall sweep FILE --out DIR --slurm`: writes DIR/sweep.json (the manifest) and
//   DIR/slurm/sweep.sbatch  a job array, one task per shard (--array=0-(N-1)[%K]); task i runs
//                           `footfall sweep FILE --out DIR --shard i/N --resume` with this
//                           executable (absolute paths), logs DIR/slurm/logs/shard_<i>.{out,err}
//   DIR/slurm/merge.sbatch  `footfall merge DIR`, log DIR/slurm/logs/merge.out
// and with --submit runs `sbatch --parsable` on the first and `sbatch --parsable
// --dependency=afterok:<array job>` on the second, printing both job ids. Nothing of this is
// needed to run a sweep locally.
struct SlurmOptions {
  int shards = 0;            // array tasks; 0 = min(runs, 1000)
  int array_max = 0;         // at most this many tasks at once (%K); 0 = no limit
  std::string partition;     // "" = the cluster's default
  std::string time_limit;    // per task, Slurm's format (e.g. 2:00:00); "" = the default
  int cpus_per_task = 1;     // threads per task (-j)
  bool submit = false;
  std::string sbatch = "sbatch";  // the program (tests may point elsewhere)
};

struct SlurmReport {
  std::string array_script, merge_script;
  std::string array_job, merge_job;  // ids when submitted
  int exit_code = 0;                 // 0, 1 (sbatch failed), 2 (bad input)
};

SlurmReport write_slurm(const Sweep& sweep, const std::string& out_dir, const SlurmOptions& options,
                        std::ostream& out, std::ostream& err);
// Writes DIR/sweep.json for `sweep` (what run_sweep and write_slurm write first).
void write_manifest(const Sweep& sweep, const std::string& out_dir);

// ---- merge ----

struct MergeOptions {
  std::string dir;             // a sweep's --out
  bool plots = true;           // <dir>/plots/<metric>_vs_<axis>.png (gnuplot)
  std::string junit_path;      // non-empty: a JUnit XML report, one case per run id (junit.hpp)
};

struct MergeReport {
  int runs = 0, merged = 0;
  std::vector<std::string> missing_ids, failed_ids;
  std::vector<std::string> written;
  int exit_code = 0;  // 0 all runs merged; 1 some missing or failed; 2 bad input
};

// Merges <dir>/runs/*.json by run id into <dir>/merged.csv, merged.json and stats.md (per
// axis value: n, mean, standard deviation, 95 % confidence interval of each reported metric;
// missing and failed runs by id). Refuses results of another binary or sweep file.
MergeReport merge_sweep(const MergeOptions& options, std::ostream& out, std::ostream& err);

// ---- the commands (scenarios/app/main.cpp) ----
struct SweepCommandOptions {
  std::string file;
  SweepOptions run;            // out_dir, jobs, resume, progress, stop
  std::string shard = "0/1";   // I/N
  bool slurm = false;          // write (and with slurm_options.submit, submit) Slurm scripts
  SlurmOptions slurm_options;
};
// Exit codes: 0 done, 1 a run or write failed, 2 bad input (message names the file and key),
// 128 + signal when interrupted.
int sweep_command(const SweepCommandOptions& options, std::ostream& out, std::ostream& err);
int merge_command(const MergeOptions& options, std::ostream& out, std::ostream& err);

// Student's t quantile t_{p, nu} (p in (0, 1), nu >= 1 degrees of freedom).
double student_t_quantile(double p, double nu);

// The metrics merge reports per axis value (names of metric_table(); absent ones skipped).
const std::vector<std::string>& sweep_report_metrics();

}  // namespace footfall::scenarios

// The continuous-vs-discrete observer comparison (paper Section III, Fig. 3): closed-loop runs
// in which the three observers see identical sampled signals (estimator::ObserverBank inside
// the master loop), and sweeps ("axes") that show where the discrete observer's advantage
// grows and what hides it:
//   baseline        the paper scenario (scenarios/suite/paper_flat_trot.yaml) as it is
//   cutoff, sample period, encoder, sensor noise, joint friction, ideal, gait
//                   one effect at a time (the first table of the README)
//   rotors          the estimator's rotor model: armature (baseline) / exact
//                   (SimulationConfig::estimator_rotors; the plant spins exact rotors), and
//                   exact with ideal sensors and no friction (only the discretization left)
//   friction compensation
//                   estimator.friction_compensation on, with mismatch factor s = 1 (the
//                   plant's nominal friction) and 0.5
//   trunk state     truth plus white noise (sensors.trunk_state: truth_noise) against the
//                   Kalman filter of the baseline
//   swing speed     a faster, higher swing (trot period 0.4 s, apex 0.16 m) in place
//   realistic       the Cheetah 3 configuration (realistic() in compare_observers.cpp and the
//                   README, "Observer comparison in the loop": which effects are on and why)
//                   at the paper scenario's swing and at the fast swing (the target row)
// The rows of the first four new axes run for a short duration (observer_comparison_jobs);
// the realistic rows run the full scenario. With `full` (base.duration): the remaining
// values of those axes (lumped rotors, two more trunk-state noise levels, two more swings),
// the swing-speed grid (period x apex height) for the realistic and the ideal
// configurations, the realistic configuration at the fast swing with one effect changed at a
// time (the decomposition: rotor model, friction compensation and its mismatch, trunk state,
// actuator, plant friction, sensor noise, encoder resolution) and with four other seeds.
// The metric of every row is ForceErrors (simulation.hpp); the ratio reported is the settled
// swing's continuous / discrete RMS.
#pragma once

#include <atomic>
#include <cstdio>
#include <string>
#include <vector>

#include "footfall/scenarios/simulation.hpp"

namespace footfall::scenarios {

struct ObserverComparisonRow {
  std::string sweep;  // the axis: "baseline", "cutoff", "rotors", "swing speed", ...
  std::string value;  // the swept value, printable
  ForceErrors force;  // per observer kind
  bool fell = false;
  double duration = 0;  // simulated time of the run [s]
};

// One run of the comparison: its axis, value and full config.
struct ObserverComparisonJob {
  std::string sweep, value;
  SimulationConfig config;
};

// The rows' configurations, derived from `base`. Rows of the rotor, friction-compensation,
// trunk-state and swing-speed axes run for `short_duration` [s] when > 0 and shorter than
// base.duration (they keep base.settle); every other row keeps base.duration. `full` adds
// the long sweeps (header comment).
std::vector<ObserverComparisonJob> observer_comparison_jobs(const SimulationConfig& base,
                                                            bool full = false,
                                                            double short_duration = 3.0);

// The axes a job list has, in order of first appearance.
std::vector<std::string> observer_comparison_axes(const std::vector<ObserverComparisonJob>& jobs);

// Keeps the jobs whose axis is in `axes` (comma-separated names, e.g. "baseline,rotors").
// Throws std::invalid_argument naming an unknown axis and listing the known ones.
std::vector<ObserverComparisonJob> select_axes(std::vector<ObserverComparisonJob> jobs,
                                               const std::string& axes);

struct ObserverComparisonOptions {
  int threads = 1;
  // A progress line on `progress_out` (scenarios' ProgressLine over all runs' samples).
  bool progress = false;
  std::FILE* progress_out = stderr;
};

// Runs the jobs (on up to options.threads threads; results in job order, each run
// deterministic). Throws std::runtime_error naming the row if a run fails or stops.
std::vector<ObserverComparisonRow> run_observer_comparison(
    const std::vector<ObserverComparisonJob>& jobs, const ObserverComparisonOptions& options);

// observer_comparison_jobs(base) (the default set), run on `threads` threads, no progress.
std::vector<ObserverComparisonRow> compare_observers(const SimulationConfig& base, int threads);

// The paper scenario, defined once: scenarios/suite/paper_flat_trot.yaml (the paper's
// Section V-A study: slow, long-period trot in place on flat ground, Table I parameters, the
// tuned covariances, default sensors, 15 Hz, 1 kHz). The suite, the main job and the observer
// comparison all run this file (path: default_suite_dir(), FOOTFALL_SUITE_DIR of the build).
std::string paper_scenario_path();
// Its config for one mode (name "paper_flat_trot/<mode>"); throws ScenarioError if the file is
// missing or invalid.
SimulationConfig paper_scenario_config(control::ControlMode mode);

// The comparison's base: the paper scenario (timed), with `duration` [s] when > 0 (else the
// file's), no trace.
SimulationConfig observer_comparison_base(double duration = 0.0);

// Markdown table of the rows (swing, settled swing, stance RMS per observer, the settled
// ratio, the run's simulated time).
std::string observer_comparison_markdown(const std::vector<ObserverComparisonRow>& rows);

}  // namespace footfall::scenarios

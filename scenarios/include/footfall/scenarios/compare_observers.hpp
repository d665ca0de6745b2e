// The continuous-vs-discrete observer comparison (paper Section III, Fig. 3): closed-loop runs
// in which the three observers see identical sampled signals (estimator::ObserverBank inside
// the master loop), and sweeps over the cutoff frequency, the sample period, the encoder
// resolution, the trunk-velocity noise and the gait, to show where the discrete observer's
// advantage grows and where sensor noise hides it.
#pragma once

#include <string>
#include <vector>

#include "footfall/scenarios/simulation.hpp"

namespace footfall::scenarios {

struct ObserverComparisonRow {
  std::string sweep;  // "baseline", "cutoff", "sample period", "encoder", "velocity noise", "gait"
  std::string value;  // the swept value, printable
  ForceErrors force;  // per observer kind
  bool fell = false;
};

// The runs of the comparison, derived from `base` (run on up to `threads` threads; results in
// a fixed order, each run deterministic).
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

// Markdown table of the rows (swing, settled swing, stance RMS per observer, ratios).
std::string observer_comparison_markdown(const std::vector<ObserverComparisonRow>& rows);

}  // namespace footfall::scenarios

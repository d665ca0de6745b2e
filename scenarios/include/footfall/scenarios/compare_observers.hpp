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

// The paper-like base: slow trot in place on flat ground, default sensors, 15 Hz, 1 kHz.
SimulationConfig observer_comparison_base(double duration = 4.0);

// Markdown table of the rows (swing, settled swing, stance RMS per observer, ratios).
std::string observer_comparison_markdown(const std::vector<ObserverComparisonRow>& rows);

}  // namespace footfall::scenarios

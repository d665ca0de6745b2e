// Controller timing in the real master loop, timed mode, on the paper scenario
// (scenarios/suite/paper_flat_trot.yaml: 0.8 s trot in place, duty 0.5), 3 s: the swing lands
// on the scheduled touchdown (landing cut, swing.hpp) and the stance unloads before the
// scheduled lift-off (unload_fraction, locomotion.hpp). Each test also runs the old behaviour,
// to show it can fail. Timed mode: the estimator runs but does not steer the legs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "closed_loop_test_util.hpp"
#include "footfall/scenarios/compare_observers.hpp"
#include "footfall/scenarios/scenario_file.hpp"

namespace footfall::scenarios::test {
namespace {

SimulationConfig paper_gait() {
  SimulationConfig cfg =
      load_scenario_file(paper_scenario_path()).config_for(control::ControlMode::kTimed);
  cfg.duration = 3.0;
  cfg.settle = 1.0;
  cfg.record_trace = false;
  return cfg;
}

// The Table I force-model mean (40 N) is where the detector's force model reads 50 %: a foot
// that still carries more at the scheduled lift-off is reported in contact after it.
constexpr double kLiftoffForceBound_N = 40.0;

TEST(TimingClosedLoop, StanceUnloadsBeforeScheduledLiftoff) {
  SimulationConfig cfg = paper_gait();
  const SimulationResult r = run_closed_loop("unload_0.1", cfg);
  ASSERT_FALSE(r.locomotion.fell);
  ASSERT_GE(r.locomotion.scheduled_liftoffs, 8);  // 2 s after settle, 4 legs, 0.8 s cycle: 10
  EXPECT_LT(r.locomotion.max_liftoff_force, kLiftoffForceBound_N);  // measured 37.2 N

  cfg.controller.unload_fraction = 0.0;  // the old controller: full load at the lift-off
  const SimulationResult old = run_closed_loop("no_unloading", cfg);
  EXPECT_GT(old.locomotion.max_liftoff_force, 100.0);  // measured 243 N
}

TEST(TimingClosedLoop, SwingLandsOnScheduledTouchdown) {
  SimulationConfig cfg = paper_gait();
  const SimulationResult r = run_closed_loop("landing_cut", cfg);
  ASSERT_FALSE(r.locomotion.fell);
  const EdgeDelays& td = r.detection.touchdown_vs_schedule;
  ASSERT_GE(td.count, 8);
  // "A few ms" (true touchdown after the schedule: the foot lags its target; measured mean
  // +1.4 ms, range [0, 2] ms); bounds 5 ms mean, 8 ms for any touchdown. The uncut curve this replaced landed 36 ms early on average.
  EXPECT_LT(std::abs(td.mean_s), 0.005);
  EXPECT_LT(std::max(std::abs(td.min_s), std::abs(td.max_s)), 0.008);

  // Without the landing cut (depth 0) the same check fails: measured mean -13.3 ms (the foot
  // reaches the ground before the schedule).
  cfg.controller.swing.touchdown_depth = 0.0;
  const SimulationResult uncut = run_closed_loop("no_landing_depth", cfg);
  EXPECT_GT(std::abs(uncut.detection.touchdown_vs_schedule.mean_s), 0.005);
}

}  // namespace
}  // namespace footfall::scenarios::test

// Closed-loop trotting in the real master loop (run_simulation: sensors, trunk-state filter,
// estimator; short runs, the 20 s runs are the suite's job), timed mode. Outside facts: a
// trot in place keeps the trunk over its start; a commanded 0.5 m/s is reached on average.
#include <gtest/gtest.h>

#include <cmath>

#include "closed_loop_test_util.hpp"

namespace footfall::scenarios::test {
namespace {

TEST(TrotClosedLoop, TimedTrotInPlace) {
  const SimulationResult r =
      run_closed_loop("timed_in_place", closed_loop_config(control::ControlMode::kTimed, 3.0, 1.0));
  const LocomotionMetrics& l = r.locomotion;
  EXPECT_FALSE(l.fell);
  EXPECT_LT(l.max_height_dev, 0.03);
  EXPECT_LT(l.max_roll_deg, 5.0);
  EXPECT_LT(l.max_pitch_deg, 5.0);
  // Travel over the 2 s after settle below 0.15 m.
  EXPECT_LT(std::abs(l.mean_vx) * (l.t_end - 1.0), 0.15);
  EXPECT_EQ(l.qp_fallbacks, 0);
}

TEST(TrotClosedLoop, TimedTrotForward) {
  SimulationConfig cfg = closed_loop_config(control::ControlMode::kTimed, 3.0, 1.0);
  cfg.command.v_forward = 0.5;
  const SimulationResult r = run_closed_loop("timed_forward", cfg);
  const LocomotionMetrics& l = r.locomotion;
  EXPECT_FALSE(l.fell);
  EXPECT_LT(l.max_height_dev, 0.03);
  // Cheetah 3's spinning rotors (reflected inertia 1.5-3.5x the legs') roll and pitch the
  // forward trot more than lumped rotors would; 8 deg as before the move (measured: printed).
  EXPECT_LT(l.max_roll_deg, 8.0);
  EXPECT_LT(l.max_pitch_deg, 8.0);
  EXPECT_NEAR(l.mean_vx, 0.5, 0.1);
  EXPECT_EQ(l.qp_fallbacks, 0);
}

}  // namespace
}  // namespace footfall::scenarios::test

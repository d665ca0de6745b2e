// The in-loop settled-swing metric separates the observers where the paper says it should:
// with ideal sensors, no joint friction and an estimator whose model matches the plant's
// rotors, the discrete observer's settled-swing error is clearly below the continuous one's
// (paper Fig. 3: 4.1 N vs 8.7 N, 2.1x on the robot). Measured on the paper scenario: exact
// rotors in both models 0.6 / 0.3 N (1.84x), rotors lumped in both 0.2 / 0.1 N (1.57x); with
// the estimator's armature approximation of the exact plant's rotors the order flips (0.60x:
// MIT's rotor data are unbalanced, which the armature model cannot express; README,
// "Observer comparison"). Bounds: 1.5x and 1.3x (measured minus ~0.3).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "footfall/scenarios/compare_observers.hpp"
#include "footfall/scenarios/scenario_file.hpp"
#include "footfall/scenarios/simulation.hpp"

namespace fsc = footfall::scenarios;

namespace {

fsc::SimulationResult run_ideal(const std::string& plant_rotors, const std::string& estimator_rotors) {
  const std::string yaml = R"(name: ideal
duration: 6
settle: 1
terrain: {kind: flat}
gait: {type: trot, period: 0.8}
robot: {joint_friction: false, rotors: )" + plant_rotors + R"(}
estimator: {rotors: )" + estimator_rotors + R"(}
sensors:
  encoder_counts: 1073741824
  noise: {torque: 0, orientation: 0, gyro: 0, gyro_bias: 0, position: 0, velocity: 0, accel: 0, accel_bias: 0}
modes: [timed]
)";
  fsc::SimulationConfig cfg = fsc::parse_scenario(yaml, "<observer gap test>")
                                 .config_for(footfall::control::ControlMode::kTimed);
  cfg.record_trace = false;
  const fsc::SimulationResult r = fsc::run_simulation(cfg);
  EXPECT_TRUE(r.complete);
  EXPECT_FALSE(r.locomotion.fell);
  return r;
}

double ratio(const fsc::SimulationResult& r) {
  const auto& s = r.force.swing_settled;
  return s[static_cast<int>(footfall::estimator::ObserverKind::kContinuous)] /
         s[static_cast<int>(footfall::estimator::ObserverKind::kDiscrete)];
}

}  // namespace

TEST(ObserverGap, DiscreteBeatsContinuousWithIdealSensorsAndMatchedRotors) {
  const fsc::SimulationResult exact = run_ideal("exact", "exact");
  EXPECT_GT(ratio(exact), 1.5) << "settled-swing continuous / discrete, exact rotors";
  const fsc::SimulationResult lumped = run_ideal("lumped", "lumped");
  EXPECT_GT(ratio(lumped), 1.3) << "settled-swing continuous / discrete, lumped rotors";
  std::printf("settled-swing continuous / discrete: exact rotors %.2f, lumped rotors %.2f\n",
              ratio(exact), ratio(lumped));
}

// The realistic Cheetah 3 configuration of `compare-observers` (every plant effect on, default
// sensor noise, Kalman trunk state, the estimator's rotors exact and the nominal friction
// compensated, 16384-count encoders) at the fast swing (0.4 s trot, 0.16 m apex): the
// discrete observer's settled-swing error is about half the continuous one's (the paper's
// 2.1x); with the friction compensation off, the unmodelled 1 N m dry friction is the floor of
// both and the gap disappears. Measured (README, "Observer comparison in the loop"): 2.00 on
// this 3 s run (1.04 without the compensation), 1.89 on 6 s (1.80-2.15 over seeds 1-5);
// compensation off 1.05 on 6 s. Bounds: > 1.6 (the seed spread below the 6 s mean of 1.95
// minus ~0.3) and < 1.3.
TEST(ObserverGap, RealisticFastSwingNeedsTheFrictionCompensation) {
  fsc::SimulationConfig base = fsc::observer_comparison_base(3.0);
  const auto jobs = fsc::select_axes(fsc::observer_comparison_jobs(base), "realistic");
  ASSERT_EQ(jobs.size(), 2u);
  fsc::SimulationConfig cfg = jobs[1].config;  // the fast swing
  ASSERT_EQ(cfg.controller.gait.period_s, 0.4);
  const fsc::SimulationResult on = fsc::run_simulation(cfg);
  ASSERT_TRUE(on.complete);
  EXPECT_FALSE(on.locomotion.fell);
  cfg.estimator.friction_compensation.enabled = false;
  const fsc::SimulationResult off = fsc::run_simulation(cfg);
  ASSERT_TRUE(off.complete);
  EXPECT_GT(ratio(on), 1.6) << "realistic, fast swing";
  EXPECT_LT(ratio(off), 1.3) << "realistic, fast swing, friction compensation off";
  std::printf("realistic fast swing: ratio %.2f with friction compensation, %.2f without\n",
              ratio(on), ratio(off));
}

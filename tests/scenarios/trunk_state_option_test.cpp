// The scenario file's trunk-state keys (scenarios/README.md, "Trunk state"): defaults, values,
// and clear errors for bad ones (strict schema).
#include <gtest/gtest.h>

#include <string>

#include "footfall/scenarios/scenario_file.hpp"

namespace footfall::scenarios {
namespace {

std::string error_of(const std::string& text) {
  try {
    (void)parse_scenario(text, "t.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "no error";
}

TEST(TrunkStateOption, DefaultIsKalmanAndKeysAreRead) {
  EXPECT_EQ(parse_scenario("name: a\n", "a.yaml").config.trunk_state, TrunkStateSource::kKalman);
  const ScenarioFile sf = parse_scenario(
      "name: b\nsensors:\n  trunk_state: truth_noise\n  noise: {accel: 0.2, accel_bias: 0}\n"
      "  state_estimator: {foot_height_rows: false, accel_bias_states: false, accel_noise: 2,\n"
      "                    foot_stance_noise: 0.05, kinematic_velocity_stance_std: 0.3}\n",
      "b.yaml");
  const SimulationConfig& c = sf.config;
  EXPECT_EQ(c.trunk_state, TrunkStateSource::kTruthNoise);
  EXPECT_EQ(c.plant.sensors.accel_noise_std, 0.2);
  EXPECT_EQ(c.plant.sensors.accel_bias_std, 0.0);
  EXPECT_FALSE(c.state_estimator.use_foot_height);
  EXPECT_FALSE(c.state_estimator.estimate_accel_bias);
  EXPECT_EQ(c.state_estimator.accel_noise_std, 2.0);
  EXPECT_EQ(c.state_estimator.foot_stance_noise_std, 0.05);
  EXPECT_EQ(c.state_estimator.kinematic_velocity_stance_std, 0.3);
}

TEST(TrunkStateOption, BadValuesNameTheKey) {
  const std::string e1 = error_of("sensors: {trunk_state: gps}\n");
  EXPECT_NE(e1.find("sensors.trunk_state"), std::string::npos) << e1;
  EXPECT_NE(e1.find("kalman, truth_noise"), std::string::npos) << e1;
  const std::string e2 = error_of("sensors: {state_estimator: {accel_noise: -1}}\n");
  EXPECT_NE(e2.find("sensors.state_estimator.accel_noise"), std::string::npos) << e2;
  const std::string e3 = error_of("sensors: {state_estimator: {bias: true}}\n");
  EXPECT_NE(e3.find("sensors.state_estimator"), std::string::npos) << e3;
  EXPECT_NE(e3.find("bias"), std::string::npos) << e3;
}

}  // namespace
}  // namespace footfall::scenarios

// The plant under faults: a NaN torque is refused before it reaches CVODE (naming the joint,
// the plant unchanged and still usable); an absurdly stiff contact makes CVODE give up with
// an IntegrationError that carries the time, and the plant stays at its last good sample.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "footfall/model/plant.hpp"
#include "footfall/model/robot_description.hpp"
#include "footfall/model/terrain.hpp"
#include "standing_robot.hpp"

namespace fm = footfall::model;

namespace {

using StandingRobot = fm::test::StandingRobot;

}  // namespace

TEST(PlantFaults, NanTorqueIsRefusedAndThePlantStaysUsable) {
  StandingRobot s(1e5);
  fm::Plant plant(*s.model, s.q0, Eigen::VectorXd::Zero(s.model->nu()));
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(fm::kNumJoints);
  plant.set_joint_torques(tau);
  plant.advance_to(0.001);
  const Eigen::VectorXd q_before = plant.q();
  Eigen::VectorXd bad = tau;
  bad[7] = std::numeric_limits<double>::quiet_NaN();
  try {
    plant.set_joint_torques(bad);
    FAIL() << "NaN torque accepted";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("joint torque 7 (RR hip) is nan at t = 0.001 s"), std::string::npos) << m;
  }
  bad[7] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(plant.set_joint_torques(bad), std::invalid_argument);
  EXPECT_EQ(plant.joint_torques(), tau);  // the last good torques are still held
  EXPECT_EQ(plant.q(), q_before);
  plant.advance_to(0.002);  // and the plant goes on
  EXPECT_TRUE(plant.q().allFinite());
  EXPECT_EQ(plant.time(), 0.002);
}

TEST(PlantFaults, AbsurdlyStiffContactIsAnIntegrationErrorWithTheTime) {
  // 1e300 N/m: the contact force overflows at the first touchdown, the right-hand side turns
  // non-finite, CVODE retries with smaller steps and gives up within its step budget (200
  // per sample here; the default 20000 takes ~17 s to get there). (At 1e15 N/m a passive
  // drop is NOT caught: CVODE steps over the impact with the default tolerances and the robot
  // bounces 5 cm up, so a plausible-looking run is no proof of a sane contact; in closed loop
  // 1e15 fails with CV_CONV_FAILURE, see tests/scenarios/fault_integration_test.cpp.)
  StandingRobot s(1e300);
  fm::IntegratorConfig ic;
  ic.max_steps = 200;
  fm::Plant plant(*s.model, s.q0, Eigen::VectorXd::Zero(s.model->nu()), ic);
  plant.set_joint_torques(Eigen::VectorXd::Zero(fm::kNumJoints));
  double last_good = 0;
  bool failed = false;
  for (int k = 1; k <= 200 && !failed; ++k) {
    try {
      plant.advance_to(k * 1e-3);
      last_good = k * 1e-3;
    } catch (const fm::IntegrationError& e) {
      failed = true;
      EXPECT_GT(e.time(), last_good);
      EXPECT_LE(e.time(), k * 1e-3);
      EXPECT_LT(e.flag(), 0);
      EXPECT_NE(std::string(e.what()).find("CVODE failed at t = "), std::string::npos) << e.what();
    }
  }
  ASSERT_TRUE(failed) << "CVODE integrated a 1e300 N/m contact; t = " << plant.time()
                      << " s, foot 0 penetration " << plant.contacts()[0].penetration
                      << " m, normal force " << plant.contacts()[0].normal_force << " N";
  // The plant stays at the last good sample, with a finite state.
  EXPECT_EQ(plant.time(), last_good);
  EXPECT_TRUE(plant.q().allFinite());
  EXPECT_TRUE(plant.u().allFinite());
  EXPECT_GT(plant.stats().steps, 0);
}

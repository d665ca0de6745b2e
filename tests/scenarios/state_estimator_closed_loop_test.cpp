// The trunk state estimator in the loop (sensors.trunk_state: kalman) and what it needs from
// the plant: the accelerometer against free fall, the filter's leg kinematics against finite
// differences of the estimator's own foot positions, and the drift over a 20 s paper trot.
// Measured numbers are printed; bounds are about 10x (or the stated margin) above them.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <string>

#include "footfall/estimator/state_estimator.hpp"
#include "footfall/model/plant.hpp"
#include "footfall/model/rigid_body_terms.hpp"
#include "footfall/model/robot_description.hpp"
#include "footfall/model/sensors.hpp"
#include "footfall/scenarios/scenario_file.hpp"
#include "footfall/scenarios/simulation.hpp"

namespace footfall::scenarios {
namespace {

namespace fe = footfall::estimator;
namespace fm = footfall::model;

// Outside fact: a free multibody at rest with zero joint torques and no contact falls as one
// rigid body, every point with acceleration g_W = (0, 0, -9.81); an accelerometer in free fall
// reads zero specific force, so the sensor's output is its bias alone (noise off).
TEST(StateEstimatorLoop, AccelerometerReadsOnlyItsBiasInFreeFall) {
  const fm::RobotModel model(fm::load_quadruped(fm::embedded_cheetah3_urdf()));
  const Eigen::Quaterniond R(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, -1, 2).normalized()));
  Eigen::VectorXd joints(fm::kNumJoints);
  for (int leg = 0; leg < fm::kNumLegs; ++leg) joints.segment<3>(3 * leg) << 0.1, -0.8, 1.6;
  fm::Plant plant(model, model.make_q(R, Eigen::Vector3d(0, 0, 5), joints),
                  Eigen::VectorXd::Zero(model.nu()));
  fm::SensorParams sp;
  sp.accel_noise_std = 0.0;
  fm::Sensors sensors(sp);
  double worst_a = 0, worst_f = 0;
  for (int k = 0; k <= 100; ++k) {
    fm::TrueSample truth = plant.true_sample();
    truth.t = k * sp.dt;
    truth.a_WB = plant.udot().segment<3>(3);
    const fm::MeasuredSample m = sensors.sample(truth);
    worst_a = std::max(worst_a, (truth.a_WB - Eigen::Vector3d(0, 0, -9.81)).norm());
    worst_f = std::max(worst_f, (m.f_B - sensors.accel_bias()).norm());
    plant.advance_to((k + 1) * sp.dt);
  }
  std::printf("free fall: max |a_WB - g| %.3g m/s^2, max |f_B - bias| %.3g m/s^2 (bias %.3g)\n",
              worst_a, worst_f, sensors.accel_bias().norm());
  EXPECT_GT(sensors.accel_bias().norm(), 0.0);
  // Measured: both at the integrator's tolerance level (printed above).
  EXPECT_LT(worst_a, 1e-6);
  EXPECT_LT(worst_f, 1e-6);
}

// Outside fact: rdot = d/dt (p_WF - p_WB). leg_kinematics builds it as J qd + w_W x r from the
// estimator's dynamics terms (J_leg, p_WF); a central difference of r along a motion with
// joint rates qd and trunk angular velocity w_W (World axes: R(t) = exp(t [w_W]x) R0) must
// agree to O(h^2).
TEST(StateEstimatorLoop, LegKinematicsVelocityMatchesFiniteDifferences) {
  const fm::RobotDescription robot = fm::load_quadruped(fm::embedded_cheetah3_urdf());
  fm::RigidBodyTerms terms(robot);
  const Eigen::Quaterniond R0(Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.2, 1, -0.5).normalized()));
  const Eigen::Vector3d p_WB(0.3, -0.1, 0.55), w_W(0.7, -0.4, 1.1);
  Eigen::Matrix<double, 12, 1> q0, qd;
  for (int j = 0; j < 12; ++j) {
    q0[j] = (j % 3 == 0 ? 0.1 : (j % 3 == 1 ? -0.8 : 1.6)) + 0.05 * j;
    qd[j] = 0.3 * std::sin(1.0 + j);
  }
  const auto r_at = [&](double t, fe::StateEstimatorInput& in, fe::DynamicsTerms& dyn) {
    const Eigen::Quaterniond R =
        Eigen::Quaterniond(Eigen::AngleAxisd(t * w_W.norm(), w_W.normalized())) * R0;
    Eigen::VectorXd q(19), u = Eigen::VectorXd::Zero(18), tau = Eigen::VectorXd::Zero(12);
    q.head<4>() << R.w(), R.x(), R.y(), R.z();
    q.segment<3>(4) = p_WB;
    q.tail<12>() = q0 + t * qd;
    u.head<3>() = w_W;
    u.tail<12>() = qd;
    terms.compute(q, u, tau, dyn);
    fe::leg_kinematics(dyn, p_WB, w_W, qd, in);
  };
  fe::StateEstimatorInput in0, inp, inm;
  fe::DynamicsTerms dyn;
  const double h = 1e-5;
  r_at(0.0, in0, dyn);
  r_at(h, inp, dyn);
  r_at(-h, inm, dyn);
  double worst = 0;
  for (int leg = 0; leg < fe::kNumLegs; ++leg) {
    const Eigen::Vector3d fd = (inp.r_W[leg] - inm.r_W[leg]) / (2 * h);
    worst = std::max(worst, (in0.rdot_W[leg] - fd).norm());
  }
  std::printf("leg kinematics: max |rdot - central difference| %.3g m/s\n", worst);
  // Measured 6e-11 m/s (h^2 and round-off / h).
  EXPECT_LT(worst, 1e-8);
}

SimulationConfig paper_trot(double duration, TrunkStateSource source) {
  const ScenarioFile sf =
      load_scenario_file(std::string(FOOTFALL_SOURCE_DIR) + "/scenarios/suite/paper_flat_trot.yaml");
  SimulationConfig cfg = sf.config_for(control::ControlMode::kTimed);
  cfg.duration = duration;
  cfg.record_trace = false;
  cfg.trunk_state = source;
  return cfg;
}

// 20 s of the paper trot with the filter in the loop: the trunk state the estimator and the
// controller get stays near the truth. The horizontal position is a random walk of the whole
// robot (nothing measures it absolutely), so its bound is a drift bound; z is held by the
// foot-height rows; v has no drift (stance-foot kinematics). Compared with truth plus noise
// (whose RMS is the sensors' noise std: 5 mm, 2 cm/s per axis, an outside check of the
// metric).
TEST(StateEstimatorLoop, TrotDriftIsBoundedOver20Seconds) {
  const SimulationResult k = run_simulation(paper_trot(20.0, TrunkStateSource::kKalman));
  ASSERT_TRUE(k.complete);
  ASSERT_FALSE(k.locomotion.fell);
  const TrunkStateErrors& e = k.trunk_state;
  std::printf("kalman 20 s trot: position rms (%.3g, %.3g, %.3g) m, max |error| %.3g m; velocity "
              "rms (%.3g, %.3g, %.3g) m/s; accuracy %.4f\n",
              e.position_rms.x(), e.position_rms.y(), e.position_rms.z(), e.position_max_norm,
              e.velocity_rms.x(), e.velocity_rms.y(), e.velocity_rms.z(), k.detection.accuracy);
  EXPECT_EQ(e.samples, 19001);
  // Measured: max |position error| 8.3 cm (the horizontal walk: the gyro bias, 5e-3 rad/s per
  // axis in the sensor model and not estimated, times the ~0.45 m lever of the stance feet
  // biases the kinematic velocity by ~2-3 mm/s), z RMS 2.0 mm (the feet sink ~2 mm into the
  // penalty contact, which the foot-height rows do not know), velocity RMS <= 3.8 mm/s per axis
  // (truth plus noise: 2 cm/s). Bounds: 3x the drift, 5x the height, 10x the velocity.
  EXPECT_LT(e.position_max_norm, 0.25);
  EXPECT_LT(e.position_rms.z(), 0.01);
  EXPECT_LT(e.velocity_rms.maxCoeff(), 0.04);

  // The drift's cause: the same run with a bias-free gyro.
  SimulationConfig no_gyro_bias = paper_trot(20.0, TrunkStateSource::kKalman);
  no_gyro_bias.plant.sensors.gyro_bias_std = 0.0;
  const SimulationResult g = run_simulation(no_gyro_bias);
  ASSERT_TRUE(g.complete);
  std::printf("kalman 20 s trot, gyro bias 0: position rms (%.3g, %.3g, %.3g) m, max |error| %.3g "
              "m; velocity rms (%.3g, %.3g, %.3g) m/s\n",
              g.trunk_state.position_rms.x(), g.trunk_state.position_rms.y(),
              g.trunk_state.position_rms.z(), g.trunk_state.position_max_norm,
              g.trunk_state.velocity_rms.x(), g.trunk_state.velocity_rms.y(),
              g.trunk_state.velocity_rms.z());
  EXPECT_LT(g.trunk_state.position_rms.head<2>().norm() * 3,
            e.position_rms.head<2>().norm());

  const SimulationResult t = run_simulation(paper_trot(5.0, TrunkStateSource::kTruthNoise));
  ASSERT_TRUE(t.complete);
  std::printf("truth_noise 5 s trot: position rms (%.3g, %.3g, %.3g) m, velocity rms (%.3g, %.3g, "
              "%.3g) m/s\n",
              t.trunk_state.position_rms.x(), t.trunk_state.position_rms.y(),
              t.trunk_state.position_rms.z(), t.trunk_state.velocity_rms.x(),
              t.trunk_state.velocity_rms.y(), t.trunk_state.velocity_rms.z());
  // White noise of std s over 4001 samples: the RMS is s within a few percent.
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(t.trunk_state.position_rms[i], 5e-3, 5e-4);
    EXPECT_NEAR(t.trunk_state.velocity_rms[i], 2e-2, 2e-3);
  }
}

}  // namespace
}  // namespace footfall::scenarios

// The plant's joint limit force (plant.hpp JointLimit, ModelOptions::joint_limit_*) on a
// one-joint pendulum with a narrow limit (tests/model/data/limited_pendulum.urdf), gravity off:
//  - the gains are the documented ones: k = I (2 pi f)^2 and d = 2 zeta sqrt(k I) with I the
//    closed-form inertia about the pivot; none on the continuous joint; none with scale 0;
//  - static deflection under a constant torque past either limit equals the closed form of
//    the smoothed spring: delta = sqrt(2 w tau / k) inside the band, tau / k + w / 2 beyond;
//  - the torque function's slopes against central differences (what the Jacobian uses);
//  - undamped (zeta = 0) the spring is conservative: a bounce off the limit returns the joint
//    and energy() (kinetic + the limit's potential) is constant through the bounce;
//  - no force at all inside the limits: the trajectory with the limits on is bit-identical to
//    the one with them off.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "footfall/model/plant.hpp"
#include "footfall/model/robot_description.hpp"

namespace fm = footfall::model;

namespace {

std::string urdf() {
  return std::string(FOOTFALL_SOURCE_DIR) + "/tests/model/data/limited_pendulum.urdf";
}
// Inertia about the pivot at q = 0 (fixture): bob 1.0 kg at 1.0 m, disc 0.1 kg at 1.2 m, plus
// the two 1e-6 kg m^2 COM inertias [kg m^2].
constexpr double kPivotInertia = 1.0 + 0.1 * 1.2 * 1.2 + 2e-6;
constexpr double kLower = -0.5, kUpper = 0.3;  // [rad]

fm::ModelOptions no_gravity(bool wheel_damping = false) {
  fm::ModelOptions o;
  o.gravity = 0;
  o.joint_friction = wheel_damping;  // the wheel's <dynamics> damping
  return o;
}

fm::IntegratorConfig tight() {
  fm::IntegratorConfig c;
  c.rtol = 1e-10;
  c.atol_q = 1e-12;
  c.atol_u = 1e-10;
  return c;
}

// Pivot angle after 2 s under a constant pivot torque (critically damped 50 Hz limit: settled
// to round-off after 100 time constants of 3.2 ms; the wheel's damping, 20 time constants).
double settle(const fm::RobotModel& model, double tau, double q0) {
  fm::Plant plant(model, Eigen::Vector2d(q0, 0), Eigen::Vector2d::Zero(), tight());
  plant.set_joint_torques(Eigen::Vector2d(tau, 0));
  for (int i = 1; i <= 2000; ++i) plant.advance_to(1e-3 * i);
  return plant.q()[0];
}

}  // namespace

TEST(JointLimit, GainsFromTheReflectedInertia) {
  const fm::ModelOptions o = no_gravity();
  const fm::RobotModel model(fm::load_urdf(urdf()), o);
  const fm::JointLimit* l = model.joint_limit(0);
  ASSERT_NE(l, nullptr);
  const double omega = 2 * std::numbers::pi * o.joint_limit_frequency;
  // M(0, 0) by Simbody against the closed form: round-off only (1e-12 relative).
  EXPECT_NEAR(l->stiffness, kPivotInertia * omega * omega, 1e-12 * l->stiffness);
  EXPECT_NEAR(l->damping, 2 * o.joint_limit_damping_ratio * kPivotInertia * omega,
              1e-12 * l->damping);
  EXPECT_EQ(l->lower, kLower);
  EXPECT_EQ(l->upper, kUpper);
  EXPECT_EQ(model.joint_limit(1), nullptr) << "continuous joint has no limit";
  fm::ModelOptions off = o;
  off.joint_limit_scale = 0;
  EXPECT_EQ(fm::RobotModel(fm::load_urdf(urdf()), off).joint_limit(0), nullptr);
  fm::ModelOptions bad = o;
  bad.joint_limit_scale = -1;
  EXPECT_THROW(fm::RobotModel(fm::load_urdf(urdf()), bad), std::invalid_argument);
}

TEST(JointLimit, StaticDeflectionMatchesTheClosedForm) {
  const fm::RobotModel model(fm::load_urdf(urdf()), no_gravity(true));
  const fm::JointLimit& l = *model.joint_limit(0);
  const double k = l.stiffness, w = l.width;
  // Inside the band (tau < k w / 2 = 283 N m) and beyond it, at both limits.
  const double in_band = 0.3 * k * w / 2, beyond = 4 * k * w / 2;  // [N m]
  const double d_band = std::sqrt(2 * w * in_band / k), d_beyond = beyond / k + w / 2;
  const double q_band = settle(model, in_band, kUpper), q_beyond = settle(model, beyond, kUpper);
  const double q_low = settle(model, -beyond, kLower);
  std::printf("limit deflection: band %.6g (closed %.6g), beyond %.6g (%.6g), lower %.6g\n",
              q_band - kUpper, d_band, q_beyond - kUpper, d_beyond, kLower - q_low);
  // Integrated to rtol 1e-10 over a settled state: the residual is the integrator's (measured
  // below 1e-9 rad); bound 1e-8 rad against deflections of 1e-3 to 1e-2 rad.
  EXPECT_NEAR(q_band - kUpper, d_band, 1e-8);
  EXPECT_NEAR(q_beyond - kUpper, d_beyond, 1e-8);
  EXPECT_NEAR(kLower - q_low, d_beyond, 1e-8);
}

TEST(JointLimit, SlopesMatchDifferences) {
  const fm::RobotModel model(fm::load_urdf(urdf()), no_gravity());
  const fm::JointLimit& l = *model.joint_limit(0);
  // Points in the band and beyond it at both limits, moving in and out (slowly enough that
  // the damping does not cancel the spring: the max(0, .) clamp is tested below).
  for (double q : {kUpper + 1e-3, kUpper + 2e-2, kLower - 2e-3, kLower - 3e-2}) {
    const double inward = q > kUpper ? 2.0 : -2.0;  // [rad/s]
    for (double qd : {-0.05, 0.05, inward}) {
      const fm::JointLimitTorque t = fm::joint_limit_torque(l, q, qd);
      const double h = 1e-8;  // [rad], [rad/s]: << w = 5e-3 rad, so no kink is crossed
      const double dq = (fm::joint_limit_torque(l, q + h, qd).tau -
                         fm::joint_limit_torque(l, q - h, qd).tau) / (2 * h);
      const double dqd = (fm::joint_limit_torque(l, q, qd + h).tau -
                          fm::joint_limit_torque(l, q, qd - h).tau) / (2 * h);
      // Piecewise quadratic / linear: differences exact up to round-off of tau / h
      // (1e3 N m x 1e-16 / 1e-8 = 1e-5 relative at most); bound 1e-5 relative.
      EXPECT_NEAR(t.dtau_dq, dq, 1e-5 * std::abs(dq)) << q << " " << qd;
      EXPECT_NEAR(t.dtau_dqd, dqd, 1e-5 * std::abs(dqd) + 1e-9) << q << " " << qd;
      EXPECT_LT(t.tau * (q > kUpper ? 1 : -1), 0.0) << "pushes back";
    }
  }
  // Leaving the band fast: the damping would pull; the stop does not.
  const fm::JointLimitTorque leaving = fm::joint_limit_torque(l, kUpper + 1e-3, -2.0);
  EXPECT_EQ(leaving.tau, 0.0);
  EXPECT_EQ(leaving.dtau_dq, 0.0);
  // Continuous at the boundary: zero force and slope on both sides of the limit.
  const fm::JointLimitTorque edge = fm::joint_limit_torque(l, kUpper + 1e-12, 3.0);
  EXPECT_LT(std::abs(edge.tau), 1e-9 * l.stiffness * l.width);
  EXPECT_LT(std::abs(edge.dtau_dq), 1e-6 * l.stiffness);
}

TEST(JointLimit, UndampedBounceConservesEnergy) {
  fm::ModelOptions o = no_gravity();
  o.joint_limit_damping_ratio = 0;
  const fm::RobotModel model(fm::load_urdf(urdf()), o);
  const Eigen::Vector2d q0(0.0, 0.0), u0(1.0, 0.0);  // towards the upper limit at 1 rad/s
  fm::Plant plant(model, q0, u0, tight());
  plant.set_joint_torques(Eigen::Vector2d::Zero());
  const double E0 = model.energy(q0, u0);
  double drift = 0, q_max = 0;
  for (int i = 1; i <= 800; ++i) {  // 0.3 s to the limit, a 10 ms bounce, 0.3 s back
    plant.advance_to(1e-3 * i);
    drift = std::max(drift, std::abs(model.energy(plant.q(), plant.u()) - E0));
    q_max = std::max(q_max, plant.q()[0]);
  }
  std::printf("undamped bounce: u after %.9g rad/s, max excursion %.4g rad, energy drift %.2g J\n",
              plant.u()[0], q_max - kUpper, drift);
  EXPECT_GT(q_max, kUpper);  // it did reach the limit
  EXPECT_LT(plant.q()[0], kUpper);
  // Energy (kinetic + limit spring) conserved to the integrator's tolerance: measured below
  // 1e-8 J of E0 = 0.57 J; bound 1e-6.
  EXPECT_LT(drift, 1e-6);
  EXPECT_LT(plant.u()[0], 0.0);  // it came back
}

TEST(JointLimit, NoForceInsideTheLimits) {
  fm::ModelOptions off = no_gravity();
  off.joint_limit_scale = 0;
  const fm::RobotModel on_model(fm::load_urdf(urdf()), no_gravity()),
      off_model(fm::load_urdf(urdf()), off);
  const Eigen::Vector2d q0(0.1, 0.5), u0(0.2, -1.0);
  fm::Plant a(on_model, q0, u0), b(off_model, q0, u0);
  for (int i = 1; i <= 500; ++i) {
    const Eigen::Vector2d tau(0.2 * std::sin(0.01 * i), 0.01);
    a.set_joint_torques(tau);
    b.set_joint_torques(tau);
    a.advance_to(1e-3 * i);
    b.advance_to(1e-3 * i);
  }
  EXPECT_LT(a.q()[0], kUpper);
  EXPECT_GT(a.q()[0], kLower);
  // Bit-identical: the force element adds nothing and the Jacobian's limit slopes are 0.
  EXPECT_EQ(a.q(), b.q());
  EXPECT_EQ(a.u(), b.u());
}

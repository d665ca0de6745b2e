// Friction compensation of the observers' torque input (friction_compensation.hpp): a joint
// spinning steadily against the plant's friction, commanded exactly the friction torque.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "footfall/estimator/estimator.hpp"
#include "footfall/estimator/friction_compensation.hpp"

namespace fe = footfall::estimator;

namespace {

// One joint (FR hip, u index 7) turning at qd0 with constant momentum I qd0: the plant holds
// that speed when the command equals its friction tau_f(qd0) = b qd0 + f_c tanh(qd0 / v), so
// d p/dt = 0 = S^T tau + r with the observer's disturbance r = -S^T tau = -tau_f on that
// joint. Compensating s tau_f leaves r = -(1 - s) tau_f (closed form, after the observer's
// transient: 15 Hz cutoff, 1 s = e^-94 of the initial error).
constexpr int kDof = 7;
constexpr double kQd = 2.0;   // [rad/s]
constexpr double kI = 0.3;    // [kg m^2] the joint's inertia (any constant)

fe::DynamicsTerms spinning_joint(double tau_cmd) {
  fe::DynamicsTerms dyn;
  dyn.p = Eigen::VectorXd::Zero(18);
  dyn.p[kDof] = kI * kQd;
  dyn.CTu = Eigen::VectorXd::Zero(18);
  dyn.g = Eigen::VectorXd::Zero(18);
  dyn.Stau = Eigen::VectorXd::Zero(18);
  dyn.Stau[kDof] = tau_cmd;
  dyn.qd = Eigen::VectorXd::Zero(12);
  dyn.qd[kDof - 6] = kQd;
  for (auto& J : dyn.J_leg) J = Eigen::Matrix3d::Identity();
  for (auto& p : dyn.p_WF) p.setZero();
  return dyn;
}

double settled_disturbance(const fe::FrictionCompensationParams& fc, double tau_cmd) {
  fe::EstimatorParams params;
  params.friction_compensation = fc;
  fe::Estimator est(params);
  fe::ObserverBank bank(params.observer.cutoff_hz, params.observer.dt, 18, {}, fc);
  const fe::DynamicsTerms dyn = spinning_joint(tau_cmd);
  const std::array<bool, 4> s_phi{};
  const std::array<double, 4> phi{};
  for (int k = 1; k <= 1000; ++k) {
    est.update(k * 1e-3, dyn, s_phi, phi);
    bank.update(dyn);
  }
  // Every observer kind in the bank agrees with the estimator's own.
  for (int kind = 0; kind < fe::kNumObserverKinds; ++kind)
    EXPECT_NEAR(bank.tau_d(static_cast<fe::ObserverKind>(kind))[kDof], est.output().tau_d[kDof],
                1e-9);
  return est.output().tau_d[kDof];
}

}  // namespace

TEST(FrictionCompensation, RemovesAKnownFrictionTorqueFromTheDisturbance) {
  fe::FrictionCompensationParams fc;  // MIT's numbers: b 0.1, f_c 1, v 0.05
  const double tau_f = 0.1 * kQd + 1.0 * std::tanh(kQd / 0.05);
  EXPECT_NEAR(fe::nominal_friction(fc, kQd), tau_f, 1e-15);
  // Off (default): the friction shows up as disturbance -tau_f.
  EXPECT_NEAR(settled_disturbance(fc, tau_f), -tau_f, 1e-9);
  // On, nominal: gone.
  fc.enabled = true;
  EXPECT_NEAR(settled_disturbance(fc, tau_f), 0.0, 1e-9);
  // On, half the friction (a mismatch factor 0.5): half left.
  fc.scale = 0.5;
  EXPECT_NEAR(settled_disturbance(fc, tau_f), -0.5 * tau_f, 1e-9);
}

TEST(FrictionCompensation, ParametersAreValidated) {
  auto bad = [](auto set, const char* needle) {
    fe::EstimatorParams p;
    set(p.friction_compensation);
    try {
      fe::validate(p);
      ADD_FAILURE() << needle;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  bad([](fe::FrictionCompensationParams& f) { f.damping = -1; }, "friction_compensation.damping");
  bad([](fe::FrictionCompensationParams& f) { f.dry = NAN; }, "friction_compensation.dry");
  bad([](fe::FrictionCompensationParams& f) { f.velocity = 0; }, "friction_compensation.velocity");
  bad([](fe::FrictionCompensationParams& f) { f.scale = 11; }, "friction_compensation.scale");
  // On without the joint rates: a caller bug, named.
  fe::EstimatorParams p;
  p.friction_compensation.enabled = true;
  fe::Estimator est(p);
  fe::DynamicsTerms dyn = spinning_joint(1.0);
  dyn.qd.resize(0);
  EXPECT_THROW(est.update(1e-3, dyn, {}, {}), std::invalid_argument);
}

#include "footfall/fmu/sensor_estimator.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace footfall::fmu {

bool assemble_state(const SensorSample& s, Eigen::VectorXd& q, Eigen::VectorXd& u,
                    Eigen::VectorXd& tau) {
  const double norm = s.quat_WB.norm();
  if (!(norm >= 0.5 && norm <= 2.0)) return false;  // also false for NaN
  const Eigen::Vector4d qn = s.quat_WB / norm;
  const Eigen::Quaterniond R_WB(qn(0), qn(1), qn(2), qn(3));
  q.head<4>() = qn;
  q.segment<3>(4) = s.p_WB;
  q.tail<12>() = s.q_joint;
  u.head<3>() = R_WB * s.w_B;
  u.segment<3>(3) = s.v_WB;
  u.tail<12>() = s.qd_joint;
  tau = s.tau_joint;
  return true;
}

InProcessEstimator::InProcessEstimator(const model::RobotDescription& robot,
                                       const estimator::EstimatorParams& params, double gravity,
                                       model::RotorModel rotors)
    : terms_(robot, gravity, rotors),
      estimator_(params),
      q_(Eigen::VectorXd::Zero(19)),
      u_(Eigen::VectorXd::Zero(18)),
      tau_(Eigen::VectorXd::Zero(12)) {
  if (terms_.nu() != 18 || params.nu != 18) {
    throw std::invalid_argument("footfall::fmu::InProcessEstimator: needs a quadruped with 12 "
                                "joints and EstimatorParams.nu = 18 (robot nu " +
                                std::to_string(terms_.nu()) + ", params.nu " +
                                std::to_string(params.nu) + ")");
  }
  // Sized so that a refused first sample still passes the estimator's size checks.
  dyn_.p = dyn_.CTu = dyn_.g = dyn_.Stau = Eigen::VectorXd::Zero(18);
  for (auto& J : dyn_.J_leg) J.setZero();
  for (auto& p : dyn_.p_WF) p.setZero();
}

const estimator::EstimatorOutput& InProcessEstimator::update(double t_s,
                                                             const SensorSample& sample) {
  if (!assemble_state(sample, q_, u_, tau_)) {
    // Not a usable attitude: hand the estimator a non-finite time so that it refuses the
    // sample through its own path (state untouched, status kRejectedNonFinite).
    return estimator_.update(std::numeric_limits<double>::quiet_NaN(), dyn_, sample.s_phi,
                             sample.phi);
  }
  terms_.compute(q_, u_, tau_, dyn_);
  return estimator_.update(t_s, dyn_, sample.s_phi, sample.phi);
}

}  // namespace footfall::fmu

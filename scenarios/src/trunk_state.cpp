#include "trunk_state.hpp"

#include <cmath>

namespace footfall::scenarios::detail {

namespace fe = footfall::estimator;

TrunkStateFilter::TrunkStateFilter(const model::RobotDescription& robot,
                                   const fe::StateEstimatorParams& params, double gravity,
                                   const Eigen::Vector3d& p_WB0)
    : terms_(robot, gravity),
      filter_(params),
      q_(Eigen::VectorXd::Zero(19)),
      u_(Eigen::VectorXd::Zero(18)),
      tau_(Eigen::VectorXd::Zero(12)) {
  filter_.reset(p_WB0, Eigen::Vector3d::Zero());
  trust_.fill(1.0);  // the robot starts standing (as the contact estimator does)
}

void TrunkStateFilter::apply(double t_s, model::MeasuredSample& meas) {
  // Leg kinematics from the encoders at the measured attitude. The trunk position and
  // velocity in q, u do not change r_W or rdot_W (foot positions relative to the trunk).
  q_.head<4>() << meas.R_WB.w(), meas.R_WB.x(), meas.R_WB.y(), meas.R_WB.z();
  q_.segment<3>(4).setZero();
  q_.tail<12>() = meas.q;
  const Eigen::Vector3d w_W = meas.R_WB * meas.w_B;
  u_.head<3>() = w_W;
  u_.segment<3>(3).setZero();
  u_.tail<12>() = meas.qd;
  tau_ = meas.tau;
  const double norm = q_.head<4>().norm();
  if (std::isfinite(norm) && norm > 0.5 && norm < 2.0 && q_.allFinite() && u_.allFinite()) {
    q_.head<4>() /= norm;
    terms_.compute(q_, u_, tau_, dyn_);
    in_.t_s = t_s;
    in_.R_WB = meas.R_WB;
    in_.w_B = meas.w_B;
    in_.f_B = meas.f_B;
    fe::leg_kinematics(dyn_, Eigen::Vector3d::Zero(), w_W, meas.qd, in_);
    in_.contact = trust_;
    filter_.update(in_);
  }
  // else: no usable attitude or encoders; the filter holds and bridges the gap later.
  const fe::StateEstimatorOutput& est = filter_.output();
  for (int i = 0; i < 3; ++i) {
    if (std::isfinite(meas.p_WB[i])) meas.p_WB[i] = est.p_WB[i];
    if (std::isfinite(meas.v_WB[i])) meas.v_WB[i] = est.v_WB[i];
  }
}

void TrunkStateFilter::set_trust(const fe::EstimatorOutput& est) {
  for (int leg = 0; leg < fe::kNumLegs; ++leg) trust_[leg] = est.legs[leg].p_contact;
}

}  // namespace footfall::scenarios::detail

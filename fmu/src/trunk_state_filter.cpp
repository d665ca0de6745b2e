#include "footfall/fmu/trunk_state_filter.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace footfall::fmu {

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
  rolling_ = robot.legs.has_value();
  for (int leg = 0; rolling_ && leg < fe::kNumLegs; ++leg) {
    const model::LegDesc& ld = (*robot.legs)[leg];
    int parent = 0;
    for (int r = 0; r < 3; ++r) {
      const model::BodyDesc& b = robot.bodies[ld.body[r]];
      rolling_ = rolling_ && b.parent == parent && ld.body[r] == 1 + 3 * leg + r;
      chains_[leg].R_PJ[r] = b.X_PJ.linear();
      chains_[leg].axis[r] = b.axis_J;
      parent = ld.body[r];
    }
  }
  if (robot.legs) {  // every leg's, also when the chains are not the rolling ones
    for (int leg = 0; leg < fe::kNumLegs; ++leg) in_.foot_radius[leg] = (*robot.legs)[leg].foot_radius;
  }
  trust_.fill(1.0);  // the robot starts standing (as the contact estimator does)
}

void TrunkStateFilter::apply(double t_s, SensorSample& s) {
  // Leg kinematics from the encoders at the measured attitude. The trunk position and
  // velocity in q, u do not change r_W or rdot_W (foot positions relative to the trunk).
  const Eigen::Quaterniond quat_WB(s.quat_WB(0), s.quat_WB(1), s.quat_WB(2), s.quat_WB(3));
  q_.head<4>() = s.quat_WB;
  q_.segment<3>(4).setZero();
  q_.tail<12>() = s.q_joint;
  const Eigen::Vector3d w_W = quat_WB * s.w_B;
  u_.head<3>() = w_W;
  u_.segment<3>(3).setZero();
  u_.tail<12>() = s.qd_joint;
  tau_ = s.tau_joint;
  const double norm = q_.head<4>().norm();
  if (std::isfinite(norm) && norm > 0.5 && norm < 2.0 && q_.allFinite() && u_.allFinite()) {
    q_.head<4>() /= norm;
    terms_.compute(q_, u_, tau_, dyn_);
    in_.t_s = t_s;
    in_.quat_WB = quat_WB;
    in_.w_B = s.w_B;
    in_.f_B = s.f_B;
    fe::leg_kinematics(dyn_, Eigen::Vector3d::Zero(), w_W, s.qd_joint, in_);
    rolling_velocities(quat_WB, s.q_joint, s.qd_joint, w_W);
    in_.contact = trust_;
    filter_.update(in_);
  }
  // else: no usable attitude or encoders; the filter holds and bridges the gap later.
  const fe::StateEstimatorOutput& est = filter_.output();
  for (int i = 0; i < 3; ++i) {
    if (std::isfinite(s.p_WB[i])) s.p_WB[i] = est.p_WB[i];
    if (std::isfinite(s.v_WB[i])) s.v_WB[i] = est.v_WB[i];
  }
}

void TrunkStateFilter::rolling_velocities(const Eigen::Quaterniond& quat_WB, const JointVector& q,
                                          const JointVector& qd, const Eigen::Vector3d& w_W) {
  for (int leg = 0; leg < fe::kNumLegs; ++leg) {
    if (!rolling_) {
      in_.u_stance_W[leg].setZero();
      continue;
    }
    const LegChain& c = chains_[leg];
    Eigen::Matrix3d R = quat_WB.normalized().toRotationMatrix();
    Eigen::Vector3d omega = w_W;  // foot (knee) body angular velocity, World
    for (int r = 0; r < 3; ++r) {
      const int j = 3 * leg + r;
      R = R * c.R_PJ[r] * Eigen::AngleAxisd(q[j], c.axis[r]).toRotationMatrix();
      omega += (R * c.axis[r]) * qd[j];
    }
    in_.u_stance_W[leg] = omega.cross(Eigen::Vector3d(0.0, 0.0, in_.foot_radius[leg]));
  }
}

void TrunkStateFilter::set_trust(const fe::EstimatorOutput& est) {
  for (int leg = 0; leg < fe::kNumLegs; ++leg) trust_[leg] = est.legs[leg].p_contact;
}

std::vector<double> TrunkStateFilter::serialize() const {
  std::vector<double> out = filter_.serialize();
  out.insert(out.end(), trust_.begin(), trust_.end());
  return out;
}

void TrunkStateFilter::deserialize(std::span<const double> state) {
  if (state.size() < trust_.size())
    throw std::invalid_argument("trunk-state filter state: " + std::to_string(state.size()) +
                                " values, too short");
  const size_t n = state.size() - trust_.size();
  std::array<double, estimator::kNumLegs> trust{};
  for (size_t i = 0; i < trust.size(); ++i) {
    trust[i] = state[n + i];
    if (!(trust[i] >= 0.0 && trust[i] <= 1.0))
      throw std::invalid_argument("trunk-state filter state: a leg trust outside [0, 1]");
  }
  filter_.deserialize(state.first(n));  // throws on another size or parameters
  trust_ = trust;
}

}  // namespace footfall::fmu

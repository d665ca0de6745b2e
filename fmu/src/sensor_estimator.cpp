#include "footfall/fmu/sensor_estimator.hpp"

#include "footfall/fmu/trunk_state_filter.hpp"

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
  const Eigen::Quaterniond quat_WB(qn(0), qn(1), qn(2), qn(3));
  q.head<4>() = qn;
  q.segment<3>(4) = s.p_WB;
  q.tail<12>() = s.q_joint;
  u.head<3>() = quat_WB * s.w_B;
  u.segment<3>(3) = s.v_WB;
  u.tail<12>() = s.qd_joint;
  tau = s.tau_joint;
  return true;
}

InProcessEstimator::InProcessEstimator(const model::RobotDescription& robot,
                                       const estimator::EstimatorParams& params, double gravity,
                                       model::RotorModel rotors)
    : robot_(robot),
      gravity_(gravity),
      terms_(robot, gravity, rotors),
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

InProcessEstimator::~InProcessEstimator() = default;
InProcessEstimator::InProcessEstimator(InProcessEstimator&&) noexcept = default;
InProcessEstimator& InProcessEstimator::operator=(InProcessEstimator&&) noexcept = default;

InProcessEstimator::InProcessEstimator(const InProcessEstimator& o)
    : robot_(o.robot_),
      gravity_(o.gravity_),
      terms_(o.terms_),
      estimator_(o.estimator_),
      dyn_(o.dyn_),
      q_(o.q_),
      u_(o.u_),
      tau_(o.tau_),
      filter_(o.filter_ ? std::make_unique<TrunkStateFilter>(*o.filter_) : nullptr),
      filtered_(o.filtered_),
      trunk_(o.trunk_),
      updated_(o.updated_) {}

InProcessEstimator& InProcessEstimator::operator=(const InProcessEstimator& o) {
  if (this != &o) {
    InProcessEstimator copy(o);
    *this = std::move(copy);
  }
  return *this;
}

void InProcessEstimator::use_trunk_filter(const estimator::StateEstimatorParams& params,
                                          const Eigen::Vector3d& p_WB0) {
  if (updated_)
    throw std::logic_error("footfall::fmu::InProcessEstimator: the trunk-state filter must be "
                           "chosen before the first sample");
  estimator::validate(params);
  filter_ = std::make_unique<TrunkStateFilter>(robot_, params, gravity_, p_WB0);
}

void InProcessEstimator::save_checkpoint(Checkpoint& c) const {
  estimator_.save_checkpoint(c.estimator);
  if (filter_) {
    if (c.filter) *c.filter = *filter_;
    else c.filter = std::make_unique<TrunkStateFilter>(*filter_);
  }
  c.trunk = trunk_;
}

void InProcessEstimator::rollback(const Checkpoint& c) {
  estimator_.rollback(c.estimator);
  if (filter_ && c.filter) *filter_ = *c.filter;
  trunk_ = c.trunk;
}

std::vector<double> InProcessEstimator::serialize_trunk_filter() const {
  return filter_ ? filter_->serialize() : std::vector<double>{};
}

void InProcessEstimator::deserialize_trunk_filter(std::span<const double> state) {
  if (!filter_) {
    if (!state.empty())
      throw std::invalid_argument("trunk-state filter state given to an estimator without one");
    return;
  }
  filter_->deserialize(state);
}

const estimator::EstimatorOutput& InProcessEstimator::update(double t_s,
                                                             const SensorSample& in) {
  updated_ = true;
  const SensorSample* ps = &in;
  if (filter_) {
    filtered_ = in;
    filter_->apply(t_s, filtered_);
    ps = &filtered_;
  }
  const SensorSample& sample = *ps;
  trunk_.p_WB = sample.p_WB;
  trunk_.v_WB = sample.v_WB;
  if (!assemble_state(sample, q_, u_, tau_)) {
    // Not a usable attitude: hand the estimator a non-finite time so that it refuses the
    // sample through its own path (state untouched, status kRejectedNonFinite).
    const auto& out = estimator_.update(std::numeric_limits<double>::quiet_NaN(), dyn_,
                                        sample.s_phi, sample.phi);
    if (filter_) filter_->set_trust(out);
    return out;
  }
  terms_.compute(q_, u_, tau_, dyn_);
  const auto& out = estimator_.update(t_s, dyn_, sample.s_phi, sample.phi);
  if (filter_) filter_->set_trust(out);  // P(c): the next tick's leg trust
  return out;
}

}  // namespace footfall::fmu

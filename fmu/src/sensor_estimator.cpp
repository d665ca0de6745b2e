#include "footfall/fmu/sensor_estimator.hpp"

#include "footfall/fmu/trunk_state_filter.hpp"

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

namespace footfall::fmu {

bool assemble_state(const SensorSample& s, Eigen::VectorXd& q, Eigen::VectorXd& u,
                    Eigen::VectorXd& tau) {
  const Eigen::Index n = s.q_extra.size();
  if (s.qd_extra.size() != n || s.tau_extra.size() != n || q.size() != 19 + n ||
      u.size() != 18 + n || tau.size() != 12 + n)
    throw std::invalid_argument(
        "footfall::fmu::assemble_state: sizes do not fit: " + std::to_string(n) +
        " extra joint angles, " + std::to_string(s.qd_extra.size()) + " rates, " +
        std::to_string(s.tau_extra.size()) + " torques for q, u, tau of sizes " +
        std::to_string(q.size()) + ", " + std::to_string(u.size()) + ", " +
        std::to_string(tau.size()));
  const double norm = s.quat_WB.norm();
  if (!(norm >= 0.5 && norm <= 2.0)) return false;  // also false for NaN
  const Eigen::Vector4d qn = s.quat_WB / norm;
  const Eigen::Quaterniond quat_WB(qn(0), qn(1), qn(2), qn(3));
  q.head<4>() = qn;
  q.segment<3>(4) = s.p_WB;
  q.segment<12>(7) = s.q_joint;
  q.tail(n) = s.q_extra;
  u.head<3>() = quat_WB * s.w_B;
  u.segment<3>(3) = s.v_WB;
  u.segment<12>(6) = s.qd_joint;
  u.tail(n) = s.qd_extra;
  tau.head<12>() = s.tau_joint;
  tau.tail(n) = s.tau_extra;
  return true;
}

InProcessEstimator::InProcessEstimator(const model::RobotDescription& robot,
                                       const estimator::EstimatorParams& params, double gravity,
                                       model::RotorModel rotors)
    // The filter uses only the legs' kinematics, which do not depend on the arm's pose: any
    // locked pose gives the same filter (the default one here).
    : robot_(robot.extra_joints.empty()
                 ? robot
                 : model::lock_extra_joints(robot, model::default_extra_joint_pose(robot))),
      gravity_(gravity),
      terms_(robot, gravity, rotors),
      estimator_(params),
      n_extra_(static_cast<int>(robot.extra_joints.size())),
      q_(Eigen::VectorXd::Zero(terms_.nq())),
      u_(Eigen::VectorXd::Zero(terms_.nu())),
      tau_(Eigen::VectorXd::Zero(terms_.nu() - 6)) {
  if (terms_.nu() != 18 + n_extra_ || params.nu != terms_.nu()) {
    throw std::invalid_argument("footfall::fmu::InProcessEstimator: needs a quadruped with 12 "
                                "leg joints (+ its extra joints) and EstimatorParams.nu = 18 + "
                                "the extra joints (robot nu " +
                                std::to_string(terms_.nu()) + ", " + std::to_string(n_extra_) +
                                " extra joints, params.nu " + std::to_string(params.nu) + ")");
  }
  // Sized so that a refused first sample still passes the estimator's size checks.
  dyn_.p = dyn_.CTu = dyn_.g = dyn_.Stau = Eigen::VectorXd::Zero(terms_.nu());
  for (auto& J : dyn_.J_leg) J.setZero();
  for (auto& p : dyn_.p_WF) p.setZero();
}

std::shared_ptr<const SensorEstimator::State> SensorEstimator::save_state() {
  throw std::logic_error("this estimator cannot save its state");
}

void SensorEstimator::restore_state(const State& state) {
  (void)state;
  throw std::logic_error("this estimator cannot restore a state");
}

namespace {
struct InProcessState final : SensorEstimator::State {
  explicit InProcessState(const InProcessEstimator& e) : estimator(e) {}
  InProcessEstimator estimator;
};
}  // namespace

std::shared_ptr<const SensorEstimator::State> InProcessEstimator::save_state() {
  return std::make_shared<InProcessState>(*this);
}

void InProcessEstimator::restore_state(const State& state) {
  const auto* s = dynamic_cast<const InProcessState*>(&state);
  if (s == nullptr)
    throw std::invalid_argument("InProcessEstimator: the state to restore is not an in-process "
                                "estimator's");
  *this = s->estimator;
}

InProcessEstimator::~InProcessEstimator() = default;
InProcessEstimator::InProcessEstimator(InProcessEstimator&&) noexcept = default;
InProcessEstimator& InProcessEstimator::operator=(InProcessEstimator&&) noexcept = default;

InProcessEstimator::InProcessEstimator(const InProcessEstimator& o)
    : robot_(o.robot_),
      gravity_(o.gravity_),
      terms_(o.terms_),
      estimator_(o.estimator_),
      n_extra_(o.n_extra_),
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
  if (in.q_extra.size() != n_extra_ || in.qd_extra.size() != n_extra_ ||
      in.tau_extra.size() != n_extra_)
    throw std::invalid_argument("footfall::fmu::InProcessEstimator: the robot has " +
                                std::to_string(n_extra_) + " extra joints, the sample carries " +
                                std::to_string(in.q_extra.size()) + " angles, " +
                                std::to_string(in.qd_extra.size()) + " rates, " +
                                std::to_string(in.tau_extra.size()) + " torques");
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

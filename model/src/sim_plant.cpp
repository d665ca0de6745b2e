// The Eigen-typed façade of plant.hpp over the Simbody/CVODE internals.
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "footfall/model/plant.hpp"
#include "sim_integrator.hpp"
#include "sim_multibody.hpp"

namespace footfall::model {

struct RobotModel::Impl {
  Impl(RobotDescription robot, const ModelOptions& options,
       std::shared_ptr<const Terrain> terrain, const ContactParams& contact)
      : mb(std::move(robot), options, std::move(terrain), contact) {}
  Multibody mb;

  // A scratch state at (q[, u]) realized to `stage`. Queries are rare (tests, set-up), so a
  // fresh copy per call keeps them const and thread-safe.
  SimTK::State at(const Eigen::VectorXd& q, const Eigen::VectorXd* u, SimTK::Stage stage) const {
    if (q.size() != mb.nq())
      throw std::invalid_argument("robot model: q has size " + std::to_string(q.size()) +
                                  ", expected " + std::to_string(mb.nq()));
    if (u && u->size() != mb.nu())
      throw std::invalid_argument("robot model: u has size " + std::to_string(u->size()) +
                                  ", expected " + std::to_string(mb.nu()));
    SimTK::State s = mb.default_state();
    for (int i = 0; i < q.size(); ++i) s.updQ()[i] = q[i];
    if (u)
      for (int i = 0; i < u->size(); ++i) s.updU()[i] = (*u)[i];
    mb.sync_rotors(s);
    mb.system().realize(s, stage);
    return s;
  }
  // P^T f_ext: a generalized force of the extended (rotor) system on the robot's u.
  Eigen::VectorXd reduce(const Eigen::VectorXd& f_ext) const {
    if (mb.num_rotors() == 0) return f_ext;
    return mb.reduction().transpose() * f_ext;
  }
};

namespace {
Eigen::VectorXd to_eigen(const SimTK::Vector& v) {
  Eigen::VectorXd out(v.size());
  for (int i = 0; i < v.size(); ++i) out[i] = v[i];
  return out;
}
SimTK::Vector to_simtk(const Eigen::VectorXd& v) {
  SimTK::Vector out(static_cast<int>(v.size()));
  for (int i = 0; i < v.size(); ++i) out[i] = v[i];
  return out;
}
Eigen::Vector3d to_eigen(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }
}  // namespace

RobotModel::RobotModel(RobotDescription robot, const ModelOptions& options,
                       std::shared_ptr<const Terrain> terrain, const ContactParams& contact)
    : impl_(std::make_unique<Impl>(std::move(robot), options, std::move(terrain), contact)) {}
RobotModel::~RobotModel() = default;

const RobotDescription& RobotModel::description() const { return impl_->mb.description(); }
int RobotModel::nq() const { return impl_->mb.nq(); }
int RobotModel::nu() const { return impl_->mb.nu(); }
int RobotModel::num_joints() const { return impl_->mb.num_joints(); }
bool RobotModel::has_contact() const { return impl_->mb.has_contact(); }
double RobotModel::gravity() const { return impl_->mb.options().gravity; }

Eigen::VectorXd RobotModel::make_q(const Eigen::Quaterniond& quat_WB, const Eigen::Vector3d& p_WB,
                                   const Eigen::VectorXd& joints) const {
  if (joints.size() != num_joints())
    throw std::invalid_argument("make_q: expected " + std::to_string(num_joints()) +
                                " joint angles, got " + std::to_string(joints.size()));
  Eigen::VectorXd q = Eigen::VectorXd::Zero(nq());
  if (floating()) {
    const Eigen::Quaterniond R = quat_WB.normalized();
    q.head<4>() << R.w(), R.x(), R.y(), R.z();
    q.segment<3>(4) = p_WB;
  }
  for (int k = 0; k < num_joints(); ++k) q[impl_->mb.joint_q_index(k)] = joints[k];
  return q;
}

Eigen::VectorXd RobotModel::make_u(const Eigen::Vector3d& w_WB, const Eigen::Vector3d& v_WB,
                                   const Eigen::VectorXd& joint_rates) const {
  if (joint_rates.size() != num_joints())
    throw std::invalid_argument("make_u: expected " + std::to_string(num_joints()) +
                                " joint rates, got " + std::to_string(joint_rates.size()));
  Eigen::VectorXd u = Eigen::VectorXd::Zero(nu());
  if (floating()) {
    u.head<3>() = w_WB;
    u.segment<3>(3) = v_WB;
  }
  for (int k = 0; k < num_joints(); ++k) u[impl_->mb.joint_u_index(k)] = joint_rates[k];
  return u;
}

Eigen::VectorXd RobotModel::joint_angles(const Eigen::VectorXd& q) const {
  Eigen::VectorXd out(num_joints());
  for (int k = 0; k < num_joints(); ++k) out[k] = q[impl_->mb.joint_q_index(k)];
  return out;
}

Eigen::VectorXd RobotModel::joint_rates(const Eigen::VectorXd& u) const {
  Eigen::VectorXd out(num_joints());
  for (int k = 0; k < num_joints(); ++k) out[k] = u[impl_->mb.joint_u_index(k)];
  return out;
}

Eigen::VectorXd RobotModel::standing_q(const Eigen::Vector3d& leg_joints, const Terrain& terrain,
                                       double clearance) const {
  Eigen::VectorXd joints(num_joints());
  for (int leg = 0; leg < kNumLegs; ++leg) joints.segment<3>(3 * leg) = leg_joints;
  return standing_q(joints, terrain, clearance);
}

Eigen::VectorXd RobotModel::standing_q(const Eigen::VectorXd& joints, const Terrain& terrain,
                                       double clearance) const {
  const auto& legs = description().legs;
  if (!legs) throw std::invalid_argument("standing_q: " + description().source + " is not a quadruped");
  if (joints.size() != num_joints())
    throw std::invalid_argument("standing_q: " + std::to_string(joints.size()) +
                                " joint angles for a model with " + std::to_string(num_joints()));
  Eigen::VectorXd q = make_q(Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero(), joints);
  double lowest = std::numeric_limits<double>::infinity();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Eigen::Vector3d p = foot_position(q, leg);
    lowest = std::min(lowest, p.z() - (*legs)[leg].foot_radius - terrain.height(p.x(), p.y()));
  }
  q[6] += clearance - lowest;
  return q;
}

Eigen::MatrixXd RobotModel::mass_matrix(const Eigen::VectorXd& q) const {
  const SimTK::State s = impl_->at(q, nullptr, SimTK::Stage::Position);
  SimTK::Matrix M;
  impl_->mb.matter().calcM(s, M);
  Eigen::MatrixXd out(M.nrow(), M.ncol());
  for (int r = 0; r < M.nrow(); ++r)
    for (int c = 0; c < M.ncol(); ++c) out(r, c) = M(r, c);
  if (impl_->mb.num_rotors() == 0) return out;
  const Eigen::MatrixXd& P = impl_->mb.reduction();
  return P.transpose() * out * P;
}

Eigen::MatrixXd RobotModel::integrator_mass_matrix(const Eigen::VectorXd& q) const {
  const SimTK::State s = impl_->at(q, nullptr, SimTK::Stage::Position);
  Multibody::ReducedScratch w;
  impl_->mb.reduced_mass_matrix(s, w);
  return w.M;
}

bool RobotModel::composite_mass_matrix_applies() const {
  return impl_->mb.composite_mass_matrix_applies();
}

Eigen::VectorXd RobotModel::mass_times(const Eigen::VectorXd& q, const Eigen::VectorXd& v) const {
  const SimTK::State s = impl_->at(q, nullptr, SimTK::Stage::Position);
  if (v.size() != nu()) throw std::invalid_argument("mass_times: v has the wrong size");
  SimTK::Vector Mv;
  if (impl_->mb.num_rotors() == 0) {
    impl_->mb.matter().multiplyByM(s, to_simtk(v), Mv);
    return to_eigen(Mv);
  }
  impl_->mb.matter().multiplyByM(s, to_simtk(impl_->mb.reduction() * v), Mv);
  return impl_->reduce(to_eigen(Mv));
}

Eigen::VectorXd RobotModel::bias_force(const Eigen::VectorXd& q, const Eigen::VectorXd& u) const {
  const SimTK::State s = impl_->at(q, &u, SimTK::Stage::Velocity);
  const int nb = impl_->mb.matter().getNumBodies();
  SimTK::Vector cu;
  const int nu_ext = s.getNU();
  impl_->mb.matter().calcResidualForceIgnoringConstraints(
      s, SimTK::Vector(nu_ext, 0.0), SimTK::Vector_<SimTK::SpatialVec>(nb, SimTK::SpatialVec(SimTK::Vec3(0))),
      SimTK::Vector(nu_ext, 0.0), cu);
  return impl_->reduce(to_eigen(cu));
}

Eigen::VectorXd RobotModel::gravity_force(const Eigen::VectorXd& q) const {
  const SimTK::State s = impl_->at(q, nullptr, SimTK::Stage::Position);
  SimTK::Vector f;
  impl_->mb.matter().multiplyBySystemJacobianTranspose(
      s, impl_->mb.gravity().getBodyForces(s), f);
  return -impl_->reduce(to_eigen(f));
}

namespace {
Eigen::MatrixXd station_jacobian(const RobotModel::Impl& impl, const Eigen::VectorXd& q, int leg,
                                 const Eigen::Vector3d* p_WP);
}

Eigen::MatrixXd RobotModel::foot_jacobian(const Eigen::VectorXd& q, int leg) const {
  return station_jacobian(*impl_, q, leg, nullptr);
}

Eigen::MatrixXd RobotModel::point_jacobian(const Eigen::VectorXd& q, int leg,
                                           const Eigen::Vector3d& p_WP) const {
  return station_jacobian(*impl_, q, leg, &p_WP);
}

namespace {
Eigen::MatrixXd station_jacobian(const RobotModel::Impl& impl, const Eigen::VectorXd& q, int leg,
                                 const Eigen::Vector3d* p_WP) {
  const SimTK::State s = impl.at(q, nullptr, SimTK::Stage::Position);
  const SimTK::MobilizedBody& body = impl.mb.foot_body(leg);
  const SimTK::Vec3 station =
      p_WP ? body.findStationAtGroundPoint(s, SimTK::Vec3((*p_WP)[0], (*p_WP)[1], (*p_WP)[2]))
           : impl.mb.foot_station(leg);
  SimTK::Matrix J;
  impl.mb.matter().calcStationJacobian(s, body.getMobilizedBodyIndex(), station, J);
  // Rotors are leaves off the foot's path: their columns (after the robot's) are zero.
  const int nu = impl.mb.nu();
  Eigen::MatrixXd out(J.nrow(), nu);
  for (int r = 0; r < J.nrow(); ++r)
    for (int c = 0; c < nu; ++c) out(r, c) = J(r, c);
  return out;
}
}  // namespace

Eigen::Vector3d RobotModel::foot_position(const Eigen::VectorXd& q, int leg) const {
  const SimTK::State s = impl_->at(q, nullptr, SimTK::Stage::Position);
  return to_eigen(impl_->mb.foot_body(leg).findStationLocationInGround(
      s, impl_->mb.foot_station(leg)));
}

Eigen::Vector3d RobotModel::com_position(const Eigen::VectorXd& q) const {
  const SimTK::State s = impl_->at(q, nullptr, SimTK::Stage::Position);
  return to_eigen(impl_->mb.matter().calcSystemMassCenterLocationInGround(s));
}

const JointLimit* RobotModel::joint_limit(int k) const { return impl_->mb.joint_limit(k); }

double RobotModel::energy(const Eigen::VectorXd& q, const Eigen::VectorXd& u) const {
  const SimTK::State s = impl_->at(q, &u, SimTK::Stage::Dynamics);
  return impl_->mb.system().calcEnergy(s);
}

// ---------------------------------------------------------------------------------------------

struct Plant::Impl {
  Impl(const Multibody& mb, const SimTK::State& s0, const IntegratorConfig& cfg)
      : integrator(mb, s0, cfg) {}
  CvodeIntegrator integrator;
  bool torques_set = false;  // set_joint_torques since the last advance_to (the history's flag)
};

std::unique_ptr<Plant::Impl> Plant::make_impl(const RobotModel& model, const Eigen::VectorXd& q0,
                                              const Eigen::VectorXd& u0,
                                              const IntegratorConfig& config, double t0) {
  SimTK::State s0 = model.impl().at(q0, &u0, SimTK::Stage::Model);
  s0.setTime(t0);
  return std::make_unique<Plant::Impl>(model.impl().mb, s0, config);
}

Plant::Plant(const RobotModel& model, const Eigen::VectorXd& q0, const Eigen::VectorXd& u0,
             const IntegratorConfig& config, double t0)
    : model_(model) {
  impl_ = make_impl(model, q0, u0, config, t0);
  tau_ = Eigen::VectorXd::Zero(model.num_joints());
  config_ = config;
  q0_ = q0;
  u0_ = u0;
  t0_ = t0;
  pull();
}
Plant::~Plant() = default;

void Plant::pull() {
  const double* y = impl_->integrator.y();  // [q; u], the robot's (rotors are not integrated)
  const int nq = model_.nq(), nu = model_.nu();
  q_ = Eigen::Map<const Eigen::VectorXd>(y, nq);
  u_ = Eigen::Map<const Eigen::VectorXd>(y + nq, nu);
}

void Plant::set_joint_torques(const Eigen::VectorXd& tau) {
  if (tau.size() != model_.num_joints())
    throw std::invalid_argument("plant: expected " + std::to_string(model_.num_joints()) +
                                " joint torques, got " + std::to_string(tau.size()));
  for (int k = 0; k < tau.size(); ++k) {
    if (!std::isfinite(tau[k])) {
      std::ostringstream os;
      os << "plant: joint torque " << k;
      if (model_.description().legs && k < kNumJoints)  // leg-major, then extra (legs.hpp)
        os << " (" << kLegNames[static_cast<std::size_t>(k / kJointsPerLeg)] << " "
           << kJointRoles[static_cast<std::size_t>(k % kJointsPerLeg)] << ")";
      os << " is " << tau[k] << " at t = " << time() << " s; torques not applied";
      throw std::invalid_argument(os.str());
    }
  }
  impl_->integrator.set_joint_torques(tau);
  impl_->torques_set = true;
  tau_ = tau;
}

Eigen::VectorXd Plant::udot() const {
  Eigen::VectorXd out(model_.nu());
  if (impl_->integrator.sample_udot(out.data())) return out;
  Eigen::VectorXd y(model_.nq() + model_.nu());
  y << q_, u_;
  return state_derivative(y).tail(model_.nu());
}

Eigen::VectorXd Plant::udot_constrained() const {
  const SimTK::Vector& udot = impl_->integrator.accelerations().getUDot();
  Eigen::VectorXd out(model_.nu());
  for (int i = 0; i < model_.nu(); ++i) out[i] = udot[i];
  return out;
}

Eigen::VectorXd Plant::applied_joint_torques() const {
  return model_.impl().mb.applied_joint_torques(impl_->integrator.state());
}

void Plant::advance_to(double t_next) {
  if (keep_history_ && config_.restart_at_samples && impl_->torques_set) {
    // CVODE restarts at this sample (CvodeIntegrator::advance_to): everything before it is
    // summed up by the sample itself, so the history starts here (restore is then O(1)).
    history_.clear();
    q0_ = q_;
    u0_ = u_;
    t0_ = time();
    start_stats_ = stats();
  }
  try {
    impl_->integrator.advance_to(t_next);
  } catch (const IntegrationError&) {
    failed_ = true;  // CVODE's history now holds the failed attempt
    throw;
  }
  advanced_ = true;
  if (keep_history_) {
    history_.push_back(impl_->torques_set ? 1.0 : 0.0);
    history_.insert(history_.end(), tau_.data(), tau_.data() + tau_.size());
    history_.push_back(t_next);
  }
  impl_->torques_set = false;
  pull();
}

std::size_t PlantSnapshot::samples() const {
  return model_ ? history_.size() / static_cast<std::size_t>(num_joints_ + 2) : 0;
}

void Plant::enable_snapshots() {
  if (advanced_ && !keep_history_)
    throw std::logic_error("plant: enable_snapshots() must come before the first advance_to");
  keep_history_ = true;
}

PlantSnapshot Plant::save() const {
  if (!keep_history_) throw std::logic_error("plant: save() needs enable_snapshots() first");
  if (failed_)
    throw std::logic_error("plant: no snapshot after a failed advance_to (t = " +
                           std::to_string(time()) + " s)");
  PlantSnapshot s;
  s.model_ = &model_;
  s.num_joints_ = model_.num_joints();
  s.config_ = config_;
  s.q0_ = q0_;
  s.u0_ = u0_;
  s.t0_ = t0_;
  s.tau_ = tau_;
  s.t_ = time();
  s.torques_pending_ = impl_->torques_set;
  s.history_ = history_;
  s.start_stats_ = start_stats_;
  return s;
}

void Plant::restore(const PlantSnapshot& snapshot) {
  if (snapshot.model_ == nullptr)
    throw std::invalid_argument("plant: restore() of an empty snapshot (not from save())");
  if (snapshot.model_ != &model_)
    throw std::invalid_argument(
        "plant: restore() needs a snapshot of this plant's model (a snapshot is tied to the "
        "RobotModel it was saved from)");
  const int nj = model_.num_joints();
  auto impl = make_impl(model_, snapshot.q0_, snapshot.u0_, snapshot.config_, snapshot.t0_);
  const std::vector<double>& h = snapshot.history_;
  for (std::size_t k = 0; k < h.size(); k += static_cast<std::size_t>(nj) + 2) {
    if (h[k] != 0.0)
      impl->integrator.set_joint_torques(Eigen::Map<const Eigen::VectorXd>(&h[k + 1], nj));
    impl->integrator.advance_to(h[k + 1 + static_cast<std::size_t>(nj)]);
  }
  if (snapshot.torques_pending_) {  // torques set after the last advance
    impl->integrator.set_joint_torques(snapshot.tau_);
    impl->torques_set = true;
  }
  // Copies first, then no-throw moves: a failure up to here leaves the plant unchanged.
  Eigen::VectorXd tau = snapshot.tau_, q0 = snapshot.q0_, u0 = snapshot.u0_;
  std::vector<double> history = snapshot.history_;
  impl_ = std::move(impl);
  tau_ = std::move(tau);
  config_ = snapshot.config_;
  q0_ = std::move(q0);
  u0_ = std::move(u0);
  t0_ = snapshot.t0_;
  history_ = std::move(history);
  start_stats_ = snapshot.start_stats_;
  stats_base_ = snapshot.start_stats_;  // the fresh integrator counts from the start
  keep_history_ = true;
  failed_ = false;
  advanced_ = !history_.empty();
  pull();
}

double Plant::time() const { return impl_->integrator.time(); }

Eigen::Quaterniond Plant::quat_WB() const {
  return Eigen::Quaterniond(q_[0], q_[1], q_[2], q_[3]).normalized();
}

std::array<FootContact, kNumLegs> Plant::contacts() const {
  return model_.impl().mb.contact_force_element().evaluate_legs(impl_->integrator.state());
}

TrueSample Plant::true_sample() const {
  TrueSample truth;
  truth.t = time();
  truth.quat_WB = quat_WB();
  truth.p_WB = p_WB();
  truth.v_WB = v_WB();
  truth.w_WB = w_WB();
  // The leg joints (the first 12; extra joints, e.g. an arm, follow them and are read from q()).
  truth.q = model_.joint_angles(q_).head<kNumJoints>();
  truth.qd = model_.joint_rates(u_).head<kNumJoints>();
  truth.tau_cmd = tau_.head<kNumJoints>();
  return truth;
}

std::array<Eigen::Vector3d, kNumLegs> Plant::foot_positions() const {
  const Multibody& mb = model_.impl().mb;
  std::array<Eigen::Vector3d, kNumLegs> out;
  for (int leg = 0; leg < kNumLegs; ++leg)
    out[leg] = to_eigen(mb.foot_body(leg).findStationLocationInGround(impl_->integrator.state(),
                                                                      mb.foot_station(leg)));
  return out;
}

std::vector<std::pair<std::string, long>> named_step_limits(const IntegratorStats& stats,
                                                            const std::vector<std::string>& names) {
  if (stats.limiting.empty()) return {};
  if (stats.limiting.size() != names.size())
    throw std::invalid_argument("named_step_limits: " + std::to_string(stats.limiting.size()) +
                                " counts for " + std::to_string(names.size()) + " names");
  std::vector<std::size_t> order(names.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return stats.limiting[a] > stats.limiting[b];
  });
  std::vector<std::pair<std::string, long>> out;
  for (std::size_t i : order)
    if (stats.limiting[i] > 0) out.emplace_back(names[i], stats.limiting[i]);
  return out;
}

std::vector<std::string> Plant::state_names() const {
  const Multibody& mb = model_.impl().mb;
  const int nq = mb.nq();
  std::vector<std::string> names(static_cast<std::size_t>(nq + mb.nu()));
  for (std::size_t i = 0; i < names.size(); ++i)  // anything not named below
    names[i] = i < static_cast<std::size_t>(nq) ? "q" + std::to_string(i)
                                                : "u" + std::to_string(i - nq);
  if (model_.floating()) {  // a Free mobilizer first: q = [quaternion; p], u = [w; v]
    const char* q_names[] = {"trunk qw", "trunk qx", "trunk qy", "trunk qz",
                             "trunk x",  "trunk y",  "trunk z"};
    const char* u_names[] = {"trunk wx", "trunk wy", "trunk wz",
                             "trunk vx", "trunk vy", "trunk vz"};
    for (std::size_t i = 0; i < 7; ++i) names[i] = q_names[i];
    for (std::size_t i = 0; i < 6; ++i) names[static_cast<std::size_t>(nq) + i] = u_names[i];
  }
  const auto& bodies = model_.description().bodies;
  for (int k = 0; k < mb.num_joints(); ++k) {
    const std::string& joint = bodies[static_cast<std::size_t>(mb.joint_body(k))].joint;
    names[static_cast<std::size_t>(mb.joint_q_index(k))] = joint + " angle";
    names[static_cast<std::size_t>(nq) + static_cast<std::size_t>(mb.joint_u_index(k))] =
        joint + " rate";
  }
  return names;
}

IntegratorStats Plant::counters() const {
  IntegratorStats s = impl_->integrator.counters();
  s.add_counters(stats_base_);
  return s;
}

IntegratorStats Plant::stats() const {
  IntegratorStats s = impl_->integrator.stats();
  s += stats_base_;
  return s;
}

Eigen::VectorXd Plant::state_derivative(const Eigen::VectorXd& y) const {
  const int n = model_.nq() + model_.nu();
  if (y.size() != n) throw std::invalid_argument("plant: state_derivative needs nq + nu values");
  Eigen::VectorXd ydot(n);
  if (impl_->integrator.rhs(time(), y.data(), ydot.data()) != 0)
    throw std::runtime_error("plant: right-hand side refused the state");
  return ydot;
}

Eigen::MatrixXd Plant::newton_jacobian(const Eigen::VectorXd& y) const {
  const int n = model_.nq() + model_.nu();
  if (y.size() != n) throw std::invalid_argument("plant: newton_jacobian needs nq + nu values");
  if (!impl_->integrator.has_jacobian())
    throw std::logic_error("plant: this model's mobilizers have no Jacobian function");
  Eigen::MatrixXd J(n, n);
  if (impl_->integrator.jacobian(time(), y.data(), J.data()) != 0)
    throw std::runtime_error("plant: Jacobian refused the state");
  return J;
}

// ---------------------------------------------------------------------------------------------

}  // namespace footfall::model

#include "sim_multibody.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>


namespace footfall::model {
namespace {

SimTK::Vec3 to_simtk(const Eigen::Vector3d& v) { return SimTK::Vec3(v.x(), v.y(), v.z()); }

SimTK::Transform to_simtk(const Eigen::Isometry3d& X) {
  SimTK::Mat33 R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = X.linear()(r, c);
  return SimTK::Transform(SimTK::Rotation(R, true), to_simtk(Eigen::Vector3d(X.translation())));
}

SimTK::Body::Rigid make_body(double mass, const Eigen::Vector3d& p_BCom,
                             const Eigen::Matrix3d& I_Bcom) {
  const SimTK::Vec3 com = to_simtk(p_BCom);
  const SimTK::Mat33 I(I_Bcom(0, 0), I_Bcom(0, 1), I_Bcom(0, 2),  //
                       I_Bcom(1, 0), I_Bcom(1, 1), I_Bcom(1, 2),  //
                       I_Bcom(2, 0), I_Bcom(2, 1), I_Bcom(2, 2));
  // Simbody wants the inertia about the body origin.
  const SimTK::Inertia I_Bo = SimTK::Inertia(I).shiftFromMassCenter(com, mass);
  return SimTK::Body::Rigid(SimTK::MassProperties(mass, com, I_Bo));
}

SimTK::Body::Rigid make_body(const BodyDesc& b) { return make_body(b.mass, b.p_BCom, b.I_Bcom); }

// u_R - N u_j = 0 for one rotor R geared to joint j (a nonholonomic, i.e. velocity-level,
// constraint: positions are slaved by sync_rotors, so only its velocity and acceleration forms
// matter). Its force is G^T lambda with G = d(verr)/du: +lambda on the rotor, -N lambda on the
// joint (the gear's reaction).
class RotorGear : public SimTK::Constraint::Custom::Implementation {
 public:
  RotorGear(SimTK::SimbodyMatterSubsystem& matter, const SimTK::MobilizedBody& rotor,
            const SimTK::MobilizedBody& joint, double ratio)
      : Implementation(matter, 0, 1, 0), ratio_(ratio) {
    rotor_ = addConstrainedMobilizer(rotor);
    joint_ = addConstrainedMobilizer(joint);
  }
  Implementation* clone() const override { return new RotorGear(*this); }

  void calcVelocityErrors(const SimTK::State& s,
                          const SimTK::Array_<SimTK::SpatialVec, SimTK::ConstrainedBodyIndex>&,
                          const SimTK::Array_<SimTK::Real, SimTK::ConstrainedUIndex>& u,
                          SimTK::Array_<SimTK::Real>& verr) const override {
    verr[0] = getOneU(s, u, rotor_, SimTK::MobilizerUIndex(0)) -
              ratio_ * getOneU(s, u, joint_, SimTK::MobilizerUIndex(0));
  }
  void calcVelocityDotErrors(const SimTK::State& s,
                             const SimTK::Array_<SimTK::SpatialVec, SimTK::ConstrainedBodyIndex>&,
                             const SimTK::Array_<SimTK::Real, SimTK::ConstrainedUIndex>& udot,
                             SimTK::Array_<SimTK::Real>& vaerr) const override {
    vaerr[0] = getOneUDot(s, udot, rotor_, SimTK::MobilizerUIndex(0)) -
               ratio_ * getOneUDot(s, udot, joint_, SimTK::MobilizerUIndex(0));
  }
  void addInVelocityConstraintForces(
      const SimTK::State& s, const SimTK::Array_<SimTK::Real>& multipliers,
      SimTK::Array_<SimTK::SpatialVec, SimTK::ConstrainedBodyIndex>&,
      SimTK::Array_<SimTK::Real, SimTK::ConstrainedUIndex>& mobility) const override {
    const double lambda = multipliers[0];
    addInOneMobilityForce(s, rotor_, SimTK::MobilizerUIndex(0), lambda, mobility);
    addInOneMobilityForce(s, joint_, SimTK::MobilizerUIndex(0), -ratio_ * lambda, mobility);
  }

 private:
  double ratio_;
  SimTK::ConstrainedMobilizerIndex rotor_, joint_;
};

// Each joint's u index in `model_stage` (a state realized to Model); J has a `mobod`.
template <class J>
std::vector<int> u_indices(const SimTK::SimbodyMatterSubsystem& matter, const std::vector<J>& joints,
                           const SimTK::State& model_stage) {
  std::vector<int> u;
  u.reserve(joints.size());
  for (const J& j : joints) u.push_back(matter.getMobilizedBody(j.mobod).getFirstUIndex(model_stage));
  return u;
}

// The actuator model on the joints that have a motor: adds actuator_torque(command, qd) minus
// the command (which Force::DiscreteForces already applies), so the joint gets the motor's
// output. Evaluated at every right-hand side (plant.hpp says why).
class Actuators : public SimTK::Force::Custom::Implementation {
 public:
  struct Joint {
    SimTK::MobilizedBodyIndex mobod;
    double ratio;
    MotorDesc motor;
  };
  Actuators(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::Force::DiscreteForces& held,
            std::vector<Joint> joints)
      : matter_(matter), held_(held), joints_(std::move(joints)) {}

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>&,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobility) const override {
    const SimTK::Vector& cmd = held_.getAllMobilityForces(state);
    const SimTK::Vector& speeds = state.getU();
    for (std::size_t i = 0; i < joints_.size(); ++i) {
      const int u = u_[i];  // the joint's slot in the held forces
      const double tau_cmd = cmd.size() > u ? cmd[u] : 0.0;
      mobility[u] += actuator_torque(joints_[i].motor, joints_[i].ratio, tau_cmd, speeds[u]) -
                     tau_cmd;
    }
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
  void set_indices(const SimTK::State& model_stage) {
    u_ = u_indices(matter_, joints_, model_stage);
  }

 private:
  const SimTK::SimbodyMatterSubsystem& matter_;
  const SimTK::Force::DiscreteForces& held_;
  std::vector<Joint> joints_;
  std::vector<int> u_;  // per joint: its u index (set_indices, once the Model stage exists)
};

// Viscous plus smoothed dry friction on each revolute joint (tanh keeps the equations smooth
// for the implicit integrator; the smoothing velocity is a documented option).
class JointFriction : public SimTK::Force::Custom::Implementation {
 public:
  struct Joint {
    SimTK::MobilizedBodyIndex mobod;
    double damping, friction;
  };
  JointFriction(const SimTK::SimbodyMatterSubsystem& matter, std::vector<Joint> joints,
                double v_smooth)
      : matter_(matter), joints_(std::move(joints)), v_smooth_(v_smooth) {}

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>&,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobility) const override {
    const SimTK::Vector& speeds = state.getU();
    for (std::size_t i = 0; i < joints_.size(); ++i) {
      const Joint& j = joints_[i];
      const double qd = speeds[u_[i]];
      mobility[u_[i]] += -j.damping * qd - j.friction * std::tanh(qd / v_smooth_);
    }
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
  void set_indices(const SimTK::State& model_stage) {
    u_ = u_indices(matter_, joints_, model_stage);
  }

 private:
  const SimTK::SimbodyMatterSubsystem& matter_;
  std::vector<Joint> joints_;
  double v_smooth_;
  std::vector<int> u_;  // per joint: its u index (set_indices)
};

// The joint limit spring-dampers (plant.hpp JointLimit); no force inside the limits.
class JointLimits : public SimTK::Force::Custom::Implementation {
 public:
  JointLimits(const SimTK::SimbodyMatterSubsystem& matter,
              std::shared_ptr<const std::vector<Multibody::LimitJoint>> joints)
      : matter_(matter), joints_(std::move(joints)) {}

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>&,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobility) const override {
    const SimTK::Vector& angles = state.getQ();
    const SimTK::Vector& speeds = state.getU();
    for (std::size_t i = 0; i < joints_->size(); ++i) {
      const Multibody::LimitJoint& j = (*joints_)[i];
      const double q = angles[q_[i]];
      if (q >= j.limit.lower && q <= j.limit.upper) continue;  // exactly no force inside
      mobility[u_[i]] += joint_limit_torque(j.limit, q, speeds[u_[i]]).tau;
    }
  }
  void set_indices(const SimTK::State& model_stage) {
    u_ = u_indices(matter_, *joints_, model_stage);
    q_.clear();
    for (const Multibody::LimitJoint& j : *joints_)
      q_.push_back(matter_.getMobilizedBody(j.mobod).getFirstQIndex(model_stage));
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override {
    double e = 0;
    for (const Multibody::LimitJoint& j : *joints_)
      e += joint_limit_energy(j.limit, matter_.getMobilizedBody(j.mobod).getOneQ(state, 0));
    return e;
  }

 private:
  const SimTK::SimbodyMatterSubsystem& matter_;
  std::shared_ptr<const std::vector<Multibody::LimitJoint>> joints_;
  std::vector<int> u_, q_;  // per joint: its u and q index (set_indices)
};

// Excursion past the nearer limit (> 0 outside) and its side sigma (+1 upper, -1 lower).
std::pair<double, double> limit_excursion(const JointLimit& l, double q) {
  if (q > l.upper) return {q - l.upper, 1.0};
  if (q < l.lower) return {l.lower - q, -1.0};
  return {0.0, 0.0};
}

}  // namespace

JointLimitTorque joint_limit_torque(const JointLimit& l, double q, double qd) {
  const auto [delta, sigma] = limit_excursion(l, q);
  JointLimitTorque out;
  if (!(delta > 0)) return out;
  const double w = l.width, k = l.stiffness, d = l.damping;
  const bool band = delta < w;
  const double s = band ? k * delta * delta / (2 * w) : k * (delta - 0.5 * w);
  const double ds = band ? k * delta / w : k;
  const double x = delta / w;
  const double r = band ? x * x * (3 - 2 * x) : 1.0;  // smoothstep
  const double dr = band ? 6 * x * (1 - x) / w : 0.0;
  const double delta_dot = sigma * qd;
  const double f = s + d * r * delta_dot;
  if (!(f > 0)) return out;  // leaving faster than the spring pushes: no pull
  out.tau = -sigma * f;
  out.dtau_dq = -(ds + d * dr * delta_dot);
  out.dtau_dqd = -d * r;
  return out;
}

double joint_limit_energy(const JointLimit& l, double q) {
  const double delta = limit_excursion(l, q).first, w = l.width, k = l.stiffness;
  if (!(delta > 0)) return 0.0;
  if (delta < w) return k * delta * delta * delta / (6 * w);
  return k * (0.5 * delta * delta - 0.5 * w * delta + w * w / 6);
}

double actuator_torque(const MotorDesc& motor, double gear_ratio, double tau_cmd, double qd) {
  const double kt = motor.torque_constant;
  const double tau_m = tau_cmd / gear_ratio;      // motor side [N m]
  const double current = tau_m / (1.5 * kt);      // [A]
  const double emf = 2.0 * kt * gear_ratio * qd;  // back-EMF [V]
  const double v = std::clamp(current * motor.resistance + emf, -motor.max_voltage,
                              motor.max_voltage);
  const double out_m = std::clamp(1.5 * kt * (v - emf) / motor.resistance, -motor.max_torque,
                                  motor.max_torque);
  return gear_ratio * out_m;
}

Multibody::Multibody(RobotDescription robot, const ModelOptions& options,
                     std::shared_ptr<const Terrain> terrain, const ContactParams& contact)
    : robot_(std::move(robot)), options_(options) {
  if (robot_.bodies.empty()) throw ModelError(robot_.source + ": robot has no bodies");
  if (!(options_.friction_velocity > 0))
    throw std::invalid_argument("multibody: friction_velocity must be > 0");
  if (!(options_.joint_limit_scale >= 0) || !std::isfinite(options_.joint_limit_scale))
    throw std::invalid_argument("multibody: joint_limit_scale must be finite and >= 0");
  if (!(options_.joint_limit_frequency > 0) || !(options_.joint_limit_damping_ratio >= 0) ||
      !(options_.joint_limit_width > 0))
    throw std::invalid_argument("multibody: joint_limit_frequency and joint_limit_width must be "
                                "> 0, joint_limit_damping_ratio >= 0");
  if (options_.rotors == RotorModel::kArmature)
    throw std::invalid_argument("multibody: rotors = armature is an estimator approximation; the "
                                "plant models rotors exact or lumped");
  // The bodies Simbody gets: rotors welded to their carriers when lumped.
  const RobotDescription built = approximate_rotors(robot_, options_.rotors);
  system_ = std::make_unique<SimTK::MultibodySystem>();
  matter_ = std::make_unique<SimTK::SimbodyMatterSubsystem>(*system_);
  forces_ = std::make_unique<SimTK::GeneralForceSubsystem>(*system_);
  gravity_ = std::make_unique<SimTK::Force::Gravity>(*forces_, *matter_,
                                                     SimTK::Vec3(0, 0, -options_.gravity));
  torques_ = std::make_unique<SimTK::Force::DiscreteForces>(*forces_, *matter_);
  matter_->setShowDefaultGeometry(false);

  body_mobod_.resize(built.bodies.size());
  std::vector<JointFriction::Joint> friction;
  std::vector<Actuators::Joint> actuated;
  for (size_t i = 0; i < built.bodies.size(); ++i) {
    const BodyDesc& b = built.bodies[i];
    const bool is_ground = b.parent < 0 && b.type == JointType::kWeld && b.mass <= 0;
    if (is_ground) {
      body_mobod_[i] = SimTK::GroundIndex;
      continue;
    }
    SimTK::MobilizedBody& parent =
        b.parent < 0 ? matter_->updGround() : matter_->updMobilizedBody(body_mobod_[b.parent]);
    switch (b.type) {
      case JointType::kFloating: {
        SimTK::MobilizedBody::Free mb(parent, SimTK::Transform(), make_body(b),
                                      SimTK::Transform());
        body_mobod_[i] = mb.getMobilizedBodyIndex();
        break;
      }
      case JointType::kWeld: {
        SimTK::MobilizedBody::Weld mb(parent, to_simtk(b.X_PJ), make_body(b), SimTK::Transform());
        body_mobod_[i] = mb.getMobilizedBodyIndex();
        break;
      }
      case JointType::kRevolute: {
        // Pin turns about the common z of F and M: put z along the URDF axis in both.
        const SimTK::Rotation R_JA(SimTK::UnitVec3(to_simtk(b.axis_J)), SimTK::ZAxis);
        const SimTK::Transform X_PF = to_simtk(b.X_PJ) * SimTK::Transform(R_JA);
        SimTK::MobilizedBody::Pin mb(parent, X_PF, make_body(b), SimTK::Transform(R_JA));
        body_mobod_[i] = mb.getMobilizedBodyIndex();
        joint_body_.push_back(static_cast<int>(i));
        if (options_.joint_friction && (b.damping > 0 || b.friction > 0))
          friction.push_back({mb.getMobilizedBodyIndex(), b.damping, b.friction});
        motors_.push_back(nullptr);
        gear_.push_back(1.0);
        if (options_.actuator && b.transmission && b.transmission->motor) {
          motors_.back() = &*robot_.bodies[i].transmission->motor;
          gear_.back() = b.transmission->gear_ratio;
          actuated.push_back({mb.getMobilizedBodyIndex(), b.transmission->gear_ratio,
                              *b.transmission->motor});
        }
        break;
      }
    }
  }
  // Rotors after every robot body, so their q/u follow the robot's in the State.
  std::vector<std::pair<SimTK::MobilizedBodyIndex, int>> rotor_mobods;  // (rotor, joint k)
  for (size_t k = 0; k < joint_body_.size(); ++k) {
    const BodyDesc& b = built.bodies[static_cast<size_t>(joint_body_[k])];
    const RotorDesc* r = b.rotor();
    if (!r) continue;
    const SimTK::Rotation R_RA(SimTK::UnitVec3(to_simtk(r->axis_R)), SimTK::ZAxis);
    const SimTK::Transform X_PF = to_simtk(r->X_PR) * SimTK::Transform(R_RA);
    SimTK::MobilizedBody::Pin rotor(matter_->updMobilizedBody(body_mobod_[b.parent]), X_PF,
                                    make_body(r->mass, r->p_RCom, r->I_Rcom),
                                    SimTK::Transform(R_RA));
    const SimTK::MobilizedBody& joint = matter_->getMobilizedBody(body_mobod_[joint_body_[k]]);
    // The handle adopts the constraint into the matter subsystem; it need not outlive this.
    const SimTK::Constraint::Custom gear(
        new RotorGear(*matter_, rotor, joint, b.transmission->gear_ratio));
    (void)gear;
    rotor_mobods.emplace_back(rotor.getMobilizedBodyIndex(), static_cast<int>(k));
  }
  // The custom forces read and write State vectors by index; the indices exist once the Model
  // stage is realized (set below, never changed after).
  JointFriction* friction_force = nullptr;
  JointLimits* limit_force = nullptr;
  Actuators* actuator_force = nullptr;
  if (!friction.empty()) {
    friction_force = new JointFriction(*matter_, std::move(friction), options_.friction_velocity);
    SimTK::Force::Custom(*forces_, friction_force);  // the subsystem owns it
  }
  limits_ = std::make_shared<std::vector<LimitJoint>>();
  if (options_.joint_limit_scale > 0) {
    for (size_t k = 0; k < joint_body_.size(); ++k) {
      const BodyDesc& b = built.bodies[static_cast<size_t>(joint_body_[k])];
      if (!(b.lower < b.upper) || b.upper - b.lower >= 1e9) continue;  // continuous or fixed
      JointLimit l;
      l.lower = b.lower;
      l.upper = b.upper;
      l.width = options_.joint_limit_width;
      limits_->push_back({body_mobod_[static_cast<size_t>(joint_body_[k])], static_cast<int>(k),
                          -1, l});
    }
    if (!limits_->empty()) {
      limit_force = new JointLimits(*matter_, limits_);
      SimTK::Force::Custom(*forces_, limit_force);
    }
  }
  if (terrain) {
    if (!robot_.legs)
      throw ModelError(robot_.source + ": foot contact needs a quadruped (leg map) description");
    std::vector<FootStation> feet;
    feet.reserve(kNumLegs);
    for (int leg = 0; leg < kNumLegs; ++leg)
      feet.push_back({foot_body(leg).getMobilizedBodyIndex(), foot_station(leg),
                      (*robot_.legs)[leg].foot_radius});
    contact_ = add_foot_contact(*forces_, *matter_, std::move(terrain), contact, std::move(feet));
    contact_index_ = contact_.getForceIndex();
  }

  if (!actuated.empty()) {
    actuator_force = new Actuators(*matter_, *torques_, std::move(actuated));
    SimTK::Force::Custom(*forces_, actuator_force);
  }

  system_->realizeTopology();
  default_state_ = system_->getDefaultState();
  system_->realizeModel(default_state_);
  if (friction_force) friction_force->set_indices(default_state_);
  if (limit_force) limit_force->set_indices(default_state_);
  if (actuator_force) actuator_force->set_indices(default_state_);
  nq_ = default_state_.getNQ() - static_cast<int>(rotor_mobods.size());
  nu_ = default_state_.getNU() - static_cast<int>(rotor_mobods.size());
  for (int body : joint_body_) {
    const SimTK::MobilizedBody& mb = matter_->getMobilizedBody(body_mobod_[body]);
    joint_q_.push_back(mb.getFirstQIndex(default_state_));
    joint_u_.push_back(mb.getFirstUIndex(default_state_));
  }
  const int nu_ext = default_state_.getNU();
  P_ = Eigen::MatrixXd::Zero(nu_ext, nu_);
  P_.topRows(nu_).setIdentity();
  for (const auto& [index, k] : rotor_mobods) {
    const SimTK::MobilizedBody& mb = matter_->getMobilizedBody(index);
    Rotor r;
    r.joint = k;
    r.ratio = built.bodies[static_cast<size_t>(joint_body_[k])].transmission->gear_ratio;
    r.q = mb.getFirstQIndex(default_state_);
    r.u = mb.getFirstUIndex(default_state_);
    if (r.q < nq_ || r.u < nu_)
      throw std::logic_error("multibody: a rotor's coordinates are not after the robot's");
    P_(r.u, joint_u_[k]) = r.ratio;
    rotors_.push_back(r);
  }
  setup_composite_mass_matrix();
  if (options_.joint_friction)
    for (int k = 0; k < num_joints(); ++k) {
      const BodyDesc& b = built.bodies[static_cast<size_t>(joint_body_[k])];
      if (b.damping > 0 || b.friction > 0) friction_.push_back({joint_u_[k], b.damping, b.friction});
    }
  set_limit_gains();
}

void Multibody::set_limit_gains() {
  if (limits_->empty()) return;
  // Reflected inertia I_k = M_red(k, k) at the zero pose (rotors' N^2 I_spin included).
  SimTK::State s = default_state_;
  system_->realize(s, SimTK::Stage::Position);
  ReducedScratch w;
  reduced_mass_matrix(s, w);
  const double omega = 2 * SimTK::Pi * options_.joint_limit_frequency;  // [rad/s]
  for (LimitJoint& j : *limits_) {
    j.u = joint_u_[j.k];
    const double inertia = w.M(j.u, j.u);
    j.limit.stiffness = options_.joint_limit_scale * inertia * omega * omega;
    j.limit.damping = 2 * options_.joint_limit_damping_ratio * std::sqrt(j.limit.stiffness * inertia);
  }
}

const JointLimit* Multibody::joint_limit(int k) const {
  for (const LimitJoint& j : *limits_)
    if (j.k == k) return &j.limit;
  return nullptr;
}

void Multibody::sync_rotors(SimTK::State& state) const {
  if (rotors_.empty()) return;
  SimTK::Vector& q = state.updQ();
  for (const Rotor& r : rotors_) q[r.q] = r.ratio * q[joint_q_[r.joint]];
  SimTK::Vector& u = state.updU();
  for (const Rotor& r : rotors_) u[r.u] = r.ratio * u[joint_u_[r.joint]];
}

void Multibody::reduced_udot(const SimTK::State& s, ReducedScratch& w, double* udot) const {
  const int nu_ext = s.getNU();
  if (w.zero.size() != nu_ext) {
    w.zero = SimTK::Vector(nu_ext, 0.0);
    w.v = SimTK::Vector(nu_ext, 0.0);
    w.M = Eigen::MatrixXd::Zero(nu_, nu_);
    w.f = Eigen::VectorXd::Zero(nu_);
    // The factorization's storage comes with its first compute() (the same size after that);
    // assigning a preallocated LLT(n) copies its unset fields (GCC -Wmaybe-uninitialized).
  }
  matter_->calcResidualForceIgnoringConstraints(
      s, system_->getMobilityForces(s, SimTK::Stage::Dynamics),
      system_->getRigidBodyForces(s, SimTK::Stage::Dynamics), w.zero, w.residual);
  for (int k = 0; k < nu_; ++k) w.f[k] = -w.residual[k];
  for (const Rotor& r : rotors_) w.f[joint_u_[r.joint]] -= r.ratio * w.residual[r.u];
  reduced_mass_matrix(s, w);
  w.llt.compute(w.M);
  Eigen::Map<Eigen::VectorXd>(udot, nu_) = w.llt.solve(w.f);
}

void Multibody::reduced_mass_matrix(const SimTK::State& s, ReducedScratch& w) const {
  if (crba_ok_) {
    composite_mass_matrix(s, w);
  } else {
    reduced_mass_matrix_calcm(s, w);
  }
}

void Multibody::reduced_mass_matrix_calcm(const SimTK::State& s, ReducedScratch& w) const {
  // M_red = P^T M_ext P from Simbody's M_ext (calcM); P is the identity plus one N per rotor.
  matter_->calcM(s, w.Mext);
  const int n = w.Mext.nrow();
  if (w.Mx.rows() != n) w.Mx.resize(n, n);
  for (int c = 0; c < n; ++c)
    for (int r = 0; r < n; ++r) w.Mx(r, c) = w.Mext(r, c);
  reduce_by_rotors(w);
}

namespace {
// d actuator_torque / d qd [N m s/rad]: zero below the limits (the output is the command) and
// at the torque limit; on the voltage limit the back-EMF term, -N^2 3 K_t^2 / R.
double actuator_slope(const MotorDesc& motor, double gear_ratio, double tau_cmd, double qd) {
  const double kt = motor.torque_constant;
  const double current = tau_cmd / gear_ratio / (1.5 * kt);
  const double emf = 2.0 * kt * gear_ratio * qd;
  const double v_free = current * motor.resistance + emf;
  if (std::abs(v_free) <= motor.max_voltage) return 0.0;
  const double v = std::copysign(motor.max_voltage, v_free);
  const double out_m = 1.5 * kt * (v - emf) / motor.resistance;
  if (std::abs(out_m) >= motor.max_torque) return 0.0;
  return -gear_ratio * gear_ratio * 3.0 * kt * kt / motor.resistance;
}
}  // namespace

void Multibody::add_force_derivatives(const SimTK::State& s, Eigen::MatrixXd& D_x,
                                      Eigen::MatrixXd& D_u, SimTK::Matrix& js) const {
  const SimTK::Vector& u = s.getU();
  for (const FrictionJoint& j : friction_) {
    const double th = std::tanh(u[j.u] / options_.friction_velocity);
    D_u(j.u, j.u) -= j.damping + j.friction * (1.0 - th * th) / options_.friction_velocity;
  }
  const SimTK::Vector& q = s.getQ();
  for (const LimitJoint& j : *limits_) {
    const JointLimitTorque t = joint_limit_torque(j.limit, q[joint_q_[j.k]], u[j.u]);
    D_x(j.u, j.u) += t.dtau_dq;
    D_u(j.u, j.u) += t.dtau_dqd;
  }
  bool any_motor = false;
  for (const MotorDesc* m : motors_) any_motor = any_motor || m;
  if (any_motor) {
    const SimTK::Vector& cmd = torques_->getAllMobilityForces(s);
    for (int k = 0; k < num_joints(); ++k) {
      if (!motors_[k]) continue;
      const int ju = joint_u_[k];
      const double tau_cmd = cmd.size() > ju ? cmd[ju] : 0.0;
      D_u(ju, ju) += actuator_slope(*motors_[k], gear_[k], tau_cmd, u[ju]);
    }
  }
  if (has_contact()) contact_force().add_generalized_derivatives(s, nu_, D_x, D_u, js);
}

Eigen::VectorXd Multibody::applied_joint_torques(const SimTK::State& state) const {
  Eigen::VectorXd tau = joint_torques(state);
  for (int k = 0; k < num_joints(); ++k) {
    if (motors_[k])
      tau[k] = actuator_torque(*motors_[k], gear_[k], tau[k], state.getU()[joint_u_[k]]);
  }
  return tau;
}

Multibody::~Multibody() = default;

const FootContactForce& Multibody::contact_force() const {
  if (!has_contact()) throw std::logic_error("multibody: no contact force element");
  return contact_.model();
}

const SimTK::MobilizedBody& Multibody::mobod(int body) const {
  return matter_->getMobilizedBody(body_mobod_.at(body));
}

SimTK::Vec3 Multibody::foot_station(int leg) const {
  if (!robot_.legs) throw std::logic_error("multibody: not a quadruped");
  return to_simtk((*robot_.legs)[leg].p_KF);
}

const SimTK::MobilizedBody& Multibody::foot_body(int leg) const {
  if (!robot_.legs) throw std::logic_error("multibody: not a quadruped");
  return mobod((*robot_.legs)[leg].body[2]);
}

void Multibody::set_joint_torques(SimTK::State& state, const Eigen::VectorXd& tau) const {
  if (tau.size() != num_joints())
    throw std::invalid_argument("multibody: expected " + std::to_string(num_joints()) +
                                " joint torques, got " + std::to_string(tau.size()));
  SimTK::Vector f(state.getNU(), 0.0);  // rotors' slots (after the robot's) stay 0
  for (int k = 0; k < num_joints(); ++k) f[joint_u_[k]] = tau[k];
  torques_->setAllMobilityForces(state, f);
}

Eigen::VectorXd Multibody::joint_torques(const SimTK::State& state) const {
  const SimTK::Vector& f = torques_->getAllMobilityForces(state);
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(num_joints());
  if (f.size() == 0) return tau;  // never set: no torque
  for (int k = 0; k < num_joints(); ++k) tau[k] = f[joint_u_[k]];
  return tau;
}

double Multibody::energy(const SimTK::State& state) const {
  system_->realize(state, SimTK::Stage::Dynamics);
  return system_->calcEnergy(state);
}

}  // namespace footfall::model

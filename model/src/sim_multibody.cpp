#include "sim_multibody.hpp"

#include <cmath>
#include <stdexcept>


namespace footfall::model {
namespace {

SimTK::Vec3 to_simtk(const Eigen::Vector3d& v) { return SimTK::Vec3(v.x(), v.y(), v.z()); }

SimTK::Transform to_simtk(const Eigen::Isometry3d& X) {
  SimTK::Mat33 R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = X.linear()(r, c);
  return SimTK::Transform(SimTK::Rotation(R, true), to_simtk(Eigen::Vector3d(X.translation())));
}

SimTK::Body::Rigid make_body(const BodyDesc& b) {
  const SimTK::Vec3 com = to_simtk(b.p_BCom);
  const SimTK::Mat33 I(b.I_Bcom(0, 0), b.I_Bcom(0, 1), b.I_Bcom(0, 2),  //
                       b.I_Bcom(1, 0), b.I_Bcom(1, 1), b.I_Bcom(1, 2),  //
                       b.I_Bcom(2, 0), b.I_Bcom(2, 1), b.I_Bcom(2, 2));
  // Simbody wants the inertia about the body origin.
  const SimTK::Inertia I_Bo = SimTK::Inertia(I).shiftFromMassCenter(com, b.mass);
  return SimTK::Body::Rigid(SimTK::MassProperties(b.mass, com, I_Bo));
}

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
    for (const Joint& j : joints_) {
      const SimTK::MobilizedBody& mb = matter_.getMobilizedBody(j.mobod);
      const double qd = mb.getOneU(state, 0);
      mb.applyOneMobilityForce(state, 0,
                               -j.damping * qd - j.friction * std::tanh(qd / v_smooth_),
                               mobility);
    }
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  const SimTK::SimbodyMatterSubsystem& matter_;
  std::vector<Joint> joints_;
  double v_smooth_;
};

}  // namespace

Multibody::Multibody(RobotDescription robot, const ModelOptions& options,
                     std::shared_ptr<const Terrain> terrain, const ContactParams& contact)
    : robot_(std::move(robot)), options_(options) {
  if (robot_.bodies.empty()) throw ModelError(robot_.source + ": robot has no bodies");
  if (!(options_.friction_velocity > 0))
    throw std::invalid_argument("multibody: friction_velocity must be > 0");
  system_ = std::make_unique<SimTK::MultibodySystem>();
  matter_ = std::make_unique<SimTK::SimbodyMatterSubsystem>(*system_);
  forces_ = std::make_unique<SimTK::GeneralForceSubsystem>(*system_);
  gravity_ = std::make_unique<SimTK::Force::Gravity>(*forces_, *matter_,
                                                     SimTK::Vec3(0, 0, -options_.gravity));
  torques_ = std::make_unique<SimTK::Force::DiscreteForces>(*forces_, *matter_);
  matter_->setShowDefaultGeometry(false);

  body_mobod_.resize(robot_.bodies.size());
  std::vector<JointFriction::Joint> friction;
  for (size_t i = 0; i < robot_.bodies.size(); ++i) {
    const BodyDesc& b = robot_.bodies[i];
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
        break;
      }
    }
  }
  if (!friction.empty())
    SimTK::Force::Custom(*forces_,
                         new JointFriction(*matter_, std::move(friction), options_.friction_velocity));
  if (terrain) {
    if (!robot_.legs)
      throw ModelError(robot_.source + ": foot contact needs a quadruped (leg map) description");
    std::vector<FootStation> feet;
    feet.reserve(kNumLegs);
    for (int leg = 0; leg < kNumLegs; ++leg)
      feet.push_back({foot_body(leg).getMobilizedBodyIndex(), foot_station(leg)});
    ContactParams params = contact;
    params.foot_radius = (*robot_.legs)[0].foot_radius;
    contact_ = add_foot_contact(*forces_, *matter_, std::move(terrain), params, std::move(feet));
    contact_index_ = contact_.getForceIndex();
  }

  system_->realizeTopology();
  default_state_ = system_->getDefaultState();
  system_->realizeModel(default_state_);
  nq_ = default_state_.getNQ();
  nu_ = default_state_.getNU();
  for (int body : joint_body_) {
    const SimTK::MobilizedBody& mb = matter_->getMobilizedBody(body_mobod_[body]);
    joint_q_.push_back(mb.getFirstQIndex(default_state_));
    joint_u_.push_back(mb.getFirstUIndex(default_state_));
  }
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
  SimTK::Vector f(nu_, 0.0);
  for (int k = 0; k < num_joints(); ++k) f[joint_u_[k]] = tau[k];
  torques_->setAllMobilityForces(state, f);
}

Eigen::VectorXd Multibody::joint_torques(const SimTK::State& state) const {
  const SimTK::Vector& f = torques_->getAllMobilityForces(state);
  Eigen::VectorXd tau(num_joints());
  for (int k = 0; k < num_joints(); ++k) tau[k] = f[joint_u_[k]];
  return tau;
}

double Multibody::energy(const SimTK::State& state) const {
  system_->realize(state, SimTK::Stage::Dynamics);
  return system_->calcEnergy(state);
}

}  // namespace footfall::model

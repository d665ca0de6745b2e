#include "sim_contact.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace footfall::model {
namespace {

Eigen::Vector3d to_eigen(const SimTK::Vec3& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }
SimTK::Vec3 to_simtk(const Eigen::Vector3d& v) { return SimTK::Vec3(v.x(), v.y(), v.z()); }

}  // namespace

FootContactForce::FootContactForce(const SimTK::SimbodyMatterSubsystem& matter,
                                   std::shared_ptr<const Terrain> terrain,
                                   const ContactParams& params, std::vector<FootStation> feet)
    : terrain_(std::move(terrain)), params_(params), feet_(std::move(feet)) {
  if (!terrain_) throw std::invalid_argument("FootContactForce: terrain must not be null");
  params_.validate();
  bodies_.reserve(feet_.size());
  foot_params_.reserve(feet_.size());
  for (std::size_t i = 0; i < feet_.size(); ++i) {
    const SimTK::MobilizedBodyIndex b = feet_[i].body;
    if (!b.isValid() || int(b) >= matter.getNumBodies())
      throw std::invalid_argument("FootContactForce: feet[" + std::to_string(i) +
                                  "].body is not a body of the matter subsystem (index " +
                                  (b.isValid() ? std::to_string(int(b)) : std::string("invalid")) +
                                  ", " + std::to_string(matter.getNumBodies()) + " bodies)");
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(feet_[i].p_BS[k]))
        throw std::invalid_argument("FootContactForce: feet[" + std::to_string(i) +
                                    "].p_BS must be finite");
    bodies_.push_back(matter.getMobilizedBody(b));
    foot_params_.push_back(params_);
    foot_params_.back().foot_radius = feet_[i].radius;
    foot_params_.back().validate();
  }
}

FootContact FootContactForce::evaluate_foot(const SimTK::State& state, std::size_t i) const {
  const SimTK::MobilizedBody& body = bodies_[i];
  const SimTK::Vec3& p_BS = feet_[i].p_BS;
  const Eigen::Vector3d p_WS = to_eigen(body.findStationLocationInGround(state, p_BS));
  const Eigen::Vector3d v_WS = to_eigen(body.findStationVelocityInGround(state, p_BS));
  const Eigen::Vector3d w_WB = to_eigen(body.getBodyAngularVelocity(state));
  return compute_foot_contact(*terrain_, p_WS, v_WS, w_WB, foot_params_[i]);
}

void FootContactForce::calcForce(const SimTK::State& state,
                                 SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
  for (std::size_t i = 0; i < feet_.size(); ++i) {
    const FootContact c = evaluate_foot(state, i);
    if (!c.in_contact) continue;
    const SimTK::MobilizedBody& body = bodies_[i];
    // Spatial force on the body: moment about the body origin Bo, then force; both in Ground.
    const SimTK::Vec3 f_W = to_simtk(c.f_W);
    const SimTK::Vec3 p_BoC_W = to_simtk(c.p_WC) - body.getBodyOriginLocation(state);
    bodyForces[body.getMobilizedBodyIndex()] += SimTK::SpatialVec(p_BoC_W % f_W, f_W);
  }
}

void FootContactForce::add_generalized_derivatives(const SimTK::State& state, int nu,
                                                   Eigen::MatrixXd& D_x, Eigen::MatrixXd& D_u,
                                                   SimTK::Matrix& js) const {
  Eigen::Matrix3d K_p, K_v;
  Eigen::MatrixXd J(3, nu);
  for (std::size_t i = 0; i < feet_.size(); ++i) {
    const SimTK::MobilizedBody& body = bodies_[i];
    const SimTK::Vec3& p_BS = feet_[i].p_BS;
    const Eigen::Vector3d p_WS = to_eigen(body.findStationLocationInGround(state, p_BS));
    const Eigen::Vector3d v_WS = to_eigen(body.findStationVelocityInGround(state, p_BS));
    const Eigen::Vector3d w_WB = to_eigen(body.getBodyAngularVelocity(state));
    if (!foot_contact_derivatives(*terrain_, p_WS, v_WS, w_WB, foot_params_[i], K_p, K_v)) continue;
    body.getMatterSubsystem().calcStationJacobian(state, body.getMobilizedBodyIndex(), p_BS, js);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < nu; ++c) J(r, c) = js(r, c);
    D_x.noalias() += J.transpose() * (K_p * J);
    D_u.noalias() += J.transpose() * (K_v * J);
  }
}

SimTK::Real FootContactForce::calcPotentialEnergy(const SimTK::State& state) const {
  double energy = 0.0;
  for (std::size_t i = 0; i < feet_.size(); ++i) {
    const Eigen::Vector3d p_WS =
        to_eigen(bodies_[i].findStationLocationInGround(state, feet_[i].p_BS));
    const double g = foot_signed_distance(*terrain_, p_WS, feet_[i].radius);
    if (g < 0.0) energy += contact_potential_energy(-g, foot_params_[i]);
  }
  return energy;
}

void FootContactForce::evaluate(const SimTK::State& state, FootContact* out, std::size_t n) const {
  if (state.getSystemStage() < SimTK::Stage::Velocity)
    throw std::logic_error(
        "FootContactForce::evaluate: the state must be realized to Velocity, it is at " +
        state.getSystemStage().getName());
  if (n != feet_.size())
    throw std::invalid_argument("FootContactForce::evaluate: room for " + std::to_string(n) +
                                " results, but " + std::to_string(feet_.size()) + " feet");
  for (std::size_t i = 0; i < n; ++i) out[i] = evaluate_foot(state, i);
}

std::vector<FootContact> FootContactForce::evaluate(const SimTK::State& state) const {
  std::vector<FootContact> out(feet_.size());
  evaluate(state, out.data(), out.size());
  return out;
}

// ---------------------------------------------------------------------------------------------

FootContactElement::FootContactElement(SimTK::GeneralForceSubsystem& forces,
                                       const SimTK::SimbodyMatterSubsystem& matter,
                                       std::shared_ptr<const Terrain> terrain,
                                       const ContactParams& params, std::vector<FootStation> feet)
    : SimTK::Force::Custom(
          forces, new FootContactForce(matter, std::move(terrain), params, std::move(feet))) {}

const FootContactForce& FootContactElement::model() const {
  if (isEmptyHandle())
    throw std::logic_error("FootContactElement: empty handle (default-constructed)");
  // Only FootContactElement's constructor installs the implementation, so the cast is exact.
  return static_cast<const FootContactForce&>(getImplementation());
}

std::array<FootContact, kNumLegs> FootContactElement::evaluate_legs(
    const SimTK::State& state) const {
  std::array<FootContact, kNumLegs> out;
  model().evaluate(state, out.data(), out.size());
  return out;
}

FootContactElement add_foot_contact(SimTK::GeneralForceSubsystem& forces,
                                    const SimTK::SimbodyMatterSubsystem& matter,
                                    std::shared_ptr<const Terrain> terrain,
                                    const ContactParams& params, std::vector<FootStation> feet) {
  return FootContactElement(forces, matter, std::move(terrain), params, std::move(feet));
}

// ---------------------------------------------------------------------------------------------

std::vector<BallSample> simulate_ball_on_terrain(std::shared_ptr<const Terrain> terrain,
                                                 const ContactParams& params,
                                                 const BallRunConfig& config) {
  config.validate();
  params.validate();
  if (!config.can_rotate && config.w_WB0.squaredNorm() != 0.0)
    throw std::invalid_argument("BallRunConfig: w_WB0 must be zero when can_rotate is false");

  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  SimTK::Force::Gravity gravity(forces, matter, SimTK::Vec3(0.0, 0.0, -config.gravity));
  const double r = params.foot_radius;
  const SimTK::Body::Rigid body(SimTK::MassProperties(
      config.mass, SimTK::Vec3(0.0), SimTK::Inertia(config.mass * SimTK::UnitInertia::sphere(r))));
  SimTK::MobilizedBody ball;
  if (config.can_rotate)
    ball =
        SimTK::MobilizedBody::Free(matter.Ground(), SimTK::Transform(), body, SimTK::Transform());
  else
    ball = SimTK::MobilizedBody::Translation(matter.Ground(), SimTK::Transform(), body,
                                             SimTK::Transform());
  const FootContactElement contact =
      add_foot_contact(forces, matter, std::move(terrain), params,
                       {FootStation{ball.getMobilizedBodyIndex(), SimTK::Vec3(0.0)}});

  system.realizeTopology();
  SimTK::State state = system.getDefaultState();
  ball.setQToFitTranslation(state, to_simtk(config.p_WS0));
  ball.setUToFitLinearVelocity(state, to_simtk(config.v_WS0));
  if (config.can_rotate) ball.setUToFitAngularVelocity(state, to_simtk(config.w_WB0));

  SimTK::RungeKuttaMersonIntegrator integrator(system);
  integrator.setAccuracy(config.accuracy);
  SimTK::TimeStepper stepper(system, integrator);
  stepper.initialize(state);

  const auto num_intervals =
      static_cast<long>(std::floor(config.duration / config.sample_interval + 1e-9));
  std::vector<BallSample> samples;
  samples.reserve(static_cast<std::size_t>(num_intervals) + 1);
  SimTK::Vector_<SimTK::SpatialVec> body_forces;
  SimTK::Vector_<SimTK::Vec3> particle_forces;
  SimTK::Vector mobility_forces;
  for (long k = 0; k <= num_intervals; ++k) {
    if (k > 0) stepper.stepTo(static_cast<double>(k) * config.sample_interval);
    const SimTK::State& s = integrator.getState();
    system.realize(s, SimTK::Stage::Dynamics);
    BallSample sample;
    sample.t = s.getTime();
    sample.p_WS = to_eigen(ball.getBodyOriginLocation(s));
    sample.v_WS = to_eigen(ball.getBodyOriginVelocity(s));
    sample.w_WB = to_eigen(ball.getBodyAngularVelocity(s));
    sample.energy = system.calcEnergy(s);
    sample.contact = contact.evaluate(s).front();
    body_forces.resize(matter.getNumBodies());
    body_forces.setToZero();
    particle_forces.resize(0);
    mobility_forces.resize(s.getNU());
    mobility_forces.setToZero();
    contact.model().calcForce(s, body_forces, particle_forces, mobility_forces);
    // The body origin is the sphere centre, so this moment is about the centre.
    const SimTK::SpatialVec& F = body_forces[ball.getMobilizedBodyIndex()];
    sample.applied_moment_W = to_eigen(F[0]);
    sample.applied_force_W = to_eigen(F[1]);
    samples.push_back(sample);
  }
  return samples;
}

}  // namespace footfall::model

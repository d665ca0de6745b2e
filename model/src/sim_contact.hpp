// The Simbody force element applying the foot contact law of footfall/model/contact.hpp
// (private to model/src: compiled as C++17 with the other sim_*.cpp, see plant.hpp).
//
// For each foot sphere it adds f_W (contact.hpp) at the contact point p_WC to the foot's body,
// i.e. the force plus its moment about the body origin, so friction also twists the foot
// body. A pure function of (q, u): it reads Position and Velocity results only, keeps no
// cache and allocates no state variables, so CVODE (or any integrator) may evaluate it at any
// state in any order. Potential energy: sum of 0.5 k d^2.
#pragma once

#include <SimTKsimbody.h>
#include <array>
#include <cstddef>
#include <memory>
#include <vector>

#include "footfall/model/contact.hpp"
#include "footfall/model/legs.hpp"
#include "footfall/model/terrain.hpp"

namespace footfall::model {

// A foot sphere: the body carrying it, the sphere centre in that body's frame B, its radius.
struct FootStation {
  SimTK::MobilizedBodyIndex body;
  SimTK::Vec3 p_BS{0.0};  // [m]
  double radius = 0.02;   // [m]; replaces the shared ContactParams::foot_radius for this foot
};

class FootContactForce final : public SimTK::Force::Custom::Implementation {
 public:
  // Every foot body must already exist in matter. `params` are every foot's, but for the
  // radius: each foot's own (FootStation::radius). Throws std::invalid_argument on a null
  // terrain, bad params (ContactParams::validate, with each foot's radius) or an unknown body
  // index.
  FootContactForce(const SimTK::SimbodyMatterSubsystem& matter,
                   std::shared_ptr<const Terrain> terrain, const ContactParams& params,
                   std::vector<FootStation> feet);

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                 SimTK::Vector_<SimTK::Vec3>& particleForces,
                 SimTK::Vector& mobilityForces) const override;
  // Sum over the feet of 0.5 k d^2 (Position stage suffices).
  SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override;
  bool dependsOnlyOnPositions() const override { return false; }

  // Ground truth per foot, in the order given at construction (the "force plate"). The state
  // must be realized to at least Stage::Velocity (std::logic_error otherwise); n must equal
  // num_feet() (std::invalid_argument otherwise).
  void evaluate(const SimTK::State& state, FootContact* out, std::size_t n) const;
  std::vector<FootContact> evaluate(const SimTK::State& state) const;

  // The contact forces' derivatives in generalized coordinates, added for the integrator's
  // Newton matrix (foot_contact_derivatives per foot, mapped by the sphere centre's station
  // Jacobian J_S, 3 x nu):  D_x += J_S^T K_p J_S (per displacement dx with dq = N dx),
  // D_u += J_S^T K_v J_S. Only the first nu mobilities (the robot's; rotors are leaves that
  // move no foot). State realized to Velocity. `js` is scratch.
  void add_generalized_derivatives(const SimTK::State& state, int nu, Eigen::MatrixXd& D_x,
                                   Eigen::MatrixXd& D_u, SimTK::Matrix& js) const;

  std::size_t num_feet() const { return feet_.size(); }
  const std::vector<FootStation>& feet() const { return feet_; }
  const ContactParams& params() const { return params_; }  // shared (the radius is per foot)
  const Terrain& terrain() const { return *terrain_; }

 private:
  FootContact evaluate_foot(const SimTK::State& state, std::size_t i) const;

  std::shared_ptr<const Terrain> terrain_;
  ContactParams params_;
  std::vector<FootStation> feet_;
  std::vector<ContactParams> foot_params_;    // params_ with feet_[i].radius
  std::vector<SimTK::MobilizedBody> bodies_;  // handles of feet_[i].body
};

// Handle to an installed FootContactForce (no data members, as Simbody requires of handles).
// Copies refer to the same element; valid while its MultibodySystem lives.
class FootContactElement : public SimTK::Force::Custom {
 public:
  FootContactElement() = default;
  // Same as SimTK::Force::Custom(forces, new FootContactForce(matter, terrain, params, feet)).
  FootContactElement(SimTK::GeneralForceSubsystem& forces,
                     const SimTK::SimbodyMatterSubsystem& matter,
                     std::shared_ptr<const Terrain> terrain, const ContactParams& params,
                     std::vector<FootStation> feet);

  // The implementation (std::logic_error on an empty handle).
  const FootContactForce& model() const;
  std::vector<FootContact> evaluate(const SimTK::State& state) const {
    return model().evaluate(state);
  }
  // For the quadruped: exactly kNumLegs feet in leg order (std::invalid_argument otherwise).
  std::array<FootContact, kNumLegs> evaluate_legs(const SimTK::State& state) const;
};

// Adds the element to `forces` (of the same MultibodySystem as `matter`).
FootContactElement add_foot_contact(SimTK::GeneralForceSubsystem& forces,
                                    const SimTK::SimbodyMatterSubsystem& matter,
                                    std::shared_ptr<const Terrain> terrain,
                                    const ContactParams& params, std::vector<FootStation> feet);

}  // namespace footfall::model

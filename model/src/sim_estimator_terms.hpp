// The estimator's dynamics terms (estimator::DynamicsTerms) computed with Simbody on the
// estimator's model (which may differ from the plant's) at a sampled state.
//
//   p    = M(q) u                 multiplyByM, O(n)
//   g    = -J^T F_gravity         generalized gravity on the left-hand side
//   CTu  = C^T u = Mdot u - C u   Mdot u by a forward difference of M(q) u along qdot,
//                                 C u from the inverse-dynamics residual with udot = 0
//   J_leg: the foot Jacobian's 3 x 3 leg block, from the pin axes and positions in World
//          (column j = a_Wj x (p_WF - p_Wj)), not from a full 3 x 18 station Jacobian
// The evaluator owns scratch states: one per thread/run, reused every tick.
#pragma once

#include <Eigen/Core>
#include <SimTKsimbody.h>

#include "footfall/estimator/dynamics_terms.hpp"
#include "sim_multibody.hpp"

namespace footfall::model {

class EstimatorTerms {
 public:
  explicit EstimatorTerms(const Multibody& model);

  // q (nq) and u (nu) in the model's layout; tau (12 joint torques) for S^T tau.
  // Fills `out` (sized on first use, no allocation afterwards).
  void compute(const Eigen::VectorXd& q, const Eigen::VectorXd& u, const Eigen::VectorXd& tau,
               estimator::DynamicsTerms& out);
  // Same, from a Simbody state of the same model (its q, u; torques from the argument).
  void compute(const SimTK::State& state, const Eigen::VectorXd& tau,
               estimator::DynamicsTerms& out);

  // Step used for the Mdot u forward difference [s].
  static constexpr double kMdotStep = 1e-7;

 private:
  void evaluate(estimator::DynamicsTerms& out, const Eigen::VectorXd& tau);
  const Multibody& model_;
  SimTK::State s_, s_plus_;
  SimTK::Vector Mu_, Mu_plus_, cu_, g_, udot_zero_;
  SimTK::Vector_<SimTK::SpatialVec> no_body_forces_;
  SimTK::Vector no_mobility_forces_;
  SimTK::Vector_<SimTK::Vec3> no_particle_forces_;
};

}  // namespace footfall::model

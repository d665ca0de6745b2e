#include "sim_estimator_terms.hpp"

#include <stdexcept>
#include <string>

namespace footfall::model {

EstimatorTerms::EstimatorTerms(const Multibody& model)
    : model_(model), s_(model.default_state()), s_plus_(model.default_state()) {
  if (!model.description().legs)
    throw std::invalid_argument("estimator terms: the model must be a quadruped");
  const int nu = model.nu();
  const int nb = model.matter().getNumBodies();
  Mu_.resize(nu);
  Mu_plus_.resize(nu);
  cu_.resize(nu);
  g_.resize(nu);
  udot_zero_ = SimTK::Vector(nu, 0.0);
  no_mobility_forces_ = SimTK::Vector(nu, 0.0);
  no_body_forces_ = SimTK::Vector_<SimTK::SpatialVec>(nb, SimTK::SpatialVec(SimTK::Vec3(0)));
}

void EstimatorTerms::compute(const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                             const Eigen::VectorXd& tau, estimator::DynamicsTerms& out) {
  if (q.size() != model_.nq() || u.size() != model_.nu())
    throw std::invalid_argument("estimator terms: q/u sizes " + std::to_string(q.size()) + "/" +
                                std::to_string(u.size()) + ", expected " +
                                std::to_string(model_.nq()) + "/" + std::to_string(model_.nu()));
  SimTK::Vector& sq = s_.updQ();
  for (int i = 0; i < q.size(); ++i) sq[i] = q[i];
  SimTK::Vector& su = s_.updU();
  for (int i = 0; i < u.size(); ++i) su[i] = u[i];
  evaluate(out, tau);
}

void EstimatorTerms::compute(const SimTK::State& state, const Eigen::VectorXd& tau,
                             estimator::DynamicsTerms& out) {
  s_.updQ() = state.getQ();
  s_.updU() = state.getU();
  evaluate(out, tau);
}

void EstimatorTerms::evaluate(estimator::DynamicsTerms& out, const Eigen::VectorXd& tau) {
  const auto& system = model_.system();
  const auto& matter = model_.matter();
  const int nq = model_.nq(), nu = model_.nu();
  if (tau.size() != model_.num_joints())
    throw std::invalid_argument("estimator terms: expected " +
                                std::to_string(model_.num_joints()) + " torques");
  out.p.resize(nu);
  out.CTu.resize(nu);
  out.g.resize(nu);
  out.Stau.resize(nu);

  system.realize(s_, SimTK::Stage::Velocity);
  const SimTK::Vector& u = s_.getU();
  matter.multiplyByM(s_, u, Mu_);

  // C u: inverse dynamics with udot = 0 and no applied forces.
  matter.calcResidualForceIgnoringConstraints(s_, no_mobility_forces_, no_body_forces_,
                                              udot_zero_, cu_);
  // g on the left-hand side: minus the generalized gravity force.
  matter.multiplyBySystemJacobianTranspose(s_, model_.gravity().getBodyForces(s_), g_);

  // Mdot u ~ (M(q + h qdot) - M(q)) u / h. The quaternion leaves the unit sphere by O(h^2);
  // Simbody normalizes it when forming the rotation.
  const SimTK::Vector& qdot = s_.getQDot();
  SimTK::Vector& qp = s_plus_.updQ();
  const SimTK::Vector& q = s_.getQ();
  for (int i = 0; i < nq; ++i) qp[i] = q[i] + kMdotStep * qdot[i];
  system.realize(s_plus_, SimTK::Stage::Position);
  matter.multiplyByM(s_plus_, u, Mu_plus_);

  for (int i = 0; i < nu; ++i) {
    out.p[i] = Mu_[i];
    out.CTu[i] = (Mu_plus_[i] - Mu_[i]) / kMdotStep - cu_[i];
    out.g[i] = -g_[i];
    out.Stau[i] = 0;
  }
  for (int k = 0; k < model_.num_joints(); ++k) out.Stau[model_.joint_u_index(k)] = tau[k];

  // Leg Jacobian blocks and foot positions from the pin axes (the Pin's z) in World.
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const SimTK::MobilizedBody& knee = model_.foot_body(leg);
    const SimTK::Vec3 p_WF = knee.findStationLocationInGround(s_, model_.foot_station(leg));
    out.p_WF[leg] = Eigen::Vector3d(p_WF[0], p_WF[1], p_WF[2]);
    const auto& bodies = (*model_.description().legs)[leg].body;
    for (int r = 0; r < kJointsPerLeg; ++r) {
      const SimTK::MobilizedBody& mb = model_.mobod(bodies[r]);
      const SimTK::Transform X_GM = mb.getBodyTransform(s_) * mb.getOutboardFrame(s_);
      const SimTK::Vec3 a_W = X_GM.z();
      const SimTK::Vec3 col = SimTK::cross(a_W, p_WF - X_GM.p());
      out.J_leg[leg].col(r) = Eigen::Vector3d(col[0], col[1], col[2]);
    }
  }
}

}  // namespace footfall::model

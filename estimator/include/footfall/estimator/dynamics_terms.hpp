// The estimator's view of the robot's dynamics at one sample: plain Eigen values, no Simbody.
// model/ fills this from the (possibly mismatched) estimator model at the sampled state.
#pragma once

#include <Eigen/Core>
#include <array>

namespace footfall::estimator {

inline constexpr int kNumLegs = 4;

// Equations of motion in the paper's convention (Section III-A):
//   M(q) udot + C(q,u) u + g(q) = S^T tau + sum_i J_i^T f_i
// with u the generalized velocities (nu x 1). For the quadruped nu = 18:
//   u = [w_WB (3, trunk angular velocity in World), v_WB (3, trunk origin velocity in World),
//        12 joint rates, leg-major FR, FL, RR, RL, each abad, hip, knee].
struct DynamicsTerms {
  Eigen::VectorXd p;        // generalized momentum M(q) u                      (nu)
  Eigen::VectorXd CTu;      // C(q,u)^T u = (Mdot - C) u for a proper factorization (nu)
  Eigen::VectorXd g;        // generalized gravity force (on the left-hand side) (nu)
  Eigen::VectorXd Stau;     // S^T tau: commanded/measured joint torques mapped to nu (nu)
                            // Timing: the torque that ACTED OVER (t_{k-1}, t_k], paired with
                            // the momentum p sampled at t_k (see observer.hpp).
  // Per leg: the 3 x 3 block of the foot point's World-frame translational Jacobian
  // d(p_WF)/d(u_leg) over that leg's three joint rates (columns abad, hip, knee).
  std::array<Eigen::Matrix3d, kNumLegs> J_leg;
  // Per leg: foot point position in World [m] (the height model uses p_WF.z()).
  std::array<Eigen::Vector3d, kNumLegs> p_WF;
  // Joint rates at the sample (nu - 6) [rad/s]: only read by the optional friction
  // compensation (friction_compensation.hpp); may stay empty when that is off.
  Eigen::VectorXd qd;
};

// Index of leg i's first joint rate in u (its three rates are contiguous).
inline constexpr int leg_dof_start(int leg) { return 6 + 3 * leg; }

}  // namespace footfall::estimator

// Helpers shared by the estimator tests and the benchmark (test code only).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <vector>

#include "footfall/estimator/dynamics_terms.hpp"

namespace footfall::estimator::testing {

// Cheetah 3 leg lengths (MIT's public Cheetah-Software): hip-knee 0.342 m, knee-foot 0.345 m,
// ab/ad-hip side offset 0.045 m.
inline constexpr double kThigh_m = 0.342;
inline constexpr double kShank_m = 0.345;
inline constexpr double kHipOffset_m = 0.045;

// World-frame foot Jacobian d(p_WF)/d(q_abad, q_hip, q_knee) of a leg with ab/ad about x and
// hip, knee about y (trunk level and aligned with World), side = +1 left, -1 right.
// Foot in the ab/ad frame: Rx(q0) [x, side d, z], x = -l1 s1 - l2 s12, z = -l1 c1 - l2 c12.
inline Eigen::Matrix3d leg_jacobian(double q0, double q1, double q2, double side) {
  const double s0 = std::sin(q0), c0 = std::cos(q0);
  const double s1 = std::sin(q1), c1 = std::cos(q1);
  const double s12 = std::sin(q1 + q2), c12 = std::cos(q1 + q2);
  const double x = -kThigh_m * s1 - kShank_m * s12;
  const double y = side * kHipOffset_m;
  const double z = -kThigh_m * c1 - kShank_m * c12;
  Eigen::Matrix3d J;
  J.col(0) << 0.0, -s0 * y - c0 * z, c0 * y - s0 * z;
  J.col(1) << z, s0 * x, -c0 * x;
  J.col(2) << -kShank_m * c12, -s0 * kShank_m * s12, c0 * kShank_m * s12;
  return J;
}

// A constant-inertia stand-in for the quadruped (nu = 18): p = M u with M diagonal, C = 0,
// constant g, the legs' Jacobians fixed at a crouched posture. Each step integrates
//   p_k = p_{k-1} + dt (S^T tau_k - g + sum_i J_i^T f_i)
// exactly (torques and forces held over the interval), so the observers' inputs are
// consistent and the true foot forces are known.
class FakeQuadruped {
 public:
  explicit FakeQuadruped(double dt = 1e-3) : dt_(dt) {
    dyn_.p = Eigen::VectorXd::Zero(18);
    dyn_.CTu = Eigen::VectorXd::Zero(18);
    dyn_.g = Eigen::VectorXd::Zero(18);
    dyn_.Stau = Eigen::VectorXd::Zero(18);
    dyn_.g[5] = 45.0 * 9.81;  // trunk vertical
    for (int i = 0; i < kNumLegs; ++i) {
      const double side = (i % 2 == 1) ? 1.0 : -1.0;  // FR, FL, RR, RL
      dyn_.J_leg[i] = leg_jacobian(0.05 * side, -0.8, 1.6, side);
      dyn_.p_WF[i] = Eigen::Vector3d(i < 2 ? 0.3 : -0.3, side * 0.17, 0.0);
    }
  }

  // Advance one interval with joint torques Stau (nu) and foot forces f_W, return the sample.
  const DynamicsTerms& step(const Eigen::VectorXd& Stau,
                            const std::array<Eigen::Vector3d, kNumLegs>& f_W) {
    dyn_.Stau = Stau;
    Eigen::VectorXd tau_ext = Eigen::VectorXd::Zero(18);
    for (int i = 0; i < kNumLegs; ++i) {
      tau_ext.segment<3>(leg_dof_start(i)) = dyn_.J_leg[i].transpose() * f_W[i];
      tau_ext.segment<3>(3) += f_W[i];
    }
    dyn_.p += dt_ * (dyn_.Stau + dyn_.CTu - dyn_.g + tau_ext);
    return dyn_;
  }

  DynamicsTerms& terms() { return dyn_; }

 private:
  double dt_;
  DynamicsTerms dyn_;
};

// One tick of a scripted estimator input.
struct Tick {
  DynamicsTerms dyn;
  std::array<bool, kNumLegs> s_phi{};
  std::array<double, kNumLegs> phi{};
};

// A scripted stream on FakeQuadruped: per tick k and leg i, the scheduled contact
// stance(i, k), the subphase phi(i, k) and the ground force on the foot force(i, k) (World);
// the joint torques wiggle (2 sin(0.01 k + j) N m).
template <class Stance, class Phase, class Force>
std::vector<Tick> scripted_stream(int ticks, double dt, Stance stance, Phase phase, Force force) {
  FakeQuadruped robot(dt);
  std::vector<Tick> out;
  for (int k = 0; k < ticks; ++k) {
    Tick t;
    std::array<Eigen::Vector3d, kNumLegs> f_W;
    for (int i = 0; i < kNumLegs; ++i) {
      t.s_phi[i] = stance(i, k);
      t.phi[i] = phase(i, k);
      f_W[i] = force(i, k);
    }
    Eigen::VectorXd Stau(18);
    for (int j = 0; j < 18; ++j) Stau[j] = 2.0 * std::sin(0.01 * k + j);
    t.dyn = k == 0 ? robot.terms() : robot.step(Stau, f_W);
    out.push_back(t);
  }
  return out;
}

}  // namespace footfall::estimator::testing

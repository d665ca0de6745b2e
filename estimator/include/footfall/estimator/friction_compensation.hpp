// Nominal joint-friction compensation of the observers' torque input (off by default).
//
// The plant's joints lose (ModelOptions::joint_friction, URDF <dynamics>; MIT's simulator
// numbers 0.1 N m s/rad and 1 N m)
//   tau_f(qd) = b qd + f_c tanh(qd / v)                                       [N m]
// per joint, which a momentum observer fed with the commanded torque reads as a disturbance
// -tau_f on every moving joint (it leaks into the swing-leg foot force). With compensation on,
// the observers get S^T (tau - s tau_f(qd)) instead of S^T tau, s the mismatch factor (1 =
// the nominal friction, 0 = none; other values model a wrong friction model).
//
// Timing: qd is the joint rate sampled at t_k, the end of the interval over which tau acted
// (DynamicsTerms::Stau); the friction's variation within the 1 ms interval (O(dt qdd b) plus
// the dry term's switching near qd = 0) is not modelled.
#pragma once

#include <Eigen/Core>

namespace footfall::estimator {

struct FrictionCompensationParams {
  bool enabled = false;
  double damping = 0.1;     // b [N m s/rad], >= 0
  double dry = 1.0;         // f_c [N m], >= 0
  double velocity = 0.05;   // v [rad/s], > 0: tanh smoothing (the plant's friction_velocity)
  double scale = 1.0;       // s [-], in [0, 10]: mismatch factor on both terms
};

// Throws std::invalid_argument naming the parameter (friction_compensation.<name>).
void validate(const FrictionCompensationParams& params);

// s tau_f(qd) of one joint [N m].
double nominal_friction(const FrictionCompensationParams& params, double qd);

// Stau_out = Stau - [0 (6); s tau_f(qd_joints)] when enabled, Stau otherwise. qd_joints has
// Stau.size() - 6 entries (the joint rates). Sizes are the caller's: std::invalid_argument.
void compensate_friction(const FrictionCompensationParams& params, const Eigen::VectorXd& Stau,
                         const Eigen::VectorXd& qd_joints, Eigen::VectorXd& Stau_out);

}  // namespace footfall::estimator

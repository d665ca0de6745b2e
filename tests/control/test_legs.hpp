// A simple analytic Cheetah-3-like leg and a standing ControllerInput built from it, for the
// controller unit tests and the benchmark (no plant needed).
#pragma once

#include <Eigen/Geometry>

#include "footfall/control/locomotion.hpp"

namespace footfall::control::testing {

inline double leg_side(int leg) { return (leg % 2 == 0) ? -1.0 : 1.0; }  // FR, RR right
inline Eigen::Vector3d abad_in_trunk(int leg) {
  return Eigen::Vector3d(leg < 2 ? 0.3 : -0.3, leg_side(leg) * 0.128, 0.0);
}

// Foot relative to the ab/ad joint, trunk level:
// p = Rx(q0) [ (0, s 0.045, 0) + Ry(q1) ((0, 0, -l1) + Ry(q2) (0, 0, -l2)) ].
inline Eigen::Vector3d leg_fk(const Eigen::Vector3d& q, double side) {
  const Eigen::Matrix3d Rx = Eigen::AngleAxisd(q[0], Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Matrix3d Ry1 = Eigen::AngleAxisd(q[1], Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Matrix3d Ry2 = Eigen::AngleAxisd(q[2], Eigen::Vector3d::UnitY()).toRotationMatrix();
  return Rx * (Eigen::Vector3d(0, side * 0.045, 0) +
               Ry1 * (Eigen::Vector3d(0, 0, -0.342) + Ry2 * Eigen::Vector3d(0, 0, -0.345)));
}

inline Eigen::Matrix3d leg_jacobian(const Eigen::Vector3d& q, double side) {
  const Eigen::Matrix3d Rx = Eigen::AngleAxisd(q[0], Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Matrix3d Ry1 = Eigen::AngleAxisd(q[1], Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Vector3d p = leg_fk(q, side);
  const Eigen::Vector3d hip = Rx * Eigen::Vector3d(0, side * 0.045, 0);
  const Eigen::Vector3d knee = hip + Rx * Ry1 * Eigen::Vector3d(0, 0, -0.342);
  const Eigen::Vector3d ax = Eigen::Vector3d::UnitX(), ay = Rx * Eigen::Vector3d::UnitY();
  Eigen::Matrix3d J;
  J.col(0) = ax.cross(p);
  J.col(1) = ay.cross(p - hip);
  J.col(2) = ay.cross(p - knee);
  return J;
}

// Level trunk at rest, nominal joints (0, -0.8, 1.6), feet on z = 0.02 (sphere centres).
inline ControllerInput standing_input(double t = 0.0) {
  ControllerInput in;
  in.t_s = t;
  const Eigen::Vector3d q(0.0, -0.8, 1.6);
  const double drop = -leg_fk(q, 1.0).z();
  in.trunk.p_WB = Eigen::Vector3d(0, 0, 0.02 + drop);
  in.command.body_height = drop;  // the pose's own height: no height error
  for (int i = 0; i < kNumLegs; ++i) {
    in.q.segment<3>(3 * i) = q;
    in.p_WF[i] = in.trunk.p_WB + abad_in_trunk(i) + leg_fk(q, leg_side(i));
    in.J_leg[i] = leg_jacobian(q, leg_side(i));
  }
  return in;
}

}  // namespace footfall::control::testing

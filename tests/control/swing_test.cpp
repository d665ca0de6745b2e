#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "footfall/control/locomotion.hpp"
#include "footfall/control/swing.hpp"

namespace footfall::control {
namespace {

TEST(Swing, SmoothstepEnds) {
  const Smoothstep a = quintic_smoothstep(0), b = quintic_smoothstep(1), m = quintic_smoothstep(0.5);
  EXPECT_EQ(a.b, 0);
  EXPECT_EQ(a.db, 0);
  EXPECT_EQ(a.ddb, 0);
  EXPECT_DOUBLE_EQ(b.b, 1);
  EXPECT_DOUBLE_EQ(b.db, 0);
  EXPECT_DOUBLE_EQ(b.ddb, 0);
  EXPECT_DOUBLE_EQ(m.b, 0.5);
  EXPECT_DOUBLE_EQ(m.db, 1.875);
}

TEST(Swing, TrajectoryEndpointsVelocitiesApex) {
  const Eigen::Vector3d p0(0.1, -0.2, 0.02), pf(0.25, -0.15, 0.05);
  const double T = 0.25, h = 0.08;
  const SwingPoint s0 = swing_trajectory(p0, pf, h, 0.0, T);
  const SwingPoint s1 = swing_trajectory(p0, pf, h, 1.0, T);
  const SwingPoint sm = swing_trajectory(p0, pf, h, 0.5, T);
  EXPECT_LT((s0.p - p0).norm(), 1e-15);
  EXPECT_LT((s1.p - pf).norm(), 1e-15);
  EXPECT_LT(s0.v.norm(), 1e-15);
  EXPECT_LT(s1.v.norm(), 1e-15);
  EXPECT_LT(s0.a.norm(), 1e-12);
  EXPECT_LT(s1.a.norm(), 1e-12);
  EXPECT_NEAR(sm.p.z(), 0.05 + h, 1e-15);  // apex above the higher end
  EXPECT_NEAR(sm.v.z(), 0.0, 1e-15);
  EXPECT_NEAR(sm.p.x(), 0.175, 1e-15);
  // Velocity and acceleration are the time derivatives (central differences, all s).
  const double ds = 1e-6;
  for (double s = 0.01; s < 1.0; s += 0.0137) {
    const SwingPoint a = swing_trajectory(p0, pf, h, s - ds, T);
    const SwingPoint b = swing_trajectory(p0, pf, h, s + ds, T);
    const SwingPoint c = swing_trajectory(p0, pf, h, s, T);
    EXPECT_LT(((b.p - a.p) / (2 * ds * T) - c.v).norm(), 1e-6) << s;
    EXPECT_LT(((b.v - a.v) / (2 * ds * T) - c.a).norm(), 1e-3) << s;
  }
  // Continuity of the acceleration at the apex (C2).
  const SwingPoint l = swing_trajectory(p0, pf, h, 0.5 - 1e-9, T);
  const SwingPoint r = swing_trajectory(p0, pf, h, 0.5 + 1e-9, T);
  EXPECT_NEAR(l.a.z(), r.a.z(), 1e-4);
}

TEST(Swing, LandingCutReachesTheGroundGuessAtTheEndMovingDown) {
  // Closed form (swing.hpp): sigma_1 solves b(sigma_1) = h / (h + d); z(1) = pf_z exactly;
  // v_z(1) = -(h + d) b'(sigma_1) sigma_1 / ((1 - fall_start) T).
  const Eigen::Vector3d p0(0.0, 0.0, 0.02), pf(0.1, 0.0, 0.02);
  const double T = 0.4, apex = 0.08, d = 0.01;
  SwingShape shape;
  shape.land_depth = d;
  const double h = apex;  // apex_z - pf_z
  const double c = landing_cut(h, d);
  EXPECT_NEAR(quintic_smoothstep(c).b, h / (h + d), 1e-11);
  const SwingPoint end = swing_trajectory(p0, pf, apex, 1.0, T, shape);
  EXPECT_EQ(end.p.z(), pf.z());
  EXPECT_LT((end.p.head<2>() - pf.head<2>()).norm(), 1e-15);
  const double v_td = -(h + d) * quintic_smoothstep(c).db * c / (0.5 * T);
  EXPECT_NEAR(end.v.z(), v_td, 1e-12);
  EXPECT_NEAR(end.v.z(), -0.366, 0.001);  // the value quoted in locomotion.hpp
  // Above the ground guess for the whole swing before the end (it lands at s = 1, not before).
  for (double s = 0.001; s < 1.0; s += 0.001)
    EXPECT_GT(swing_trajectory(p0, pf, apex, s, T, shape).p.z(), pf.z()) << s;
  // Velocity and acceleration are the time derivatives on the cut fall too.
  const double ds = 1e-6;
  for (double s = 0.51; s < 1.0; s += 0.0137) {
    const SwingPoint a = swing_trajectory(p0, pf, apex, s - ds, T, shape);
    const SwingPoint b = swing_trajectory(p0, pf, apex, s + ds, T, shape);
    const SwingPoint m = swing_trajectory(p0, pf, apex, s, T, shape);
    EXPECT_LT(((b.p - a.p) / (2 * ds * T) - m.v).norm(), 1e-6) << s;
    EXPECT_LT(((b.v - a.v) / (2 * ds * T) - m.a).norm(), 1e-3) << s;
  }
  // d = 0 is the plain curve; no fall height: no cut needed.
  EXPECT_EQ(landing_cut(h, 0.0), 1.0);
  EXPECT_EQ(landing_cut(0.0, d), 0.0);
  const SwingPoint plain = swing_trajectory(p0, pf, apex, 0.8, T);
  const SwingPoint zero = swing_trajectory(p0, pf, apex, 0.8, T, SwingShape{});
  EXPECT_EQ(plain.p, zero.p);
}

TEST(Swing, RaibertFoothold) {
  FootholdParams fp;
  fp.k_v = 0.1;
  fp.max_reach = 0.5;
  const Eigen::Vector3d hip(1.0, 2.0, 0.5), v(0.4, 0.0, 0.1), vcmd(0.5, 0.0, 0.0);
  const Eigen::Vector3d pf = raibert_foothold(hip, v, vcmd, 0.1, 0.25, 0.02, fp);
  // hip + v t_left + v T/2 + k (v - vcmd)
  EXPECT_NEAR(pf.x(), 1.0 + 0.04 + 0.05 + 0.1 * (-0.1), 1e-15);
  EXPECT_NEAR(pf.y(), 2.0, 1e-15);
  EXPECT_EQ(pf.z(), 0.02);
  fp.max_reach = 0.01;  // the offset is clipped
  const Eigen::Vector3d pc = raibert_foothold(hip, v, vcmd, 0.1, 0.25, 0.02, fp);
  EXPECT_NEAR(pc.x(), 1.0 + 0.04 + 0.01, 1e-15);
}

// A simple analytic leg (Cheetah-3-like geometry, body-fixed hip at the origin, trunk level):
// p = Rx(q0) [ (0, s 0.045, 0) + Ry(q1) ((0, 0, -l1) + Ry(q2) (0, 0, -l2)) ].
Eigen::Vector3d leg_fk(const Eigen::Vector3d& q, double side) {
  const double l1 = 0.342, l2 = 0.345;
  const Eigen::Matrix3d Rx = Eigen::AngleAxisd(q[0], Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Matrix3d Ry1 = Eigen::AngleAxisd(q[1], Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Matrix3d Ry2 = Eigen::AngleAxisd(q[2], Eigen::Vector3d::UnitY()).toRotationMatrix();
  return Rx * (Eigen::Vector3d(0, side * 0.045, 0) +
               Ry1 * (Eigen::Vector3d(0, 0, -l1) + Ry2 * Eigen::Vector3d(0, 0, -l2)));
}

// Analytic Jacobian: columns are axis x (p - joint position) for the revolute joints.
Eigen::Matrix3d leg_jacobian(const Eigen::Vector3d& q, double side) {
  const double l1 = 0.342;
  const Eigen::Matrix3d Rx = Eigen::AngleAxisd(q[0], Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Matrix3d Ry1 = Eigen::AngleAxisd(q[1], Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Vector3d p = leg_fk(q, side);
  const Eigen::Vector3d hip = Rx * Eigen::Vector3d(0, side * 0.045, 0);
  const Eigen::Vector3d knee = Rx * (Eigen::Vector3d(0, side * 0.045, 0) + Ry1 * Eigen::Vector3d(0, 0, -l1));
  const Eigen::Vector3d ax = Eigen::Vector3d::UnitX(), ay = Rx * Eigen::Vector3d::UnitY();
  Eigen::Matrix3d J;
  J.col(0) = ax.cross(p);
  J.col(1) = ay.cross(p - hip);
  J.col(2) = ay.cross(p - knee);
  return J;
}

TEST(Swing, AnalyticLegJacobianMatchesFiniteDifferences) {
  for (double side : {-1.0, 1.0}) {
    const Eigen::Vector3d q(0.1 * side, -0.8, 1.6);
    const Eigen::Matrix3d J = leg_jacobian(q, side);
    Eigen::Matrix3d Jfd;
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d dq = Eigen::Vector3d::Zero();
      dq[k] = 1e-6;
      Jfd.col(k) = (leg_fk(q + dq, side) - leg_fk(q - dq, side)) / 2e-6;
    }
    EXPECT_LT((J - Jfd).norm(), 1e-8);
  }
}

TEST(Swing, ForceToTorqueIsVirtualWork) {
  const Eigen::Vector3d q(0.05, -0.7, 1.5);
  const Eigen::Matrix3d J = leg_jacobian(q, 1.0);
  const Eigen::Vector3d f(10, -20, 35);
  const Eigen::Vector3d tau = foot_force_to_torque(J, f);
  // tau . dq = f . dp for any small dq.
  for (const Eigen::Vector3d& dq : {Eigen::Vector3d(1e-6, 0, 0), Eigen::Vector3d(0, 1e-6, 0),
                                   Eigen::Vector3d(0, 0, 1e-6), Eigen::Vector3d(1e-6, -2e-6, 3e-6)}) {
    const Eigen::Vector3d dp = leg_fk(q + dq, 1.0) - leg_fk(q - dq, 1.0);
    EXPECT_NEAR(tau.dot(2 * dq), f.dot(dp), 1e-10);
  }
}

TEST(Swing, ImpedanceForce) {
  ImpedanceGains g;
  g.kp = Eigen::Vector3d(100, 200, 300);
  g.kd = Eigen::Vector3d(1, 2, 3);
  const Eigen::Vector3d f = impedance_force(g, Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(0, 0, 1),
                                            Eigen::Vector3d(0.9, 1.0, 1.1), Eigen::Vector3d(1, 0, 0),
                                            Eigen::Vector3d(0, 0, 5));
  EXPECT_NEAR(f.x(), 100 * 0.1 - 1, 1e-12);
  EXPECT_NEAR(f.y(), 0, 1e-12);
  EXPECT_NEAR(f.z(), 300 * -0.1 + 3 + 5, 1e-12);
}

}  // namespace
}  // namespace footfall::control

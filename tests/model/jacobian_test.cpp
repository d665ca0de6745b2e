// The integrator's Jacobian function (model/src/sim_integrator.hpp, IntegratorConfig::
// analytic_jacobian) against central differences of the quantities it approximates:
//  - foot_contact_derivatives (contact.hpp) against differences of compute_foot_contact on
//    flat and sloped ground, sliding and nearly sticking (exact there up to O(h^2));
//  - the whole Newton-matrix J against differences of the plant's right-hand side (Simbody's
//    dynamics with rotors, actuators, joint friction and contact): the kinematic rows exactly,
//    (and with joints past their limits: the limit spring-damper's columns),
//    the velocity rows up to the rigid-body terms the function drops (Coriolis, dM/dq, gravity
//    slope), which are small beside the contact and friction slopes;
//  - a tight-tolerance drop-and-stand integrated with it and with CVODE's difference quotients
//    reaches the same state (the Jacobian changes Newton's convergence, not the solution).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "footfall/model/contact.hpp"
#include "footfall/model/plant.hpp"
#include "footfall/model/robot_description.hpp"
#include "footfall/model/terrain.hpp"

namespace fm = footfall::model;

namespace {

struct Derivs {
  Eigen::Matrix3d K_p, K_v;
};

Derivs central_differences(const fm::Terrain& ground, const Eigen::Vector3d& p,
                           const Eigen::Vector3d& v, const Eigen::Vector3d& w,
                           const fm::ContactParams& params) {
  const double hp = 1e-7, hv = 1e-7;  // [m], [m/s]: << penetration and slip velocity
  Derivs d;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(k);
    d.K_p.col(k) = (fm::compute_foot_contact(ground, p + hp * e, v, w, params).f_W -
                    fm::compute_foot_contact(ground, p - hp * e, v, w, params).f_W) /
                   (2 * hp);
    d.K_v.col(k) = (fm::compute_foot_contact(ground, p, v + hv * e, w, params).f_W -
                    fm::compute_foot_contact(ground, p, v - hv * e, w, params).f_W) /
                   (2 * hv);
  }
  return d;
}

void expect_contact_derivatives(const fm::Terrain& ground, const Eigen::Vector3d& p,
                                const Eigen::Vector3d& v) {
  fm::ContactParams params;
  const Eigen::Vector3d w = Eigen::Vector3d::Zero();
  Eigen::Matrix3d K_p, K_v;
  ASSERT_TRUE(fm::foot_contact_derivatives(ground, p, v, w, params, K_p, K_v));
  const Derivs fd = central_differences(ground, p, v, w, params);
  // Measured 5e-12 to 5e-10 relative (the differences' own truncation and round-off with
  // slopes of 1e5 N/m and 4e3 N s/m); the bound 1e-8 is about 20x the worst.
  std::printf("contact derivatives, relative to differences: K_p %.2g, K_v %.2g\n",
              (K_p - fd.K_p).norm() / fd.K_p.norm(), (K_v - fd.K_v).norm() / fd.K_v.norm());
  EXPECT_LT((K_p - fd.K_p).norm(), 1e-8 * fd.K_p.norm()) << "K_p\n" << K_p << "\nfd\n" << fd.K_p;
  EXPECT_LT((K_v - fd.K_v).norm(), 1e-8 * fd.K_v.norm()) << "K_v\n" << K_v << "\nfd\n" << fd.K_v;
}

}  // namespace

TEST(ContactDerivatives, MatchDifferencesOnFlatGround) {
  const fm::FlatTerrain ground({0.0});
  const double r = fm::ContactParams{}.foot_radius;
  expect_contact_derivatives(ground, {0.1, 0.2, r - 1e-3}, {0.3, -0.2, -0.1});     // sliding
  expect_contact_derivatives(ground, {0.1, 0.2, r - 2e-3}, {0.004, 0.002, 0.05});  // creeping
}

TEST(ContactDerivatives, MatchDifferencesOnASlope) {
  const fm::SlopeTerrain ground(fm::SlopeParams::incline_along_x(0.2));
  const double r = fm::ContactParams{}.foot_radius;
  const double h = ground.height(0.1, 0.2);
  expect_contact_derivatives(ground, {0.1, 0.2, h + r - 1.5e-3}, {0.2, 0.1, -0.2});
}

TEST(ContactDerivatives, ZeroInTheAir) {
  const fm::FlatTerrain ground({0.0});
  Eigen::Matrix3d K_p, K_v;
  EXPECT_FALSE(fm::foot_contact_derivatives(ground, {0, 0, 0.05}, {0, 0, -1}, Eigen::Vector3d::Zero(),
                                            fm::ContactParams{}, K_p, K_v));
  EXPECT_EQ(K_p.norm() + K_v.norm(), 0.0);
}

namespace {

struct Standing {
  std::shared_ptr<const fm::Terrain> terrain = std::make_shared<fm::FlatTerrain>(fm::FlatParams{0.0});
  fm::ContactParams contact;
  std::unique_ptr<fm::RobotModel> model;
  Eigen::VectorXd q0, u0;
  Standing() {
    fm::ModelOptions options;
    options.joint_friction = true;  // rotors exact and actuators on by default
    model = std::make_unique<fm::RobotModel>(fm::load_quadruped(fm::embedded_cheetah3_urdf()),
                                             options, terrain, contact);
    // 1.5 mm into the ground, trunk tilted and moving, legs swinging: every term active.
    q0 = model->standing_q(Eigen::Vector3d(0.0, -0.8, 1.6), *terrain, -1.5e-3);
    const Eigen::Quaterniond R(Eigen::AngleAxisd(0.05, Eigen::Vector3d(0.3, 1, 0.2).normalized()));
    q0.head<4>() << R.w(), R.x(), R.y(), R.z();
    Eigen::VectorXd qd(fm::kNumJoints);
    for (int k = 0; k < fm::kNumJoints; ++k) qd[k] = 0.4 * std::sin(1.7 * k + 0.3);
    u0 = model->make_u({0.2, -0.1, 0.15}, {0.1, 0.05, -0.08}, qd);
  }
};

}  // namespace

TEST(NewtonJacobian, MatchesDifferencesOfTheRightHandSide) {
  const Standing s;
  fm::Plant plant(*s.model, s.q0, s.u0);
  Eigen::VectorXd tau(fm::kNumJoints);
  for (int k = 0; k < fm::kNumJoints; ++k) tau[k] = 5.0 * std::cos(0.9 * k);
  plant.set_joint_torques(tau);
  const int nq = s.model->nq(), nu = s.model->nu(), n = nq + nu;
  Eigen::VectorXd y(n);
  y << s.q0, s.u0;
  const Eigen::MatrixXd J = plant.newton_jacobian(y);
  Eigen::MatrixXd fd(n, n);
  for (int k = 0; k < n; ++k) {
    const double h = 1e-7;
    Eigen::VectorXd yp = y, ym = y;
    yp[k] += h;
    ym[k] -= h;
    fd.col(k) = (plant.state_derivative(yp) - plant.state_derivative(ym)) / (2 * h);
  }
  // Kinematic rows: qdot = N(q) u is linear in u and (on the quaternion) in q, so the
  // differences are exact to round-off (measured 5.3e-11; bound about 20x).
  EXPECT_LT((J.topRows(nq) - fd.topRows(nq)).cwiseAbs().maxCoeff(), 1e-9);
  std::printf("kinematic rows: max |J - differences| %.2g\n",
              (J.topRows(nq) - fd.topRows(nq)).cwiseAbs().maxCoeff());
  // Velocity rows with respect to u: contact damping and friction slopes (up to 4e3 N s/m
  // through M^-1) dominate; the dropped Coriolis terms are O(|u| M). Measured 2.1e-2
  // relative in this moving state; the bound 5e-2 leaves room for the state's details but
  // fails if a term (a foot, the friction or actuator slope) is lost or mis-signed.
  const Eigen::MatrixXd Ju = J.bottomRightCorner(nu, nu), fu = fd.bottomRightCorner(nu, nu);
  EXPECT_LT((Ju - fu).norm(), 5e-2 * fu.norm()) << (Ju - fu).norm() / fu.norm();
  // Velocity rows with respect to q: the contact spring (1e5 N/m) dominates; dropped are the
  // gravity and dM/dq udot slopes, the legs in the air's inertial coupling, and the contact
  // damping and friction through d(J u)/dq (a yaw turns the feet's velocities: the largest
  // missing column). Measured 4.7e-2 relative; bound 1e-1. The quaternion's normal direction is not a motion (the
  // function's N+ ignores it), so only the tangent directions are compared: J_x = J_q N.
  Eigen::MatrixXd Nq = J.block(0, nq, nq, nu);  // d qdot / du = N
  const Eigen::MatrixXd Jx = J.bottomLeftCorner(nu, nq) * Nq, fx = fd.bottomLeftCorner(nu, nq) * Nq;
  EXPECT_LT((Jx - fx).norm(), 1e-1 * fx.norm()) << (Jx - fx).norm() / fx.norm();
  std::printf("relative errors: u-block %.3g, q-block (tangent) %.3g\n", (Ju - fu).norm() / fu.norm(),
              (Jx - fx).norm() / fx.norm());
}

// Joints past their limits (plant.hpp JointLimit): the Jacobian's columns of those joints
// against differences of the right-hand side. Checked against the limit's own contribution
// (the same differences with the limit force off), so a lost or mis-signed limit slope fails.
TEST(NewtonJacobian, IncludesJointLimitSlopes) {
  const Standing s;
  fm::ModelOptions options;
  options.joint_friction = true;
  fm::ModelOptions off = options;
  off.joint_limit_scale = 0;
  const fm::RobotModel no_limits(fm::load_quadruped(fm::embedded_cheetah3_urdf()), off,
                                 s.terrain, s.contact);
  // Cheetah 3's limits (model/urdf/cheetah3.urdf): knee [-0.1, 2.6], hip [-2.6, 2.6]. FR knee
  // inside the 5 mrad smoothing band, FL hip and RR knee beyond it, each moving.
  // Rates into the limit (a stop leaving faster than its spring pushes has no force).
  struct Past {
    int joint;
    double q, qd;  // [rad], [rad/s]
  };
  const Past past[] = {{2, 2.6 + 2e-3, 0.3}, {4, -2.6 - 2e-2, -0.3}, {8, -0.1 - 1e-2, -0.2}};
  Eigen::VectorXd q = s.q0, u = s.u0;
  const int nq = s.model->nq(), nu = s.model->nu(), n = nq + nu;
  for (const Past& p : past) {
    q[nq - fm::kNumJoints + p.joint] = p.q;
    u[6 + p.joint] = p.qd;
  }
  Eigen::VectorXd y(n);
  y << q, u;
  fm::Plant plant(*s.model, q, u), plain(no_limits, q, u);
  Eigen::VectorXd tau(fm::kNumJoints);
  for (int k = 0; k < fm::kNumJoints; ++k) tau[k] = 5.0 * std::cos(0.9 * k);
  plant.set_joint_torques(tau);
  plain.set_joint_torques(tau);
  const Eigen::MatrixXd J = plant.newton_jacobian(y);
  auto column = [&](const fm::Plant& p, int k) {
    const double h = 1e-7;  // << the 5 mrad band: no kink crossed
    Eigen::VectorXd yp = y, ym = y;
    yp[k] += h;
    ym[k] -= h;
    return Eigen::VectorXd((p.state_derivative(yp) - p.state_derivative(ym)) / (2 * h));
  };
  for (const Past& p : past) {
    const fm::JointLimit* l = s.model->joint_limit(p.joint);
    ASSERT_NE(l, nullptr);
    std::printf("joint %d limit: k %.4g N m/rad, d %.4g N m s/rad\n", p.joint, l->stiffness,
                l->damping);
    for (int k : {nq - fm::kNumJoints + p.joint, nq + 6 + p.joint}) {  // its q, then its u
      const Eigen::VectorXd fd = column(plant, k).tail(nu);
      const Eigen::VectorXd limit_part = fd - column(plain, k).tail(nu);
      const double err = (J.col(k).tail(nu) - fd).norm();
      std::printf("joint %d %s column: |J - differences| %.3g, limit's own part %.3g\n",
                  p.joint, k < nq ? "q" : "u", err, limit_part.norm());
      // Left out are the rigid-body and contact terms of the other columns' kind (see
      // above); the limit's slope (k = 9.4e3-2.4e4 N m/rad, d = 60-150 N m s/rad through M^-1)
      // dominates these columns. Measured error 0.01 % to 0.5 % of the limit's part; bound
      // 2 % (4x the worst).
      EXPECT_LT(err, 0.02 * limit_part.norm()) << "joint " << p.joint << " column " << k;
    }
  }
}

TEST(NewtonJacobian, SameTrajectoryAsDifferenceQuotients) {
  const Standing s;
  fm::IntegratorConfig tight;
  tight.rtol = 1e-9;
  tight.atol_q = 1e-10;
  tight.atol_u = 1e-9;
  fm::IntegratorConfig dq = tight;
  dq.analytic_jacobian = false;
  fm::Plant a(*s.model, s.q0, s.u0, tight), b(*s.model, s.q0, s.u0, dq);
  const Eigen::VectorXd q_ref = s.q0.tail(fm::kNumJoints);
  for (int i = 1; i <= 200; ++i) {  // 0.2 s of joint PD on the exact state
    for (fm::Plant* p : {&a, &b}) {
      const Eigen::VectorXd tau = 300.0 * (q_ref - p->q().tail(fm::kNumJoints)) -
                                  8.0 * p->u().tail(fm::kNumJoints);
      p->set_joint_torques(tau);
      p->advance_to(1e-3 * i);
    }
  }
  // Both converge to the same solution at rtol 1e-9 (measured 4.5e-9 on q, 3e-7 on u; bounds
  // about 20x and 30x).
  std::printf("analytic vs difference-quotient Jacobian: max |dq| %.2g, max |du| %.2g\n",
              (a.q() - b.q()).cwiseAbs().maxCoeff(), (a.u() - b.u()).cwiseAbs().maxCoeff());
  EXPECT_LT((a.q() - b.q()).cwiseAbs().maxCoeff(), 1e-7);
  EXPECT_LT((a.u() - b.u()).cwiseAbs().maxCoeff(), 1e-5);
  // And without the 37 difference-quotient evaluations per Jacobian (rhs_evals counts them).
  EXPECT_LT(a.stats().rhs_evals, b.stats().rhs_evals);
  std::printf("rhs evals: analytic %ld, difference quotients %ld; jacobians %ld / %ld\n",
              a.stats().rhs_evals, b.stats().rhs_evals, a.stats().jac_evals, b.stats().jac_evals);
}

TEST(PlantAccelerations, ReducedRouteEqualsSimbodysConstrainedSolution) {
  // Plant::udot() evaluates the integrator's right-hand side (with rotors the reduced
  // equations P^T M_ext P udot = P^T (f - C_ext u_ext)); udot_constrained() realizes Simbody's
  // own solution with the 12 gear multipliers. The same equations solved two ways: equal to
  // rounding (measured 5.9e-16 relative, |udot| 8.7e3 in this penetrating, moving state; the
  // bound 1e-12 leaves room for the two routes' different operation orders).
  const Standing s;
  fm::Plant plant(*s.model, s.q0, s.u0);
  Eigen::VectorXd tau(fm::kNumJoints);
  for (int k = 0; k < fm::kNumJoints; ++k) tau[k] = 5.0 * std::cos(0.9 * k);
  plant.set_joint_torques(tau);
  const Eigen::VectorXd a = plant.udot(), b = plant.udot_constrained();
  std::printf("udot routes: relative difference %.2g (|udot| %.3g)\n", (a - b).norm() / b.norm(),
              b.norm());
  EXPECT_LT((a - b).norm(), 1e-12 * b.norm()) << (a - b).norm() / b.norm();
}

TEST(PlantAccelerations, SampleStateRouteEqualsTheRightHandSideBitForBit) {
  // Plant::udot() realizes the sample state itself (its kinematics shared with contacts());
  // state_derivative() loads y into the integrator's scratch state and evaluates the
  // right-hand side there. The same function of the same (t, q, u, torques), so the bits must
  // agree: also after an advance and after new torques, which must invalidate the sample's
  // cached Dynamics stage (a stale cache would return the old torques' accelerations).
  const Standing s;
  fm::Plant plant(*s.model, s.q0, s.u0);
  Eigen::VectorXd tau(fm::kNumJoints);
  auto rhs_udot = [&] {
    Eigen::VectorXd y(plant.q().size() + plant.u().size());
    y << plant.q(), plant.u();
    return Eigen::VectorXd(plant.state_derivative(y).tail(plant.u().size()));
  };
  for (int step = 0; step < 3; ++step) {
    for (int k = 0; k < fm::kNumJoints; ++k) tau[k] = (5.0 + step) * std::cos(0.9 * k + step);
    plant.set_joint_torques(tau);
    (void)plant.contacts();  // realizes the sample state to Velocity first, as the loop does
    const Eigen::VectorXd a = plant.udot(), b = rhs_udot();
    ASSERT_EQ(a.size(), b.size());
    for (int i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << "step " << step << ", udot " << i;
    tau *= -2.0;  // new torques on the same sample: udot must change with them
    plant.set_joint_torques(tau);
    const Eigen::VectorXd c = plant.udot(), d = rhs_udot();
    for (int i = 0; i < c.size(); ++i) EXPECT_EQ(c[i], d[i]) << "step " << step << ", udot " << i;
    EXPECT_GT((c - a).norm(), 1.0) << "udot did not follow the new torques";
    plant.advance_to(plant.time() + 1e-3);
  }
}

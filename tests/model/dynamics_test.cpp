// Rigid-body dynamics of the Cheetah 3 model: M, the forward-dynamics residual with contact,
// the estimator's dynamics terms against independent routes, and d(Mu)/dt along a trajectory.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <random>

#include "footfall/model/plant.hpp"
#include "footfall/model/rigid_body_terms.hpp"
#include "footfall/model/robot_description.hpp"
#include "footfall/model/terrain.hpp"

namespace fm = footfall::model;
namespace fe = footfall::estimator;

namespace {

// A random but sane state: trunk tilted a little, joints near the nominal stance.
struct RandomState {
  Eigen::VectorXd q, u;
};

RandomState random_state(const fm::RobotModel& model, std::mt19937_64& rng, double height) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const Eigen::Quaterniond R =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.2 * U(rng), Eigen::Vector3d::UnitX()) *
                         Eigen::AngleAxisd(0.2 * U(rng), Eigen::Vector3d::UnitY()) *
                         Eigen::AngleAxisd(0.5 * U(rng), Eigen::Vector3d::UnitZ()));
  Eigen::VectorXd joints(12), rates(12);
  for (int leg = 0; leg < 4; ++leg) {
    joints.segment<3>(3 * leg) << 0.2 * U(rng), -0.8 + 0.4 * U(rng), 1.6 + 0.4 * U(rng);
  }
  for (int k = 0; k < 12; ++k) rates[k] = 5.0 * U(rng);
  const Eigen::Vector3d w(U(rng), U(rng), U(rng)), v(0.5 * U(rng), 0.5 * U(rng), 0.5 * U(rng));
  return {model.make_q(R, Eigen::Vector3d(0.1 * U(rng), 0.1 * U(rng), height), joints),
          model.make_u(w, v, rates)};
}

const fm::RobotDescription& cheetah() {
  static const fm::RobotDescription robot = fm::load_quadruped(fm::embedded_cheetah3_urdf());
  return robot;
}

}  // namespace

TEST(Dynamics, MassMatrixSymmetricPositiveDefiniteAndMatchesMultiply) {
  const fm::RobotModel model(cheetah());
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 10; ++trial) {
    const RandomState s = random_state(model, rng, 0.5);
    const Eigen::MatrixXd M = model.mass_matrix(s.q);
    ASSERT_EQ(M.rows(), 18);
    // calcM and multiplyByM are two routes through Simbody; they agree to rounding (measured
    // about 1e-15 relative), tolerance 1e-12 relative.
    EXPECT_LT((M - M.transpose()).norm(), 1e-12 * M.norm());
    EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(M).info(), Eigen::Success);
    for (int i = 0; i < 18; ++i) {
      const Eigen::VectorXd Mi = model.mass_times(s.q, Eigen::VectorXd::Unit(18, i));
      EXPECT_LT((Mi - M.col(i)).norm(), 1e-12 * M.norm());
    }
  }
}

TEST(Dynamics, ForwardDynamicsResidualWithContact) {
  // Feet pushed into flat ground so that contact forces act: the plant's udot must satisfy
  // M udot + C u + g = S^T tau + sum J_i^T f_i, with f_i the plant's own ground truth.
  const fm::RobotModel model(cheetah(), {}, fm::make_terrain(fm::TerrainSpec{}));
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> U(-30.0, 30.0);
  int with_contact = 0;
  for (int trial = 0; trial < 10; ++trial) {
    RandomState s = random_state(model, rng, 0.0);
    // Lower the trunk until the lowest foot is 3 mm into the ground.
    double lowest = 1e9;
    for (int leg = 0; leg < 4; ++leg) lowest = std::min(lowest, model.foot_position(s.q, leg).z());
    s.q[6] += -(lowest - 0.02) - 0.003;
    fm::Plant plant(model, s.q, s.u);
    Eigen::VectorXd tau(12);
    for (int k = 0; k < 12; ++k) tau[k] = U(rng);
    plant.set_joint_torques(tau);
    const auto feet = plant.contacts();
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(18);
    for (int k = 0; k < 12; ++k) rhs[6 + k] = tau[k];
    for (int leg = 0; leg < 4; ++leg) {
      if (feet[leg].in_contact) ++with_contact;
      // The force acts at the contact point p_WC of the shank, so use that point's Jacobian.
      rhs += model.point_jacobian(s.q, leg, feet[leg].p_WC).transpose() * feet[leg].f_W;
    }
    const Eigen::VectorXd lhs = model.mass_times(s.q, plant.udot()) +
                                model.bias_force(s.q, s.u) + model.gravity_force(s.q);
    // Simbody's forward dynamics and our inverse-dynamics route agree to rounding (measured
    // about 1e-13 relative); tolerance 1e-10 relative.
    const double bound = 1e-10 * (rhs.norm() + lhs.norm());
    EXPECT_LT((lhs - rhs).norm(), bound) << "trial " << trial;
  }
  EXPECT_GT(with_contact, 0);
}

TEST(Dynamics, EstimatorTermsMatchIndependentRoutes) {
  // The plant models the URDF's rotors exactly (a spinning body per rotor, constrained), so
  // the estimator terms are compared in their exact rotor mode; the armature default is a
  // documented approximation, measured in rotor_test.cpp.
  const fm::RobotModel model(cheetah());
  fm::EstimatorTermsEvaluator eval(model, fm::RotorModel::kExact);
  fe::DynamicsTerms terms;
  std::mt19937_64 rng(3);
  double worst_ctu = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const RandomState s = random_state(model, rng, 0.5);
    Eigen::VectorXd tau = Eigen::VectorXd::LinSpaced(12, -5, 5);
    eval.compute(s.q, s.u, tau, terms);
    EXPECT_LT((terms.p - model.mass_matrix(s.q) * s.u).norm(), 1e-10 * terms.p.norm());
    EXPECT_LT((terms.g - model.gravity_force(s.q)).norm(), 1e-12 * terms.g.norm());
    for (int k = 0; k < 12; ++k) EXPECT_EQ(terms.Stau[6 + k], tau[k]);
    EXPECT_TRUE(terms.Stau.head<6>().isZero(0));
    for (int leg = 0; leg < 4; ++leg) {
      const Eigen::MatrixXd J = model.foot_jacobian(s.q, leg);
      EXPECT_LT((terms.J_leg[leg] - J.block<3, 3>(0, fe::leg_dof_start(leg))).norm(), 1e-12);
      EXPECT_LT((terms.p_WF[leg] - model.foot_position(s.q, leg)).norm(), 1e-14);
    }
    // C^T u = Mdot u - C u: Mdot u by a central difference of M along qdot (independent of
    // the evaluator's forward difference); truncation of both about 1e-6 here.
    const double h = 1e-5;
    Eigen::VectorXd qdot = Eigen::VectorXd::Zero(19);
    // qdot of the quaternion: 0.5 * [0, w] (x) q, with w in World.
    const Eigen::Quaterniond Q(s.q[0], s.q[1], s.q[2], s.q[3]);
    const Eigen::Quaterniond W(0, s.u[0], s.u[1], s.u[2]);
    const Eigen::Quaterniond Qd = W * Q;
    qdot.head<4>() << 0.5 * Qd.w(), 0.5 * Qd.x(), 0.5 * Qd.y(), 0.5 * Qd.z();
    qdot.segment<3>(4) = s.u.segment<3>(3);
    qdot.tail<12>() = s.u.tail<12>();
    const Eigen::VectorXd Mdot_u =
        (model.mass_times(s.q + h * qdot, s.u) - model.mass_times(s.q - h * qdot, s.u)) / (2 * h);
    const Eigen::VectorXd CTu = Mdot_u - model.bias_force(s.q, s.u);
    worst_ctu = std::max(worst_ctu, (terms.CTu - CTu).norm() / (CTu.norm() + 1));
  }
  std::printf("C^T u: worst relative difference to Simbody's central difference %.2e\n", worst_ctu);
  EXPECT_LT(worst_ctu, 2e-7);  // measured 1.5e-8 (the Simbody-side difference dominates)
}

TEST(Dynamics, EigenInverseDynamicsMatchesSimbody) {
  // RigidBodyTerms (our Eigen recursive Newton-Euler) against Simbody's operators:
  // M udot + C u + g at random states and accelerations.
  const fm::RobotModel model(cheetah());
  fm::RigidBodyTerms rb(cheetah(), 9.81, fm::RotorModel::kExact);  // rotors as the plant's
  std::mt19937_64 rng(5);
  std::normal_distribution<double> N(0.0, 3.0);
  double worst = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const RandomState s = random_state(model, rng, 0.5);
    Eigen::VectorXd udot(18);
    for (int i = 0; i < 18; ++i) udot[i] = N(rng);
    const Eigen::VectorXd ours = rb.inverse_dynamics(s.q, s.u, udot, true);
    const Eigen::VectorXd simbody = model.mass_times(s.q, udot) + model.bias_force(s.q, s.u) +
                                    model.gravity_force(s.q);
    worst = std::max(worst, (ours - simbody).norm() / simbody.norm());
  }
  // Two exact algorithms in double precision: measured about 1e-15 relative.
  EXPECT_LT(worst, 1e-12);
  std::printf("Eigen RNEA vs Simbody: worst relative difference %.2e\n", worst);
}

TEST(Dynamics, MomentumBalanceAlongTrajectory) {
  // d(Mu)/dt = S^T tau + J^T f - g + C^T u along a simulated drop onto flat ground, with
  // p from the evaluator and d/dt by a central difference of 1 ms samples (error O(dt^2)
  // times the third derivative of p: bounded by 2 % of the right-hand side here, impacts
  // excluded by requiring no contact change within the window).
  // Actuator model off: the joints reach 17 rad/s in this drop, past the motors' no-load speed
  // (15.9 rad/s), where the applied torque differs from the command by design (measured up
  // to 43 N m); this test is about the dynamics terms, so the plant applies the command.
  // Joint limit force off too: the joints swing past their limits in this drop, and the
  // balance's right-hand side has the commanded torques only.
  fm::ModelOptions options;
  options.actuator = false;
  options.joint_limit_scale = 0;
  const fm::RobotModel model(cheetah(), options, fm::make_terrain(fm::TerrainSpec{}));
  fm::EstimatorTermsEvaluator eval(model, fm::RotorModel::kExact);  // rotors as the plant's
  Eigen::VectorXd joints(12);
  for (int leg = 0; leg < 4; ++leg) joints.segment<3>(3 * leg) << 0.05, -0.7, 1.5;
  const Eigen::VectorXd q0 = model.make_q(
      Eigen::Quaterniond(Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX())),
      Eigen::Vector3d(0, 0, 0.55), joints);
  Eigen::VectorXd rates = Eigen::VectorXd::Zero(12);
  for (int k = 0; k < 12; ++k) rates[k] = 2.0 * std::sin(k);
  const Eigen::VectorXd u0 = model.make_u(Eigen::Vector3d(0.3, -0.2, 0.1), Eigen::Vector3d::Zero(), rates);
  fm::IntegratorConfig tight;
  tight.rtol = 1e-9;
  tight.atol_q = 1e-11;
  tight.atol_u = 1e-9;
  fm::Plant plant(model, q0, u0, tight);
  const double dt = 1e-3;
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(12);
  std::vector<fe::DynamicsTerms> terms;
  std::vector<Eigen::VectorXd> Jf;
  std::vector<int> ncontact;
  for (int k = 0; k < 300; ++k) {
    for (int j = 0; j < 12; ++j) tau[j] = 10.0 * std::sin(0.01 * k + j);
    plant.set_joint_torques(tau);
    fe::DynamicsTerms t;
    eval.compute(plant.q(), plant.u(), tau, t);
    Eigen::VectorXd jf = Eigen::VectorXd::Zero(18);
    int n = 0;
    const auto feet = plant.contacts();
    for (int leg = 0; leg < 4; ++leg) {
      jf += model.foot_jacobian(plant.q(), leg).transpose() * feet[leg].f_W;
      n += feet[leg].in_contact;
    }
    terms.push_back(t);
    Jf.push_back(jf);
    ncontact.push_back(n);
    plant.advance_to((k + 1) * dt);
  }
  // Torques change at every sample, so d p/dt jumps there: compare the one-sided difference
  // (p_{k+1} - p_k)/dt with the average of the right-hand side over [t_k, t_k+1].
  double worst = 0;
  int checked = 0;
  for (size_t k = 0; k + 1 < terms.size(); ++k) {
    if (ncontact[k] != 0 || ncontact[k + 1] != 0) continue;  // free flight: exact comparison
    const Eigen::VectorXd dp = (terms[k + 1].p - terms[k].p) / dt;
    const Eigen::VectorXd rhs0 = terms[k].Stau + Jf[k] - terms[k].g + terms[k].CTu;
    // S^T tau is held over the interval; the rest varies smoothly: trapezoid on it.
    const Eigen::VectorXd rhs1 = terms[k].Stau + Jf[k + 1] - terms[k + 1].g + terms[k + 1].CTu;
    const Eigen::VectorXd rhs = 0.5 * (rhs0 + rhs1);
    worst = std::max(worst, (dp - rhs).norm() / (rhs.norm() + 1.0));
    ++checked;
  }
  ASSERT_GT(checked, 50);
  EXPECT_LT(worst, 3e-4);  // measured 2.9e-5
  std::printf("momentum balance: %d free-flight intervals, worst relative residual %.2e\n", checked, worst);
}

TEST(Dynamics, CompositeRigidBodyMassMatrixEqualsSimbodysCalcM) {
  // The integrator's M_red (P^T M_ext P with rotors) comes from the composite-rigid-body
  // algorithm on Simbody's composite body inertias (model/src/sim_mass_matrix.cpp); calcM is
  // Simbody's own route (n products M e_i). Every tree footfall builds (free trunk with legs,
  // rotors spinning on the legs and the trunk, the test robots of other conventions, an arm,
  // a welded base, a fixed-base pendulum with rotors) at random configurations: equal to
  // rounding (measured 1e-17 to 3e-16 relative; bound 1e-13), exactly symmetric.
  struct Case {
    std::string name;
    fm::RobotDescription robot;
    fm::ModelOptions options;
  };
  const std::string src = FOOTFALL_SOURCE_DIR;
  std::vector<Case> cases;
  cases.push_back({"cheetah3 (exact rotors)", cheetah(), {}});
  fm::ModelOptions lumped;
  lumped.rotors = fm::RotorModel::kLumped;
  cases.push_back({"cheetah3 (lumped rotors)", cheetah(), lumped});
  cases.push_back({"arm_on_trunk_14kg",
                   fm::load_quadruped(src + "/tests/model/urdf/arm_on_trunk_14kg.urdf"), {}});
  cases.push_back({"anybotics_style_80kg",
                   fm::load_quadruped(src + "/tests/model/urdf/anybotics_style_80kg.urdf"), {}});
  cases.push_back({"unitree_style_12kg",
                   fm::load_quadruped(src + "/tests/model/urdf/unitree_style_12kg.urdf"), {}});
  cases.push_back({"odri_style_3kg",
                   fm::load_quadruped(src + "/tests/model/urdf/odri_style_3kg.urdf"), {}});
  cases.push_back({"fixed_root", fm::load_urdf(src + "/tests/model/data/fixed_root.urdf"), {}});
  cases.push_back({"rotor_double_pendulum",
                   fm::load_urdf(src + "/tests/model/data/rotor_double_pendulum.urdf"), {}});
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (const Case& c : cases) {
    const fm::RobotModel model(c.robot, c.options);
    EXPECT_TRUE(model.composite_mass_matrix_applies()) << c.name;
    double worst = 0;
    for (int trial = 0; trial < 5; ++trial) {
      Eigen::VectorXd q(model.nq());
      for (int i = 0; i < q.size(); ++i) q[i] = 1.5 * U(rng);
      if (c.robot.floating()) q.head<4>().normalize();
      const Eigen::MatrixXd A = model.integrator_mass_matrix(q), B = model.mass_matrix(q);
      ASSERT_EQ(A.rows(), B.rows()) << c.name;
      EXPECT_EQ((A - A.transpose()).norm(), 0.0) << c.name;
      worst = std::max(worst, (A - B).norm() / B.norm());
      EXPECT_LT((A - B).norm(), 1e-13 * B.norm()) << c.name << ", trial " << trial;
    }
    std::printf("%s: nu %d, max relative difference %.2g\n", c.name.c_str(), model.nu(), worst);
  }
}

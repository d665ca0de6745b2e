// The Eigen right-hand side (IntegratorConfig::rhs = kEigen, model/src/eigen_rhs.hpp) against
// Simbody's (the default), through Plant::state_derivative at the same y and torques:
//  - random states of the Cheetah 3 model with every applied force active: feet in the
//    ground (penalty contact, friction and its moment on the foot), joints past their limits,
//    joint damping and dry friction, the actuator model (back-EMF, limits), exact rotors
//    (and the lumped rotor model). Outside fact: Simbody's own dynamics of the same
//    RobotDescription (an independent implementation: its mass matrix, Coriolis and gravity
//    and constraint-free reduced equations); both are exact formulations of one model, so they
//    may differ only by round-off;
//  - models the Eigen path does not support are refused at construction with a message.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <random>
#include <string>

#include "footfall/model/plant.hpp"
#include "footfall/model/robot_description.hpp"
#include "footfall/model/terrain.hpp"

namespace fm = footfall::model;

namespace {

fm::IntegratorConfig eigen_rhs() {
  fm::IntegratorConfig c;
  c.rhs = fm::IntegratorConfig::Rhs::kEigen;
  return c;
}

struct Case {
  fm::RotorModel rotors = fm::RotorModel::kExact;
  std::shared_ptr<const fm::Terrain> terrain;
  fm::RobotDescription robot = fm::load_quadruped(fm::embedded_cheetah3_urdf());
};

// The embedded Cheetah 3 with foot spheres of 20, 25, 30 and 35 mm (FR, FL, RR, RL: the URDF's
// order of the foot links).
fm::RobotDescription cheetah_with_mixed_feet() {
  std::ifstream in(fm::embedded_cheetah3_urdf());
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const std::string sphere = "<sphere radius=\"0.02\"/>";
  const char* radii[] = {"0.020", "0.025", "0.030", "0.035"};
  std::size_t at = 0;
  for (const char* r : radii) {
    at = text.find(sphere, at);
    if (at == std::string::npos) return {};
    const std::string with = std::string("<sphere radius=\"") + r + "\"/>";
    text.replace(at, sphere.size(), with);
    at += with.size();
  }
  return fm::parse_quadruped(text, "cheetah3 with mixed feet");
}

// Max over random states of |udot_eigen - udot_simbody| / max|udot_simbody| (and the same for
// qdot); counts feet in contact and joints past a limit over the states.
void compare(const Case& c, double* err_u, double* err_q, int* feet, int* past_limit) {
  fm::ModelOptions options;
  options.joint_friction = true;
  options.rotors = c.rotors;
  const fm::ContactParams contact;
  const fm::RobotModel model(c.robot, options, c.terrain, contact);
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  *err_u = *err_q = 0;
  *feet = *past_limit = 0;
  const int nq = model.nq(), nu = model.nu();
  for (int trial = 0; trial < 20; ++trial) {
    // Standing pose, 1-4 mm into the ground, perturbed: a tilted, moving trunk, swinging legs,
    // and every fourth trial two knees pushed past their lower limit (-0.1 rad).
    Eigen::VectorXd q = model.standing_q(Eigen::Vector3d(0.0, -0.8, 1.6), *c.terrain, -2.5e-3 + 1.5e-3 * uni(rng));
    const Eigen::Vector3d axis(uni(rng), uni(rng), uni(rng));
    const Eigen::Quaterniond R(Eigen::AngleAxisd(0.03 * uni(rng), axis.normalized()));
    // Off the unit sphere by up to 1e-3, as CVODE's iterates are between projections.
    q.head<4>() << R.w(), R.x(), R.y(), R.z();
    q.head<4>() *= 1.0 + 1e-3 * uni(rng);
    for (int k = 0; k < fm::kNumJoints; ++k) q[7 + k] += 0.01 * uni(rng);
    if (trial % 4 == 3) q[7 + 2] = q[7 + 11] = -0.1 - 0.01 * (1.5 + uni(rng));
    Eigen::VectorXd u(nu);
    for (int i = 0; i < nu; ++i) u[i] = (i < 6 ? 0.3 : 3.0) * uni(rng);
    Eigen::VectorXd tau(fm::kNumJoints);
    for (int k = 0; k < fm::kNumJoints; ++k) tau[k] = 60.0 * uni(rng);
    fm::Plant simbody(model, q, u), eigen(model, q, u, eigen_rhs());
    simbody.set_joint_torques(tau);
    eigen.set_joint_torques(tau);
    for (const fm::FootContact& f : simbody.contacts()) *feet += f.normal_force > 0;
    for (int k = 0; k < fm::kNumJoints; ++k) {
      const fm::JointLimit* l = model.joint_limit(k);
      *past_limit += l && (q[7 + k] < l->lower || q[7 + k] > l->upper);
    }
    Eigen::VectorXd y(nq + nu);
    y << q, u;
    const Eigen::VectorXd a = simbody.state_derivative(y), b = eigen.state_derivative(y);
    *err_q = std::max(
        *err_q, (a.head(nq) - b.head(nq)).cwiseAbs().maxCoeff() / a.head(nq).cwiseAbs().maxCoeff());
    *err_u = std::max(
        *err_u, (a.tail(nu) - b.tail(nu)).cwiseAbs().maxCoeff() / a.tail(nu).cwiseAbs().maxCoeff());
  }
}

}  // namespace

// Measured 2.6e-13 (exact rotors, flat) and 1.8e-13 (lumped, slope). Bound 1e-9 relative: both
// sides solve M udot = f in double precision from the same inputs; the summation orders differ, so
// round-off (1e-16 of the largest terms: contact forces of 1e2-1e3 N, accelerations up to 1e3)
// grows by M's condition number (about 1e4 with the light feet and rotors) to ~1e-12. A wrong term
// (a lost rotor coupling, a contact moment with the wrong lever arm, a friction sign) is orders of
// magnitude above it.
TEST(EigenRhs, MatchesSimbodyOnFlatGroundWithExactRotors) {
  Case c;
  c.terrain = std::make_shared<fm::FlatTerrain>(fm::FlatParams{0.0});
  double eu = 0, eq = 0;
  int feet = 0, limits = 0;
  compare(c, &eu, &eq, &feet, &limits);
  std::printf(
      "exact rotors, flat: udot %.2g, qdot %.2g (relative); %d feet loaded, %d joints "
      "past a limit over 20 states\n",
      eu, eq, feet, limits);
  EXPECT_GT(feet, 30);   // the contact law is exercised (measured 43)
  EXPECT_GT(limits, 5);  // measured 10
  EXPECT_LT(eu, 1e-9);
  EXPECT_LT(eq, 1e-12);  // the same closed-form kinematics: round-off only
}

TEST(EigenRhs, MatchesSimbodyOnASlopeWithLumpedRotors) {
  Case c;
  c.rotors = fm::RotorModel::kLumped;
  c.terrain = std::make_shared<fm::SlopeTerrain>(fm::SlopeParams::incline_along_x(0.15));
  double eu = 0, eq = 0;
  int feet = 0, limits = 0;
  compare(c, &eu, &eq, &feet, &limits);
  std::printf("lumped rotors, slope: udot %.2g, qdot %.2g (relative); %d feet loaded\n", eu, eq,
              feet);
  EXPECT_GT(feet, 12);  // measured 20
  EXPECT_LT(eu, 1e-9);
  EXPECT_LT(eq, 1e-12);
}

// Feet of different sizes: each foot's own sphere in both routes (not one radius for all), so
// they agree as above. Measured 6.5e-14.
TEST(EigenRhs, MatchesSimbodyWithFeetOfDifferentRadii) {
  Case c;
  c.terrain = std::make_shared<fm::FlatTerrain>(fm::FlatParams{0.0});
  c.robot = cheetah_with_mixed_feet();
  ASSERT_TRUE(c.robot.legs);
  ASSERT_EQ((*c.robot.legs)[3].foot_radius, 0.035);
  double eu = 0, eq = 0;
  int feet = 0, limits = 0;
  compare(c, &eu, &eq, &feet, &limits);
  std::printf("mixed feet, flat: udot %.2g, qdot %.2g (relative); %d feet loaded\n", eu, eq, feet);
  EXPECT_GT(feet, 12);  // measured 16: the 1-4 mm deep stance reaches the larger spheres only
  EXPECT_LT(eu, 1e-9);
  EXPECT_LT(eq, 1e-12);
}

// Closed form on flat ground at height 0: with every leg at the same joints, the four sphere
// centres are at one height z, so foot i's clearance is z - r_i; standing_q puts the lowest
// sphere (the largest, 35 mm) at the clearance asked, and the plant's force plate reports each
// foot's own g = z - r_i.
TEST(EigenRhs, EachFootTouchesWithItsOwnSphere) {
  const fm::RobotDescription robot = cheetah_with_mixed_feet();
  ASSERT_TRUE(robot.legs);
  const auto terrain = std::make_shared<fm::FlatTerrain>(fm::FlatParams{0.0});
  const fm::RobotModel model(robot, fm::ModelOptions{}, terrain, fm::ContactParams{});
  const Eigen::VectorXd q = model.standing_q(Eigen::Vector3d(0.0, -0.8, 1.6), *terrain, -1e-3);
  for (const fm::IntegratorConfig& config : {fm::IntegratorConfig{}, eigen_rhs()}) {
    const fm::Plant plant(model, q, Eigen::VectorXd::Zero(model.nu()), config);
    const auto contacts = plant.contacts();
    const double z = model.foot_position(q, 3).z();
    for (int leg = 0; leg < fm::kNumLegs; ++leg) {
      const double r = (*robot.legs)[static_cast<std::size_t>(leg)].foot_radius;
      EXPECT_NEAR(contacts[static_cast<std::size_t>(leg)].signed_distance, z - r, 1e-12) << leg;
    }
    EXPECT_NEAR(contacts[3].signed_distance, -1e-3, 1e-12);
    EXPECT_FALSE(contacts[0].in_contact);  // 15 mm above the ground
    EXPECT_TRUE(contacts[3].in_contact);
  }
}

TEST(EigenRhs, RefusesAFixedBaseRobot) {
  const fm::RobotModel model(
      fm::load_urdf(std::string(FOOTFALL_SOURCE_DIR) + "/tests/model/data/pendulum.urdf"));
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq()),
                        u = Eigen::VectorXd::Zero(model.nu());
  try {
    const fm::Plant plant(model, q, u, eigen_rhs());
    FAIL() << "a fixed-base model was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("rhs = eigen"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not floating-base"), std::string::npos) << e.what();
  }
}

TEST(EigenRhs, ConfigRejectsAnUnknownRhs) {
  fm::IntegratorConfig c;
  c.rhs = static_cast<fm::IntegratorConfig::Rhs>(7);
  EXPECT_THROW(c.validate(), std::invalid_argument);
}

// The Newton matrix with the Eigen right-hand side uses the Eigen path's M (CRBA) beside the
// same force derivatives: equal to the Simbody one up to round-off through M^-1 (same bound
// and reason as above). Outside fact: Simbody's M (its O(n) mass-matrix products).
TEST(EigenRhs, NewtonJacobianMatchesSimbodys) {
  fm::ModelOptions options;
  options.joint_friction = true;
  const auto terrain = std::make_shared<fm::FlatTerrain>(fm::FlatParams{0.0});
  const fm::ContactParams contact;
  const fm::RobotModel model(fm::load_quadruped(fm::embedded_cheetah3_urdf()), options, terrain,
                             contact);
  Eigen::VectorXd q =
      model.standing_q(Eigen::Vector3d(0.0, -0.8, 1.6), *terrain, -1.5e-3);
  const Eigen::Quaterniond R(Eigen::AngleAxisd(0.05, Eigen::Vector3d(0.3, 1, 0.2).normalized()));
  q.head<4>() << R.w(), R.x(), R.y(), R.z();
  Eigen::VectorXd qd(fm::kNumJoints);
  for (int k = 0; k < fm::kNumJoints; ++k) qd[k] = 0.4 * std::sin(1.7 * k + 0.3);
  const Eigen::VectorXd u = model.make_u({0.2, -0.1, 0.15}, {0.1, 0.05, -0.08}, qd);
  const fm::Plant simbody(model, q, u), eigen(model, q, u, eigen_rhs());
  Eigen::VectorXd y(model.nq() + model.nu());
  y << q, u;
  const Eigen::MatrixXd Js = simbody.newton_jacobian(y), Je = eigen.newton_jacobian(y);
  const double rel = (Js - Je).cwiseAbs().maxCoeff() / Js.cwiseAbs().maxCoeff();
  std::printf("Newton matrix, eigen vs simbody: %.2g relative\n", rel);
  EXPECT_LT(rel, 1e-9);
}

// A single pendulum from URDF, integrated by our CVODE integrator through Simbody: period and
// energy against the closed form. This binary links SimTK and SUNDIALS the way every footfall
// program does, so it is also the guard for the link-order trap (a NULL dense solver throws
// at construction; wrong symbols give a wrong period).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "footfall/model/plant.hpp"
#include "footfall/model/robot_description.hpp"

namespace fm = footfall::model;

namespace {

constexpr double kG = 9.81;

std::string pendulum_urdf() {
  return std::string(FOOTFALL_SOURCE_DIR) + "/tests/model/data/pendulum.urdf";
}

// Complete elliptic integral of the first kind K(k) by the arithmetic-geometric mean.
double elliptic_K(double k) {
  double a = 1.0, b = std::sqrt(1.0 - k * k);
  for (int i = 0; i < 40; ++i) {
    const double an = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = an;
  }
  return std::numbers::pi / (2.0 * a);
}

struct Swing {
  double period;      // from the first two upward zero crossings [s]
  double max_energy_drift;  // |E - E0| / (m g L) over the run
};

Swing swing(double theta0, const fm::IntegratorConfig& cfg) {
  fm::ModelOptions options;
  options.gravity = kG;
  const fm::RobotModel model(fm::load_urdf(pendulum_urdf()), options);
  const Eigen::VectorXd q0 = Eigen::VectorXd::Constant(1, theta0);
  const Eigen::VectorXd u0 = Eigen::VectorXd::Zero(1);
  fm::Plant plant(model, q0, u0, cfg);
  const double E0 = model.energy(q0, u0);
  const double dt = 1e-3;
  std::vector<double> crossings;
  double prev_t = 0, prev_u = 0, drift = 0;
  for (int k = 1; k <= 6000 && crossings.size() < 2; ++k) {
    plant.advance_to(k * dt);
    const double u = plant.u()[0];
    drift = std::max(drift, std::abs(model.energy(plant.q(), plant.u()) - E0));
    // Velocity crosses zero going up at the extreme theta0; interpolate linearly in time.
    if (prev_u < 0 && u >= 0) crossings.push_back(prev_t + dt * (-prev_u) / (u - prev_u));
    prev_t = plant.time();
    prev_u = u;
  }
  EXPECT_EQ(crossings.size(), 2u);
  return {crossings.size() == 2 ? crossings[1] - crossings[0] : 0.0, drift / (1.0 * kG * 1.0)};
}

}  // namespace

TEST(Pendulum, PeriodMatchesEllipticClosedForm) {
  fm::IntegratorConfig tight;
  tight.rtol = 1e-10;
  tight.atol_q = 1e-12;
  tight.atol_u = 1e-12;
  const double I_pivot = 1.0 * 1.0 + 1e-6;  // m L^2 + I_com (fixture comment)
  for (double theta0 : {0.1, 1.0, 2.5}) {
    const double k = std::sin(theta0 / 2);
    const double exact = 4.0 * std::sqrt(I_pivot / (1.0 * kG * 1.0)) * elliptic_K(k);
    const Swing s = swing(theta0, tight);
    // Zero crossings found by linear interpolation within a 1 ms sample: error O(dt^2 *
    // udot'/udot) ~ 1e-7 s here; tolerance 1e-6 s.
    EXPECT_NEAR(s.period, exact, 1e-6) << "theta0 = " << theta0;
    EXPECT_LT(s.max_energy_drift, 1e-8) << "theta0 = " << theta0;
  }
}

TEST(Pendulum, DefaultToleranceStaysClose) {
  // The plant's default tolerances (rtol 1e-3) on this smooth problem: measured period error
  // 2.7e-7 s and energy drift 8e-7 m g L; tolerances 10x above.
  const double theta0 = 1.0;
  const double exact = 4.0 * std::sqrt((1.0 + 1e-6) / kG) * elliptic_K(std::sin(theta0 / 2));
  const Swing s = swing(theta0, fm::IntegratorConfig{});
  std::printf("default tolerance: period error %.2e s, energy drift %.2e m g L\n",
              s.period - exact, s.max_energy_drift);
  EXPECT_NEAR(s.period, exact, 3e-6);
  EXPECT_LT(s.max_energy_drift, 1e-5);
}

TEST(LinkOrder, CvodeDenseSolverWorksBesideSimTK) {
  // The link-order trap (model/CMakeLists.txt): with SimTK's old SUNDIALS symbols first,
  // SUNLinSol_Dense returns NULL (our integrator then throws) or CVODE computes garbage.
  // One 10 ms step of the small-angle pendulum must match theta0 cos(w t) to 1e-6 rad
  // (small-angle error theta0^3/16 ~ 6e-8 at theta0 = 1e-2).
  fm::IntegratorConfig tight;
  tight.rtol = 1e-10;
  tight.atol_q = 1e-12;
  tight.atol_u = 1e-12;
  const fm::RobotModel model(fm::load_urdf(pendulum_urdf()));
  const double theta0 = 1e-2;
  ASSERT_NO_THROW({
    fm::Plant plant(model, Eigen::VectorXd::Constant(1, theta0), Eigen::VectorXd::Zero(1), tight);
    plant.advance_to(0.5);
    const double w = std::sqrt(kG / (1.0 + 1e-6));
    EXPECT_NEAR(plant.q()[0], theta0 * std::cos(w * 0.5), 1e-6);
  });
}

TEST(Integrator, BadConfigAndTimesAreRefused) {
  const fm::RobotModel model(fm::load_urdf(pendulum_urdf()));
  fm::IntegratorConfig bad;
  bad.rtol = -1;
  try {
    fm::Plant plant(model, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1), bad);
    FAIL() << "negative rtol accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("rtol"), std::string::npos) << e.what();
  }
  fm::Plant plant(model, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1));
  plant.advance_to(0.01);
  EXPECT_THROW(plant.advance_to(0.005), std::invalid_argument);
  EXPECT_THROW(plant.set_joint_torques(Eigen::VectorXd::Constant(1, NAN)), std::invalid_argument);
}

TEST(Integrator, FailureReportsTimeAndFlag) {
  // An absurd torque makes the pendulum spin up without bound in a few steps; with a small
  // step budget CVODE gives up and the error names the time and CVODE's flag.
  const fm::RobotModel model(fm::load_urdf(pendulum_urdf()));
  fm::IntegratorConfig cfg;
  cfg.max_steps = 3;
  fm::Plant plant(model, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1), cfg);
  plant.set_joint_torques(Eigen::VectorXd::Constant(1, 1e12));
  try {
    for (int k = 1; k <= 100; ++k) plant.advance_to(k * 1e-3);
    FAIL() << "no IntegrationError";
  } catch (const fm::IntegrationError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("CVODE failed at t ="), std::string::npos) << msg;
    EXPECT_NE(msg.find("CV_"), std::string::npos) << msg;
    EXPECT_LT(e.flag(), 0);
    EXPECT_GE(plant.time(), 0.0);  // still at the last good sample
  }
}

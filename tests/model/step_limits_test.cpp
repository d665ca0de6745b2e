// IntegratorStats' step diagnostics (plant.hpp): per sample, the BDF order of its last CVODE
// step and the state component with the largest weighted local error estimate.
// Outside facts checked: CVODE's error test weighs component i's local error e_i by
// w_i = 1 / (rtol |y_i| + atol_i) (CVODE user guide, "Error weights"), so a component whose
// right-hand side is exactly zero has e_i = 0 and can never be the limiting one; and a
// variable-order BDF raises its order on a smooth problem but stays at order 1 when the
// right-hand side jumps every step or so (a discontinuity spoils the multistep history its
// higher orders interpolate).
#include <gtest/gtest.h>

#include <string>

#include "footfall/model/plant.hpp"
#include "footfall/model/robot_description.hpp"

namespace fm = footfall::model;

namespace {

// Two 1 kg pendulums of 1 m hanging from one base welded to the world, on separate branches (M block-diagonal:
// the branches do not couple), both axes +y.
fm::RobotDescription two_pendulums() {
  const std::string link = R"(
  <joint name="J" type="revolute">
    <origin xyz="OX 0 0"/><parent link="base"/><child link="L"/><axis xyz="0 1 0"/>
    <limit lower="-3.14159265" upper="3.14159265" effort="1000" velocity="1000"/>
  </joint>
  <link name="L"><inertial><origin xyz="0 0 -1"/><mass value="1"/>
    <inertia ixx="1e-3" ixy="0" ixz="0" iyy="1e-3" iyz="0" izz="1e-3"/></inertial></link>)";
  auto branch = [&](const std::string& joint, const std::string& child, const std::string& x) {
    std::string s = link;
    s.replace(s.find("\"J\""), 3, "\"" + joint + "\"");
    s.replace(s.find("OX"), 2, x);
    for (std::size_t p; (p = s.find("\"L\"")) != std::string::npos;) s.replace(p, 3, "\"" + child + "\"");
    return s;
  };
  const std::string urdf = "<robot name=\"two\"><link name=\"world\"/>"
                           "<joint name=\"mount\" type=\"fixed\"><parent link=\"world\"/>"
                           "<child link=\"base\"/></joint><link name=\"base\"/>" +
                           branch("driven", "a", "0") + branch("resting", "b", "0.5") + "</robot>";
  return fm::parse_urdf(urdf, "two_pendulums");
}

struct Outcome {
  fm::IntegratorStats stats;
  std::vector<std::string> names;
};

// `jump`: the driven joint's torque alternates +-2 N m at every sample; else it swings freely
// from 0.5 rad. The resting pendulum hangs at q = 0, u = 0 with no torque: an exact equilibrium.
Outcome run(bool jump, const fm::IntegratorConfig& cfg, int samples) {
  const fm::RobotModel model(two_pendulums());
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(2);
  if (!jump) q0[0] = 0.5;
  fm::Plant plant(model, q0, Eigen::VectorXd::Zero(2), cfg);
  for (int k = 1; k <= samples; ++k) {
    if (jump) plant.set_joint_torques(Eigen::Vector2d(k % 2 ? 2.0 : -2.0, 0.0));
    plant.advance_to(1e-3 * k);
  }
  return {plant.stats(), plant.state_names()};
}

long order_at_least(const fm::IntegratorStats& st, int q) {
  long n = 0;
  for (int k = q; k <= 5; ++k) n += st.bdf_order[static_cast<std::size_t>(k - 1)];
  return n;
}

}  // namespace

TEST(StepLimits, NamesTheComponentsAndCountEverySampleOnce) {
  const Outcome r = run(true, {}, 400);
  ASSERT_EQ(r.names, (std::vector<std::string>{"driven angle", "resting angle", "driven rate",
                                               "resting rate"}));
  ASSERT_EQ(r.stats.limiting.size(), 4u);
  long sum = 0;
  for (long c : r.stats.limiting) sum += c;
  EXPECT_EQ(sum, 400);
  EXPECT_EQ(r.stats.samples(), 400);
}

TEST(StepLimits, AComponentAtAnExactEquilibriumNeverLimits) {
  for (bool jump : {true, false}) {
    const Outcome r = run(jump, {}, 600);
    EXPECT_EQ(r.stats.limiting[1], 0) << "resting angle, jump " << jump;
    EXPECT_EQ(r.stats.limiting[3], 0) << "resting rate, jump " << jump;
    const auto named = fm::named_step_limits(r.stats, r.names);
    ASSERT_FALSE(named.empty());
    EXPECT_EQ(named.front().first.rfind("driven ", 0), 0u) << named.front().first;
    for (const auto& [name, n] : named) EXPECT_GT(n, 0) << name;  // zero counts left out
  }
}

TEST(StepLimits, BdfOrderIsHighOnASmoothSwingAndOneWhenTheTorqueJumpsEverySample) {
  // At the default tolerances CVODE takes about one step per 1 ms sample here (as in the
  // quadruped's trot), so a jump at every sample leaves it no smooth stretch to raise the order
  // in. (At rtol 1e-8 it takes ~20 steps per sample and climbs back to order 3 within each.)
  const Outcome smooth = run(false, {}, 2000);
  const Outcome jumping = run(true, {}, 2000);
  EXPECT_GT(order_at_least(smooth.stats, 3), 1500) << "smooth swing";
  EXPECT_GT(jumping.stats.bdf_order[0], 1500) << "jumping torque";
  EXPECT_LT(jumping.stats.steps, 2200);  // the premise: about one step per sample
}

TEST(StepLimits, NamedStepLimitsChecksTheSizes) {
  fm::IntegratorStats st;
  EXPECT_TRUE(fm::named_step_limits(st, {"a", "b"}).empty());  // before the first sample
  st.limiting = {3, 0, 5};
  EXPECT_THROW((void)fm::named_step_limits(st, {"a", "b"}), std::invalid_argument);
  const auto named = fm::named_step_limits(st, {"a", "b", "c"});
  ASSERT_EQ(named.size(), 2u);
  EXPECT_EQ(named[0], (std::pair<std::string, long>{"c", 5}));
  EXPECT_EQ(named[1], (std::pair<std::string, long>{"a", 3}));
}

TEST(StepLimits, CountersAreStatsWithoutTheDiagnostics) {
  // Plant::counters() is what the plant FMU reads every step: the same five counters as
  // stats(), with no diagnostics copied (limiting empty, bdf_order zero).
  const fm::RobotModel model(two_pendulums());
  fm::Plant plant(model, Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(2), {});
  for (int k = 1; k <= 50; ++k) {
    plant.set_joint_torques(Eigen::Vector2d(k % 2 ? 2.0 : -2.0, 0.0));
    plant.advance_to(1e-3 * k);
  }
  const fm::IntegratorStats full = plant.stats(), counts = plant.counters();
  EXPECT_GT(full.steps, 0);
  EXPECT_EQ(counts.steps, full.steps);
  EXPECT_EQ(counts.rhs_evals, full.rhs_evals);
  EXPECT_EQ(counts.jac_evals, full.jac_evals);
  EXPECT_EQ(counts.error_test_fails, full.error_test_fails);
  EXPECT_EQ(counts.nonlinear_fails, full.nonlinear_fails);
  EXPECT_TRUE(counts.limiting.empty());
  EXPECT_EQ(counts.samples(), 0);
  EXPECT_EQ(full.samples(), 50);
}

// Plant snapshots (plant.hpp, PlantSnapshot): "bit-identical after restore" as the header
// defines it. The robot: the embedded Cheetah 3 (rotors, joint friction, actuators) dropped
// 2 mm onto flat ground under a joint PD with a 2 Hz sway, so the saved history spans contact
// transients and torque jumps at every sample. A restored plant must then continue exactly as
// the plant it was saved from (every later q, u, stats), whether the snapshot is restored into
// another Plant or rolled back on the same one, on both right-hand-side routes. The outside
// fact the test relies on is CVODE's: its next steps depend on its multistep history, not only
// on the state vector; the naive restore (a new Plant started at the saved q, u, t) is shown to
// diverge, so the equality is not an accident of a history-free integrator; with
// restart_at_samples (CVODE restarted at every sample) the naive restore is exact, and the
// snapshot is one sample long.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "footfall/model/plant.hpp"
#include "footfall/model/robot_description.hpp"
#include "footfall/model/terrain.hpp"
#include "standing_robot.hpp"

namespace fm = footfall::model;

namespace {

using Robot = fm::test::StandingRobot;

// One sample of the PD law with a 2 Hz sway of the hips; `queries` also asks what the loop asks
// between samples (accelerations, contacts, the sensors' truth).
void step(const Robot& r, fm::Plant& plant, bool queries) {
  const double t = plant.time();
  Eigen::VectorXd target = r.joints_nom;
  for (int leg = 0; leg < 4; ++leg)
    target[3 * leg + 1] += 0.1 * std::sin(2 * std::numbers::pi * 2 * t);
  const Eigen::VectorXd tau =
      300.0 * (target - r.model->joint_angles(plant.q())) - 8.0 * r.model->joint_rates(plant.u());
  plant.set_joint_torques(tau);
  plant.advance_to(t + 1e-3);
  if (queries) {
    (void)plant.udot();
    (void)plant.contacts();
    (void)plant.true_sample();
  }
}

// [q; u] after each of n samples.
std::vector<Eigen::VectorXd> run(const Robot& r, fm::Plant& plant, int n, bool queries) {
  std::vector<Eigen::VectorXd> out;
  for (int k = 0; k < n; ++k) {
    step(r, plant, queries);
    Eigen::VectorXd y(plant.q().size() + plant.u().size());
    y << plant.q(), plant.u();
    out.push_back(y);
  }
  return out;
}

bool same_stats(const fm::IntegratorStats& a, const fm::IntegratorStats& b) {
  return a.steps == b.steps && a.rhs_evals == b.rhs_evals && a.jac_evals == b.jac_evals &&
         a.error_test_fails == b.error_test_fails && a.nonlinear_fails == b.nonlinear_fails &&
         a.bdf_order == b.bdf_order && a.limiting == b.limiting && a.samples() > 0;
}

void expect_restore_is_bit_identical(fm::IntegratorConfig::Rhs rhs, bool restart = false) {
  const Robot r;
  fm::IntegratorConfig cfg;
  cfg.rhs = rhs;
  cfg.restart_at_samples = restart;
  const Eigen::VectorXd u0 = Eigen::VectorXd::Zero(r.model->nu());
  fm::Plant a(*r.model, r.q0, u0, cfg);
  a.enable_snapshots();
  run(r, a, 150, true);
  const fm::PlantSnapshot snap = a.save();
  EXPECT_EQ(snap.samples(), restart ? 1u : 150u);  // restarts: the history is one sample
  EXPECT_EQ(snap.time(), a.time());
  const fm::IntegratorStats stats_at_save = a.stats();
  const std::vector<Eigen::VectorXd> original = run(r, a, 150, true);
  const fm::IntegratorStats stats_end = a.stats();

  // Into another plant (started elsewhere: the restore replaces its start too), without the
  // queries between samples.
  fm::Plant b(*r.model, r.q0, u0);
  b.restore(snap);
  EXPECT_EQ(b.time(), snap.time());
  EXPECT_TRUE(same_stats(b.stats(), stats_at_save));
  EXPECT_EQ(run(r, b, 150, false), original);
  EXPECT_TRUE(same_stats(b.stats(), stats_end));

  // Rolled back on the plant it came from, after it went on.
  a.restore(snap);
  EXPECT_EQ(a.time(), snap.time());
  EXPECT_EQ(run(r, a, 150, true), original);
  EXPECT_TRUE(same_stats(a.stats(), stats_end));

  // The naive restore (no history): a new plant started at the saved sample's q, u, t (a
  // rerun reaches it bit for bit) starts CVODE afresh and leaves the original trajectory.
  fm::Plant c(*r.model, r.q0, u0, cfg);
  run(r, c, 150, false);
  fm::Plant naive(*r.model, c.q(), c.u(), cfg, c.time());
  if (restart)  // CVODE restarted at every sample: the history IS the state
    EXPECT_EQ(run(r, naive, 150, false), original);
  else
    EXPECT_NE(run(r, naive, 150, false), original);
}

}  // namespace

TEST(PlantSnapshot, RestoreContinuesBitIdenticallySimbodyRhs) {
  expect_restore_is_bit_identical(fm::IntegratorConfig::Rhs::kSimbody);
}

TEST(PlantSnapshot, RestoreContinuesBitIdenticallyEigenRhs) {
  expect_restore_is_bit_identical(fm::IntegratorConfig::Rhs::kEigen);
}

TEST(PlantSnapshot, RestoreContinuesBitIdenticallyRestartingAtSamples) {
  expect_restore_is_bit_identical(fm::IntegratorConfig::Rhs::kSimbody, true);
}

TEST(PlantSnapshot, TorquesSetAfterTheLastSampleAreRestored) {
  const Robot r;
  const Eigen::VectorXd u0 = Eigen::VectorXd::Zero(r.model->nu());
  fm::Plant a(*r.model, r.q0, u0);
  a.enable_snapshots();
  run(r, a, 20, false);
  Eigen::VectorXd tau = Eigen::VectorXd::Constant(r.model->num_joints(), 3.0);
  a.set_joint_torques(tau);
  const fm::PlantSnapshot snap = a.save();
  fm::Plant b(*r.model, r.q0, u0);
  b.restore(snap);
  EXPECT_EQ(b.joint_torques(), tau);
  a.advance_to(a.time() + 1e-3);
  b.advance_to(b.time() + 1e-3);
  EXPECT_EQ(b.q(), a.q());
  EXPECT_EQ(b.u(), a.u());
}

TEST(PlantSnapshot, MisuseIsRefusedWithAReason) {
  const Robot r;
  const Eigen::VectorXd u0 = Eigen::VectorXd::Zero(r.model->nu());
  fm::Plant a(*r.model, r.q0, u0);
  EXPECT_THROW((void)a.save(), std::logic_error);  // not enabled
  a.advance_to(1e-3);
  EXPECT_THROW(a.enable_snapshots(), std::logic_error);  // too late: the history is gone

  fm::Plant b(*r.model, r.q0, u0);
  b.enable_snapshots();
  b.advance_to(1e-3);
  const Robot other;
  fm::Plant c(*other.model, other.q0, u0);
  try {
    c.restore(b.save());
    FAIL() << "a snapshot of another model was restored";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("this plant's model"), std::string::npos) << e.what();
  }

  // After a failed advance CVODE's history holds the failed attempt: no snapshot.
  const Robot stiff(1e300);
  fm::IntegratorConfig quick;
  quick.max_steps = 500;  // fail soon
  fm::Plant d(*stiff.model, stiff.q0, u0, quick);
  d.enable_snapshots();
  bool failed = false;
  for (int k = 0; k < 200 && !failed; ++k) {
    try {
      d.advance_to(d.time() + 1e-3);
    } catch (const fm::IntegrationError&) {
      failed = true;
    }
  }
  ASSERT_TRUE(failed) << "the 1e300 N/m contact did not fail (see fault_plant_test)";
  EXPECT_THROW((void)d.save(), std::logic_error);
}

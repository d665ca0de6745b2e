// A singular leg with the real Cheetah 3 kinematics: the FR knee straight (its 3 x 3 foot
// Jacobian from the model's own dynamics terms is rank-deficient), a big disturbance on its
// joints. The estimator's force stays finite, is flagged force_valid = false, and no contact
// is declared from it; the same disturbance on the bent nominal leg is declared (the test can
// fail).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "footfall/estimator/estimator.hpp"
#include "footfall/model/rigid_body_terms.hpp"
#include "footfall/model/robot_description.hpp"

namespace fe = footfall::estimator;
namespace fm = footfall::model;

namespace {

// Dynamics terms of the robot at rest with every leg at (0, -0.8, 1.6) except FR at
// (0, hip, knee), the trunk raised so that the FR foot is at the ground (z = 0).
fe::DynamicsTerms terms_at(fm::RigidBodyTerms& rbt, double hip, double knee) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(19), u = Eigen::VectorXd::Zero(18),
                  tau = Eigen::VectorXd::Zero(12);
  q[0] = 1.0;  // identity quaternion (w first)
  q[6] = 0.5;
  for (int leg = 0; leg < 4; ++leg) q.segment<3>(7 + 3 * leg) << 0.0, -0.8, 1.6;
  q.segment<3>(7) << 0.0, hip, knee;
  fe::DynamicsTerms d;
  rbt.compute(q, u, tau, d);
  q[6] -= d.p_WF[0].z();
  rbt.compute(q, u, tau, d);
  return d;
}

}  // namespace

TEST(SingularLegFaults, StraightKneeWithTheRealModelIsFlaggedAndDeclaresNoContact) {
  const fm::RobotDescription robot = fm::load_quadruped(fm::embedded_cheetah3_urdf());
  fm::RigidBodyTerms rbt(robot);
  for (const bool straight : {false, true}) {
    SCOPED_TRACE(straight ? "straight FR knee" : "bent FR knee");
    fe::DynamicsTerms dyn = terms_at(rbt, straight ? -0.3 : -0.8, straight ? 0.0 : 1.6);
    EXPECT_NEAR(dyn.p_WF[0].z(), 0.0, 1e-12);
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(dyn.J_leg[0]);
    if (straight) {
      EXPECT_LT(svd.singularValues()[2], 1e-9);  // rank-deficient
    } else {
      EXPECT_GT(svd.singularValues()[2], 0.05);
    }
    // At rest (u = 0: p = 0, C^T u = 0) the joint torques S^T tau = g - D leave a
    // disturbance D: for the bent leg 400 N of upward foot force, for the straight one a
    // large torque the damped solve turns into several hundred newtons, upward.
    Eigen::Vector3d D = dyn.J_leg[0].transpose() * Eigen::Vector3d(0, 0, 400.0);
    if (straight) D = Eigen::Vector3d(0.0, -250.0, -120.0);
    dyn.Stau = dyn.g;
    dyn.Stau.segment<3>(fe::leg_dof_start(0)) -= D;
    fe::Estimator est;  // every leg starts in Swing
    int contact = 0;
    double max_fz = 0;
    for (int k = 0; k < 300; ++k) {
      // FR scheduled in mid-swing all along; the other legs in stance.
      const auto& out = est.update(k * 1e-3, dyn, {false, true, true, true}, {0.5, 0.5, 0.5, 0.5});
      ASSERT_EQ(out.status, fe::UpdateStatus::kOk);
      const fe::LegEstimate& fr = out.legs[0];
      ASSERT_TRUE(fr.f_hat_W.allFinite());
      ASSERT_TRUE(std::isfinite(fr.p_contact));
      EXPECT_EQ(fr.force_valid, !straight);
      max_fz = std::max(max_fz, fr.f_hat_W.z());
      contact += fr.s_hat || fr.mode != fe::LegMode::kSwing;
    }
    EXPECT_GT(max_fz, 100.0);  // the force model alone would say contact either way
    if (straight) {
      EXPECT_EQ(contact, 0);
      EXPECT_LT(est.output().legs[0].p_contact, 0.5);
    } else {
      EXPECT_GT(contact, 200);
    }
  }
}

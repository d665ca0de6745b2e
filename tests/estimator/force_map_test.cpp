// Foot force mapping f = J^-T tau_leg, with the damped solve near singular legs.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>

#include "footfall/estimator/foot_force.hpp"
#include "test_support.hpp"

namespace fe = footfall::estimator;
using fe::testing::leg_jacobian;

TEST(FootForce, WellConditionedLegRecoversTheForceExactly) {
  const fe::FootForceMapper mapper;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> abad(-0.4, 0.4), hip(-1.5, 0.5), knee(0.5, 2.4),
      force(-300.0, 300.0);
  double max_rel = 0.0;
  int n_regularized = 0;
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Matrix3d J = leg_jacobian(abad(rng), hip(rng), knee(rng), i % 2 ? 1.0 : -1.0);
    const Eigen::Vector3d F(force(rng), force(rng), force(rng));
    const fe::FootForce ff = mapper.map(J, J.transpose() * F);
    // sigma_min agrees with an SVD. (Dynamic size: GCC 12 warns about the fixed-size
    // JacobiSVD's storage.)
    const Eigen::MatrixXd J_dyn = J;
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J_dyn);
    const double sv = svd.singularValues()[2];
    ASSERT_NEAR(ff.sigma_min_m, sv, 1e-9);
    ASSERT_EQ(ff.regularized, sv < 0.02);
    if (ff.regularized) {  // foot near the ab/ad axis: a genuine ab/ad singularity
      ++n_regularized;
      continue;
    }
    max_rel = std::max(max_rel, (ff.f_W - F).norm() / F.norm());
  }
  EXPECT_LT(n_regularized, 50);
  std::printf("well-conditioned legs: max relative force error %.3g\n", max_rel);
  EXPECT_LT(max_rel, 1e-14);  // measured 1.1e-15
}

TEST(FootForce, StraightLegIsRegularizedFlaggedAndFinite) {
  const fe::FootForceMapper mapper;  // threshold 0.02 m, damping 0.02 m
  const Eigen::Vector3d F(20.0, -10.0, 150.0);
  for (double knee : {0.0, 1e-12, 1e-6, 1e-3, -1e-3, 0.01}) {
    const Eigen::Matrix3d J = leg_jacobian(0.1, -0.3, knee, 1.0);
    const Eigen::Vector3d tau = J.transpose() * F;
    const fe::FootForce ff = mapper.map(J, tau);
    SCOPED_TRACE("knee " + std::to_string(knee));
    EXPECT_TRUE(ff.regularized);
    EXPECT_LT(ff.sigma_min_m, 0.02);
    ASSERT_TRUE(ff.f_W.allFinite());
    // The damped solve shrinks, never amplifies, and still explains the joint torques up to
    // the damping: |J^T f - tau| <= (mu^2 / sigma_2) |F| with sigma_2 ~ 0.3 m here.
    EXPECT_LE(ff.f_W.norm(), F.norm() * (1 + 1e-12));
    EXPECT_LT((J.transpose() * ff.f_W - tau).norm(), 2e-3 * F.norm());
  }
  // Arbitrary (inconsistent) torques on a singular leg stay bounded too.
  const Eigen::Matrix3d J = leg_jacobian(0.0, 0.0, 0.0, 1.0);
  const fe::FootForce ff = mapper.map(J, Eigen::Vector3d(5.0, -3.0, 7.0));
  EXPECT_TRUE(ff.f_W.allFinite());
  EXPECT_LT(ff.f_W.norm(), 10.0 / 0.02);  // |tau| / damping bound
  // J = 0: no information, zero force.
  const fe::FootForce zero = mapper.map(Eigen::Matrix3d::Zero(), Eigen::Vector3d(1, 2, 3));
  EXPECT_TRUE(zero.regularized);
  EXPECT_EQ(zero.f_W, Eigen::Vector3d::Zero());
}

TEST(FootForce, ContinuousAcrossTheRegularizationThreshold) {
  // Sweep the knee through the threshold; the force estimate of a constant F must not jump.
  const fe::FootForceMapper mapper;
  const Eigen::Vector3d F(0.0, 0.0, 100.0);
  Eigen::Vector3d prev = Eigen::Vector3d::Zero();
  double max_jump = 0.0, knee_at_switch = -1.0;
  bool prev_reg = false;
  for (int i = 0; i <= 4000; ++i) {
    const double knee = 0.2 * (1.0 - i / 4000.0);  // 0.2 rad down to 0
    const Eigen::Matrix3d J = leg_jacobian(0.0, -0.1, knee, 1.0);
    const fe::FootForce ff = mapper.map(J, J.transpose() * F);
    if (i > 0) max_jump = std::max(max_jump, (ff.f_W - prev).norm());
    if (ff.regularized && !prev_reg) knee_at_switch = knee;
    prev = ff.f_W;
    prev_reg = ff.regularized;
  }
  std::printf("knee sweep: regularization starts at knee %.4f rad; max step change %.3g N\n",
              knee_at_switch, max_jump);
  EXPECT_GT(knee_at_switch, 0.0);
  EXPECT_LT(max_jump, 1.0);  // 5e-5 rad steps; measured 0.076 N
}

TEST(FootForce, ParameterValidationNamesParameterAndValue) {
  const auto msg_of = [](const fe::ForceMapParams& p) {
    try {
      fe::FootForceMapper m(p);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(msg_of({0.0, 0.02}).find("parameter force_map.sigma_threshold = 0"), std::string::npos);
  EXPECT_NE(msg_of({0.02, -1.0}).find("parameter force_map.damping_max = -1"), std::string::npos);
  EXPECT_NE(msg_of({std::nan(""), 0.02}).find("= nan"), std::string::npos);
  EXPECT_EQ(msg_of({}), "");
}

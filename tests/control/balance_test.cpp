#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "footfall/control/balance.hpp"
#include "test_legs.hpp"

namespace footfall::control {
namespace {

using testing::standing_input;

struct Sums {
  Eigen::Vector3d f = Eigen::Vector3d::Zero(), m = Eigen::Vector3d::Zero();
};
Sums sums(const BalanceResult& r, const std::array<Eigen::Vector3d, kNumLegs>& p_WF,
          const Eigen::Vector3d& p_WCom) {
  Sums s;
  for (int i = 0; i < kNumLegs; ++i) {
    s.f += r.f_W[i];
    s.m += (p_WF[i] - p_WCom).cross(r.f_W[i]);
  }
  return s;
}

void expect_cones(const BalanceResult& r, const BalanceParams& p) {
  for (int i = 0; i < kNumLegs; ++i) {
    const Eigen::Vector3d& f = r.f_W[i];
    if (f.isZero()) continue;
    EXPECT_GE(f.z(), p.fz_min - 1e-9) << i;
    EXPECT_LE(f.z(), p.fz_max + 1e-9) << i;
    EXPECT_LE(std::abs(f.x()), p.mu * f.z() + 1e-9) << i;
    EXPECT_LE(std::abs(f.y()), p.mu * f.z() + 1e-9) << i;
  }
}

TEST(Balance, StandingWeightSplit) {
  BalanceParams p;
  BalanceController bc(p);
  const ControllerInput in = standing_input();
  const Eigen::Vector3d p_WCom = in.trunk.p_WB + p.p_BCom;
  BalanceTarget target;
  target.p_WCom_des = p_WCom;
  const BalanceResult& r = bc.update(in.trunk, target, in.p_WF, {true, true, true, true});
  ASSERT_EQ(r.status, QpStatus::kOptimal);
  const Sums s = sums(r, in.p_WF, p_WCom);
  const double mg = p.mass * p.gravity;
  std::printf("sum f = (%.3e, %.3e, %.6f) N vs m g %.6f; |moment| %.2e N m; fz = %.3f %.3f %.3f %.3f\n",
              s.f.x(), s.f.y(), s.f.z(), mg, s.m.norm(), r.f_W[0].z(), r.f_W[1].z(),
              r.f_W[2].z(), r.f_W[3].z());
  EXPECT_NEAR(s.f.z(), mg, 1e-3 * mg);
  EXPECT_LT(s.f.head<2>().norm(), 1e-3);  // the regularization's residual (measured 1.3e-4 N)
  EXPECT_LT(s.m.norm(), 1e-3);
  // Lever rule front/hind (the feet sit 1.7 mm behind the hips in this pose); left = right.
  const double front = mg * (p_WCom.x() - in.p_WF[2].x()) / (in.p_WF[0].x() - in.p_WF[2].x());
  EXPECT_NEAR(r.f_W[0].z(), front / 2, 1e-3 * mg);
  EXPECT_NEAR(r.f_W[1].z(), front / 2, 1e-3 * mg);
  EXPECT_NEAR(r.f_W[2].z(), (mg - front) / 2, 1e-3 * mg);
  EXPECT_NEAR(r.f_W[0].z(), r.f_W[1].z(), 1e-6);
  expect_cones(r, p);
}

TEST(Balance, PerFootUpperBoundUnloadsThatFoot) {
  // Unloading before a lift-off: foot 0's normal force capped at 20 N (unbounded it carries
  // 111 N, StandingWeightSplit), foot 3's bound at 1 N is clamped up to fz_min. The other feet
  // take the rest: the vertical force sum still equals m g within the weighted-LS trade-off.
  BalanceParams p;
  BalanceController bc(p);
  const ControllerInput in = standing_input();
  const Eigen::Vector3d p_WCom = in.trunk.p_WB + p.p_BCom;
  BalanceTarget target;
  target.p_WCom_des = p_WCom;
  const std::array<double, kNumLegs> upper{20.0, p.fz_max, p.fz_max, 1.0};
  const BalanceResult& r = bc.update(in.trunk, target, in.p_WF, {true, true, true, true}, upper);
  ASSERT_EQ(r.status, QpStatus::kOptimal);
  EXPECT_LE(r.f_W[0].z(), 20.0 + 1e-9);
  EXPECT_NEAR(r.f_W[3].z(), p.fz_min, 1e-6);
  const Sums s = sums(r, in.p_WF, p_WCom);
  const double mg = p.mass * p.gravity;
  EXPECT_NEAR(s.f.z(), mg, 2e-2 * mg);  // the moment balance is traded off (weighted LS)
  expect_cones(r, p);
  // The all-fz_max bound is the plain update (same solution, bit for bit).
  BalanceController a(p), b(p);
  std::array<double, kNumLegs> none;
  none.fill(p.fz_max);
  const BalanceResult ra = a.update(in.trunk, target, in.p_WF, {true, true, true, true});
  const BalanceResult rb = b.update(in.trunk, target, in.p_WF, {true, true, true, true}, none);
  for (int i = 0; i < kNumLegs; ++i) EXPECT_EQ(ra.f_W[i], rb.f_W[i]);
}

TEST(Balance, PerFootLowerBoundLoadsThatFoot) {
  // A stance foot's minimum load (locomotion.hpp, stance_fz_min): foot 0 must carry at least
  // 200 N although the unbounded split gives it 111 N (StandingWeightSplit), so the bound is
  // active and the QP puts it exactly there; foot 3's lower bound 50 N above its upper bound
  // 20 N is clamped to the upper bound (the QP stays feasible), which is then active too
  // (unbounded: 111 N). The vertical sum stays m g within the weighted-LS trade-off.
  BalanceParams p;
  BalanceController bc(p);
  const ControllerInput in = standing_input();
  const Eigen::Vector3d p_WCom = in.trunk.p_WB + p.p_BCom;
  BalanceTarget target;
  target.p_WCom_des = p_WCom;
  const std::array<double, kNumLegs> upper{p.fz_max, p.fz_max, p.fz_max, 20.0};
  const std::array<double, kNumLegs> lower{200.0, p.fz_min, 0.0, 50.0};
  const BalanceResult& r =
      bc.update(in.trunk, target, in.p_WF, {true, true, true, true}, upper, lower);
  ASSERT_EQ(r.status, QpStatus::kOptimal);
  EXPECT_NEAR(r.f_W[0].z(), 200.0, 1e-6);
  EXPECT_NEAR(r.f_W[3].z(), 20.0, 1e-6);
  const Sums s = sums(r, in.p_WF, p_WCom);
  const double mg = p.mass * p.gravity;
  EXPECT_NEAR(s.f.z(), mg, 2e-2 * mg);
  expect_cones(r, p);
  // The all-fz_min lower bound is the upper-bound-only update (same solution, bit for bit).
  BalanceController a(p), b(p);
  std::array<double, kNumLegs> floor;
  floor.fill(p.fz_min);
  const BalanceResult ra = a.update(in.trunk, target, in.p_WF, {true, true, true, true}, upper);
  const BalanceResult rb =
      b.update(in.trunk, target, in.p_WF, {true, true, true, true}, upper, floor);
  for (int i = 0; i < kNumLegs; ++i) EXPECT_EQ(ra.f_W[i], rb.f_W[i]);
}

TEST(Balance, ShiftedComLoadsTheNearerLegs) {
  BalanceParams p;
  p.p_BCom = Eigen::Vector3d(0.06, 0, -0.04);  // COM 6 cm forward
  BalanceController bc(p);
  const ControllerInput in = standing_input();
  const Eigen::Vector3d p_WCom = in.trunk.p_WB + p.p_BCom;
  BalanceTarget target;
  target.p_WCom_des = p_WCom;
  const BalanceResult& r = bc.update(in.trunk, target, in.p_WF, {true, true, true, true});
  const double mg = p.mass * p.gravity;
  // Lever rule between front feet (x = 0.3 + 0.0) and hind feet (x = -0.3).
  const double x_front = in.p_WF[0].x(), x_hind = in.p_WF[2].x();
  const double front = mg * (p_WCom.x() - x_hind) / (x_front - x_hind);
  EXPECT_NEAR(r.f_W[0].z() + r.f_W[1].z(), front, 2e-3 * mg);
  EXPECT_NEAR(r.f_W[2].z() + r.f_W[3].z(), mg - front, 2e-3 * mg);
  EXPECT_LT(sums(r, in.p_WF, p_WCom).m.norm(), 0.05);
}

TEST(Balance, DiagonalPairCarriesTheWeight) {
  BalanceParams p;
  BalanceController bc(p);
  const ControllerInput in = standing_input();
  const Eigen::Vector3d p_WCom = in.trunk.p_WB + p.p_BCom;
  BalanceTarget target;
  target.p_WCom_des = p_WCom;
  const BalanceResult& r = bc.update(in.trunk, target, in.p_WF, {true, false, false, true});
  const double mg = p.mass * p.gravity;
  const Sums s = sums(r, in.p_WF, p_WCom);
  EXPECT_NEAR(s.f.z(), mg, 1e-3 * mg);
  // The COM is 1.5 mm off the support diagonal; the weighted fit leaves a small residual
  // moment (measured 0.098 N m, against m g x 0.3 m = 133 N m).
  EXPECT_LT(s.m.norm(), 0.5);
  EXPECT_TRUE(r.f_W[1].isZero());
  EXPECT_TRUE(r.f_W[2].isZero());
  EXPECT_NEAR(r.f_W[0].z(), mg / 2, 5e-3 * mg);
  expect_cones(r, p);
}

TEST(Balance, FrictionPyramidLimitsLateralPush) {
  BalanceParams p;
  p.mu = 0.3;
  BalanceController bc(p);
  const ControllerInput in = standing_input();
  BalanceTarget target;
  target.p_WCom_des = in.trunk.p_WB + p.p_BCom;
  target.v_W_des = Eigen::Vector3d(5.0, -4.0, 0.0);  // demands far more than mu m g sideways
  const BalanceResult& r = bc.update(in.trunk, target, in.p_WF, {true, true, true, true});
  ASSERT_EQ(r.status, QpStatus::kOptimal);
  expect_cones(r, p);
  const Sums s = sums(r, in.p_WF, target.p_WCom_des);
  EXPECT_GT(s.f.x(), 0.2 * s.f.z());  // pushes as hard as the cone lets it
  EXPECT_LT(s.f.y(), -0.2 * s.f.z());
}

TEST(Balance, NeverNanAndFallbacks) {
  BalanceParams p;
  BalanceController bc(p);
  ControllerInput in = standing_input();
  BalanceTarget target;
  target.p_WCom_des = in.trunk.p_WB;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < 500; ++k) {
    TrunkState t = in.trunk;
    t.quat_WB = Eigen::Quaterniond(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng) + 1.5).normalized());
    t.v_WB = 10 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    t.w_WB = 20 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    std::array<bool, kNumLegs> use{};
    for (auto& b : use) b = u(rng) > 0;
    const BalanceResult& r = bc.update(t, target, in.p_WF, use);
    for (const auto& f : r.f_W) EXPECT_TRUE(f.allFinite());
    EXPECT_FALSE(r.fallback);
    expect_cones(r, p);
  }
  // Non-finite input: zero forces, flagged.
  TrunkState bad = in.trunk;
  bad.v_WB.x() = std::numeric_limits<double>::quiet_NaN();
  const BalanceResult& r = bc.update(bad, target, in.p_WF, {true, true, true, true});
  EXPECT_TRUE(r.fallback);
  EXPECT_EQ(r.status, QpStatus::kInvalidInput);
  for (const auto& f : r.f_W) EXPECT_TRUE(f.isZero());
  // No legs: no forces, no failure.
  const BalanceResult& r0 = bc.update(in.trunk, target, in.p_WF, {false, false, false, false});
  EXPECT_EQ(r0.num_feet, 0);
  EXPECT_FALSE(r0.fallback);
}

TEST(Balance, ValidationNamesTheParameter) {
  BalanceParams p;
  p.mu = 0;
  EXPECT_THROW(BalanceController{p}, std::invalid_argument);
  p = {};
  p.fz_max = 1.0;
  try {
    p.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("fz_max"), std::string::npos);
  }
}

}  // namespace
}  // namespace footfall::control

// Fault handling inside the estimator: bursts of non-finite samples (refused, state held, the
// observer re-anchored after the gap, the FSM clock semantics), and a singular leg (the force
// estimate flagged, finite, and dropped from the fusion so that no contact is declared from
// it).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "footfall/estimator/estimator.hpp"
#include "test_support.hpp"

namespace fe = footfall::estimator;
using fe::testing::FakeQuadruped;

namespace {

constexpr double kDt = 1e-3;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Tick {
  double t;
  fe::DynamicsTerms dyn;
  std::array<bool, 4> s_phi;
  std::array<double, 4> phi;
};

// Leg 0 swings on [0, 300) and stands on [300, 600), with 150 N of ground force from tick
// `contact_from` of each cycle (330: a late contact; >= 600: none); the other legs stand with
// 120 N. Torques wiggle so tau_d keeps moving.
std::vector<Tick> stream(int ticks, int contact_from = 330) {
  FakeQuadruped robot(kDt);
  std::vector<Tick> out;
  for (int k = 0; k < ticks; ++k) {
    const int c = k % 600;
    Eigen::VectorXd Stau = Eigen::VectorXd::Zero(18);
    for (int j = 6; j < 18; ++j) Stau[j] = 3.0 * std::sin(0.02 * k + j);
    std::array<Eigen::Vector3d, 4> f{};
    for (int i = 1; i < 4; ++i) f[i] = Eigen::Vector3d(0, 0, 120);
    f[0] = c >= contact_from ? Eigen::Vector3d(0, 0, 150) : Eigen::Vector3d::Zero();
    Tick s;
    s.t = k * kDt;
    s.dyn = robot.step(Stau, f);
    s.dyn.p_WF[0].z() = c >= contact_from ? 0.0 : 0.05;
    s.s_phi = {c >= 300, true, true, true};
    s.phi = {c >= 300 ? (c - 300) / 300.0 : c / 300.0, 0.5, 0.5, 0.5};
    out.push_back(s);
  }
  return out;
}

fe::EstimatorParams standing() {
  fe::EstimatorParams p;
  p.fsm.start_in_stance = true;
  return p;
}

}  // namespace

// A burst of N non-finite samples in place of real ones (a gap): every one is refused, the
// state does not move (the snapshot changes only in the status and the refusal counter), no
// FSM transition is made; the first good sample bridges the gap, and from there the
// difference to a fault-free estimator decays with the observer's pole.
TEST(EstimatorFaults, NanBurstIsRefusedStateHeldAndTheGapBridged) {
  for (const fe::ObserverKind kind :
       {fe::ObserverKind::kContinuous, fe::ObserverKind::kDiscrete, fe::ObserverKind::kIntegral}) {
    SCOPED_TRACE(std::string(fe::observer_kind_name(kind)));
    fe::EstimatorParams params = standing();
    params.observer.kind = kind;
    const auto ticks = stream(900);
    fe::Estimator clean(params), dirty(params);
    constexpr int kBurstStart = 320, kBurstLen = 25;  // across leg 0's late touchdown (330)
    Eigen::VectorXd held;
    std::vector<double> snap_before;
    std::uint64_t log_total_before = 0;
    double e0 = 0;
    for (int k = 0; k < 900; ++k) {
      const Tick& s = ticks[k];
      clean.update(s.t, s.dyn, s.s_phi, s.phi);
      if (k >= kBurstStart && k < kBurstStart + kBurstLen) {
        if (k == kBurstStart) {
          held = dirty.output().tau_d;
          snap_before = dirty.serialize();
          log_total_before = dirty.transitions().total();
        }
        Tick bad = s;
        // Alternate what is corrupted: momentum, torque, a Jacobian entry, a foot height.
        switch (k % 4) {
          case 0: bad.dyn.p[3 + k % 15] = kNaN; break;
          case 1: bad.dyn.Stau[6 + k % 12] = std::numeric_limits<double>::infinity(); break;
          case 2: bad.dyn.J_leg[k % 4](1, 2) = kNaN; break;
          default: bad.dyn.p_WF[k % 4].z() = -std::numeric_limits<double>::infinity(); break;
        }
        const auto& out = dirty.update(bad.t, bad.dyn, bad.s_phi, bad.phi);
        ASSERT_EQ(out.status, fe::UpdateStatus::kRejectedNonFinite) << k;
        EXPECT_EQ(out.time_s, (kBurstStart - 1) * kDt);
        EXPECT_EQ(out.tau_d, held);
        const std::vector<double> now = dirty.serialize();
        ASSERT_EQ(now.size(), snap_before.size());
        std::size_t n_diff = 0;
        for (std::size_t j = 0; j < now.size(); ++j) n_diff += now[j] != snap_before[j];
        EXPECT_LE(n_diff, 2u) << "tick " << k;  // status (once) and the refusal counter
        EXPECT_EQ(dirty.transitions().total(), log_total_before);
        continue;
      }
      const auto& out = dirty.update(s.t, s.dyn, s.s_phi, s.phi);
      ASSERT_EQ(out.status, fe::UpdateStatus::kOk);
      const double e = (out.tau_d - clean.output().tau_d).norm();
      if (k == kBurstStart + kBurstLen) {
        EXPECT_TRUE(out.resynced);
        EXPECT_EQ(out.resyncs, 1u);
        // The gap is bridged: the momentum change over the real 26 ms, filtered with
        // pole^26. What is left of the difference to the fault-free estimator comes from the
        // 150 N step inside the gap (the gap's average vs the filter's step response: about
        // 35 N here) and the torques' variation: about a quarter of what holding tau_d would
        // leave.
        e0 = e;
        const double held_err = (clean.output().tau_d - held).norm();
        std::printf("%s: after the gap |tau_d - fault-free| = %.3f (holding tau_d: %.3f)\n",
                    std::string(fe::observer_kind_name(kind)).c_str(), e0, held_err);
        EXPECT_LT(e0, 0.35 * held_err);
        EXPECT_LT(std::abs(out.tau_d[5] - clean.output().tau_d[5]), 0.3 * 150.0);
        // No FSM transition was stamped inside the burst.
        for (int i = 0; i < dirty.transitions().size(); ++i) {
          const double tt = dirty.transitions()[i].time_s;
          EXPECT_FALSE(tt > (kBurstStart - 0.5) * kDt && tt < (kBurstStart + kBurstLen - 0.5) * kDt)
              << tt;
        }
      } else if (k > kBurstStart + kBurstLen) {
        EXPECT_FALSE(out.resynced);
        // Same inputs from here on: the difference decays like pole^j (linear recursion).
        const int j = k - (kBurstStart + kBurstLen);
        const double pole = clean.observer().pole();
        EXPECT_LE(e, e0 * std::pow(pole, j) * (1 + 1e-6) + 1e-9) << "j = " << j;
      }
    }
    EXPECT_EQ(dirty.output().rejected, static_cast<std::uint64_t>(kBurstLen));
    // Far after the burst the detection agrees with the fault-free estimator again.
    for (int i = 0; i < 4; ++i) {
      EXPECT_EQ(dirty.output().legs[i].s_hat, clean.output().legs[i].s_hat);
      EXPECT_EQ(dirty.output().legs[i].mode, clean.output().legs[i].mode);
    }
  }
}

// bridge(m) is the filter's exact response over m intervals when the disturbance and the
// generalized force are constant: the same tau_d as m single updates (discrete and integral
// kinds, whose recursion filters d itself; the continuous kind filters kappa-weighted pdot).
TEST(EstimatorFaults, BridgeEqualsSingleUpdatesForConstantInputs) {
  for (const fe::ObserverKind kind : {fe::ObserverKind::kDiscrete, fe::ObserverKind::kIntegral}) {
    fe::ObserverParams op;
    op.kind = kind;
    FakeQuadruped robot(kDt);
    Eigen::VectorXd Stau = Eigen::VectorXd::LinSpaced(18, -20.0, 35.0);
    std::array<Eigen::Vector3d, 4> f{};
    for (int i = 0; i < 4; ++i) f[i] = Eigen::Vector3d(5.0 * i, -3.0, 90.0 + 10 * i);
    fe::MomentumObserver a(op, 18), b(op, 18);
    for (int k = 0; k < 50; ++k) {
      const auto& d = robot.step(Stau, f);
      a.update(d.p, d.CTu, d.g, d.Stau);
      b.update(d.p, d.CTu, d.g, d.Stau);
    }
    for (const int m : {2, 7, 30}) {
      fe::DynamicsTerms d;
      for (int j = 0; j < m; ++j) {
        d = robot.step(Stau, f);
        a.update(d.p, d.CTu, d.g, d.Stau);
      }
      b.bridge(d.p, d.CTu, d.g, d.Stau, m);
      EXPECT_LT((a.tau_d() - b.tau_d()).norm(), 1e-8 * (1 + a.tau_d().norm()))
          << fe::observer_kind_name(kind) << " m = " << m;
      // And they continue alike.
      d = robot.step(Stau, f);
      a.update(d.p, d.CTu, d.g, d.Stau);
      b.update(d.p, d.CTu, d.g, d.Stau);
      EXPECT_LT((a.tau_d() - b.tau_d()).norm(), 1e-8 * (1 + a.tau_d().norm()));
    }
  }
}

// An extra refused sample (not a gap: the next good one is one dt after the last accepted)
// is not a gap; a sample that never arrives is.
TEST(EstimatorFaults, OnlyARealGapIsBridged) {
  const auto ticks = stream(50);
  fe::Estimator a(standing()), b(standing());
  for (int k = 0; k < 50; ++k) {
    const Tick& s = ticks[k];
    if (k == 20) {
      Tick bad = s;
      bad.dyn.p[0] = kNaN;
      EXPECT_EQ(a.update(bad.t, bad.dyn, bad.s_phi, bad.phi).status,
                fe::UpdateStatus::kRejectedNonFinite);
    }
    EXPECT_FALSE(a.update(s.t, s.dyn, s.s_phi, s.phi).resynced);
    if (k == 30) continue;  // b never sees sample 30
    EXPECT_EQ(b.update(s.t, s.dyn, s.s_phi, s.phi).resynced, k == 31) << k;
  }
  EXPECT_EQ(a.output().resyncs, 0u);
  EXPECT_EQ(b.output().resyncs, 1u);
}

// The FSM clock keeps running through a burst, but only accepted samples tick the FSM: a
// late-contact search that runs out during the burst goes to ContactTimeout on the first good
// sample, with that sample's time, and not before.
TEST(EstimatorFaults, FsmTimesOutOnTheFirstGoodSampleAfterALongBurst) {
  fe::EstimatorParams params = standing();
  params.fsm.search_timeout_s = 0.05;
  const auto ticks = stream(420, /*contact_from=*/1000);  // leg 0 never finds the ground
  fe::Estimator est(params);
  // Leg 0: stance scheduled from 300, contact only from 330: LateContact from 300.
  constexpr int kBurstStart = 305, kBurstEnd = 370;  // 65 ms > 50 ms timeout
  for (int k = 0; k < 420; ++k) {
    Tick s = ticks[k];
    if (k >= kBurstStart && k < kBurstEnd) s.phi[0] = kNaN;
    const auto& out = est.update(s.t, s.dyn, s.s_phi, s.phi);
    if (k == kBurstStart - 1) {
      ASSERT_EQ(out.legs[0].mode, fe::LegMode::kLateContact);
    }
    if (k >= kBurstStart && k < kBurstEnd) {
      ASSERT_EQ(out.status, fe::UpdateStatus::kRejectedNonFinite);
      EXPECT_EQ(out.legs[0].mode, fe::LegMode::kLateContact);  // held
    }
    if (k == kBurstEnd) {
      ASSERT_EQ(out.status, fe::UpdateStatus::kOk);
      EXPECT_EQ(out.legs[0].mode, fe::LegMode::kContactTimeout);
    }
  }
  bool found = false;
  for (int i = 0; i < est.transitions().size(); ++i) {
    const auto& tr = est.transitions()[i];
    if (tr.leg == 0 && tr.to == fe::LegMode::kContactTimeout) {
      EXPECT_EQ(tr.time_s, kBurstEnd * kDt);
      found = true;
    }
  }
  EXPECT_TRUE(found);
}

// ---------------------------------------------------------------------------------------------
// Singular leg

TEST(EstimatorFaults, StraightKneeForceIsFiniteAndFlagged) {
  const fe::FootForceMapper map;
  for (const double knee : {0.0, 1e-12, 1e-6, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.6}) {
    for (const double hip : {0.0, -0.8, 0.6}) {
      const Eigen::Matrix3d J = fe::testing::leg_jacobian(0.05, hip, knee, -1.0);
      const Eigen::Vector3d tau(40.0, -900.0, 700.0);  // a huge disturbance
      const fe::FootForce f = map.map(J, tau);
      ASSERT_TRUE(f.f_W.allFinite()) << knee;
      ASSERT_TRUE(std::isfinite(f.sigma_min_m));
      EXPECT_EQ(f.valid, f.sigma_min_m >= map.params().sigma_valid_m) << knee;
      if (knee == 0.0) {
        EXPECT_LT(f.sigma_min_m, 1e-6);
        EXPECT_FALSE(f.valid);
        EXPECT_TRUE(f.regularized);
      }
      if (knee >= 0.1) {
        EXPECT_TRUE(f.valid) << knee;
      }
    }
  }
  // The singular value where the flag turns: 0.01 m is a knee of about 3.4 degrees here.
  const Eigen::Matrix3d J_edge = fe::testing::leg_jacobian(0.0, -0.8, 0.059, -1.0);
  EXPECT_NEAR(map.map(J_edge, Eigen::Vector3d::Zero()).sigma_min_m, 0.01, 0.002);
}

TEST(EstimatorFaults, FusionWithoutForceIgnoresTheForce) {
  const fe::ContactFusion fusion;
  for (const double fz : {-1e6, 0.0, 40.0, 1e6}) {
    const auto p = fusion.evaluate(false, 0.5, 0.0, fz, /*force_valid=*/false);
    EXPECT_DOUBLE_EQ(p.fused, fusion.fuse_without_force(p.phase, p.height));
  }
  const auto a = fusion.evaluate(false, 0.5, 0.0, 1e6, false);
  const auto b = fusion.evaluate(false, 0.5, 0.0, -1e6, false);
  EXPECT_EQ(a.fused, b.fused);
  EXPECT_GT(a.force, 0.99);  // the force model is still evaluated and reported
  // The weights: var_w 0.998, var_v1 0.841 -> 0.457 / 0.543.
  EXPECT_NEAR(fusion.fuse_without_force(1.0, 0.0), 0.841 / (0.998 + 0.841), 1e-12);
}

// A straight-knee leg in swing, foot at ground height, with a big disturbance on its joints:
// with a bent knee the same disturbance is read as a large vertical force and the leg is
// declared in (early) contact; with the knee straight the force is flagged, stays finite, is
// dropped from the fusion, and no contact is declared.
TEST(EstimatorFaults, SingularLegDeclaresNoContactFromTheForceModel) {
  for (const bool straight : {false, true}) {
    SCOPED_TRACE(straight ? "straight knee" : "bent knee");
    fe::EstimatorParams params;  // legs start in Swing
    fe::Estimator est(params);
    fe::DynamicsTerms dyn = FakeQuadruped().terms();
    dyn.p.setZero();
    dyn.g.setZero();
    dyn.J_leg[0] = fe::testing::leg_jacobian(0.05, -0.8, straight ? 0.0 : 1.6, -1.0);
    for (int i = 0; i < 4; ++i) dyn.p_WF[i].z() = -0.02;  // at the ground: height model 0.52
    // Torques that the momentum does not follow (p = 0, C = g = 0): tau_d -> -Stau on leg
    // 0's joints. Bent knee: J^T f for f = 400 N up. Straight knee: a disturbance that the
    // damped solve reads as several hundred newtons, mostly upward.
    Eigen::Vector3d tau_leg = dyn.J_leg[0].transpose() * Eigen::Vector3d(0, 0, 400.0);
    if (straight) tau_leg = Eigen::Vector3d(0.0, -300.0, -120.0);
    dyn.Stau.setZero();
    dyn.Stau.segment<3>(fe::leg_dof_start(0)) = -tau_leg;
    int early = 0, s_hat_on = 0;
    double max_f = 0, max_p = 0;
    for (int k = 0; k < 400; ++k) {
      // Scheduled swing for leg 0 the whole time, mid-swing (phase prior ~0).
      const auto& out = est.update(k * kDt, dyn, {false, false, false, false}, {0.5, 0.5, 0.5, 0.5});
      ASSERT_EQ(out.status, fe::UpdateStatus::kOk);
      const fe::LegEstimate& l = out.legs[0];
      ASSERT_TRUE(l.f_hat_W.allFinite());
      ASSERT_TRUE(std::isfinite(l.p_contact) && std::isfinite(l.p_force));
      max_f = std::max(max_f, l.f_hat_W.norm());
      max_p = std::max(max_p, l.p_contact);
      EXPECT_EQ(l.force_valid, !straight);
      if (straight && k == 399) {
        // The force model alone says contact, and fused it would be declared: the flag is
        // what keeps it out.
        EXPECT_GT(l.f_hat_W.z(), 100.0);
        EXPECT_GT(l.p_force, 0.99);
        EXPECT_GT(est.fusion().fuse(l.p_phase, l.p_height, l.p_force), params.hysteresis.on_level);
        EXPECT_EQ(l.p_contact, est.fusion().fuse_without_force(l.p_phase, l.p_height));
      }
      early += l.mode == fe::LegMode::kEarlyContact || l.mode == fe::LegMode::kStance;
      s_hat_on += l.s_hat;
    }
    EXPECT_GT(max_f, 100.0);  // the disturbance is big either way
    if (straight) {
      EXPECT_EQ(s_hat_on, 0);
      EXPECT_EQ(early, 0);
      EXPECT_LT(max_p, params.hysteresis.on_level);
      EXPECT_EQ(est.output().legs[0].mode, fe::LegMode::kSwing);
    } else {
      EXPECT_GT(s_hat_on, 300);
      EXPECT_GT(early, 300);
    }
  }
}

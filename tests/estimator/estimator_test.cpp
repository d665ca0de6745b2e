// The whole estimator tick: observer -> foot forces -> fusion -> hysteresis -> FSM, plus
// input refusal, snapshots and independence of instances.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "footfall/estimator/estimator.hpp"
#include "test_support.hpp"

namespace fe = footfall::estimator;
using fe::testing::FakeQuadruped;

namespace {

constexpr double kDt = 1e-3;

// Bitwise equality of two outputs (no NaN can occur in accepted outputs).
void expect_same(const fe::EstimatorOutput& a, const fe::EstimatorOutput& b) {
  ASSERT_EQ(a.status, b.status);
  ASSERT_EQ(a.time_s, b.time_s);
  ASSERT_EQ(a.tau_d, b.tau_d);
  ASSERT_EQ(a.transitions, b.transitions);
  ASSERT_EQ(a.accepted, b.accepted);
  for (int i = 0; i < fe::kNumLegs; ++i) {
    const fe::LegEstimate &x = a.legs[i], &y = b.legs[i];
    ASSERT_EQ(x.f_hat_W, y.f_hat_W);
    ASSERT_EQ(x.sigma_min_J_m, y.sigma_min_J_m);
    ASSERT_EQ(x.force_regularized, y.force_regularized);
    ASSERT_EQ(x.p_phase, y.p_phase);
    ASSERT_EQ(x.p_height, y.p_height);
    ASSERT_EQ(x.p_force, y.p_force);
    ASSERT_EQ(x.p_contact, y.p_contact);
    ASSERT_EQ(x.s_hat, y.s_hat);
    ASSERT_EQ(x.mode, y.mode);
    ASSERT_EQ(x.hold_foot, y.hold_foot);
    ASSERT_EQ(x.balance_available, y.balance_available);
    ASSERT_EQ(x.extend_to_ground, y.extend_to_ground);
  }
}

// A scripted sample stream: leg 0 swings on ticks [0, 300) and stands on [300, 600) (then
// repeats), the ground pushes on it with 150 N from tick 260 (40 ms early) until the
// scheduled lift-off; legs 1-3 stand throughout with 120 N each. Torques wiggle.
struct Sample {
  double t;
  fe::DynamicsTerms dyn;
  std::array<bool, 4> s_phi;
  std::array<double, 4> phi;
};

std::vector<Sample> early_contact_stream(int ticks) {
  FakeQuadruped robot(kDt);
  std::vector<Sample> out;
  for (int k = 0; k < ticks; ++k) {
    const int c = k % 600;
    const bool stance0 = c >= 300;
    std::array<Eigen::Vector3d, 4> f_W;
    f_W[0] = (c >= 260) ? Eigen::Vector3d(5.0, 0.0, 150.0) : Eigen::Vector3d::Zero();
    for (int i = 1; i < 4; ++i) f_W[i] = Eigen::Vector3d(0.0, 0.0, 120.0);
    Eigen::VectorXd Stau(18);
    for (int j = 0; j < 18; ++j) Stau[j] = 3.0 * std::sin(0.02 * k + j);
    Sample s;
    s.t = k * kDt;
    s.dyn = k == 0 ? robot.terms() : robot.step(Stau, f_W);
    s.s_phi = {stance0, true, true, true};
    s.phi = {stance0 ? (c - 300) / 300.0 : c / 300.0, 0.5, 0.5, 0.5};
    out.push_back(s);
  }
  return out;
}

fe::EstimatorParams standing_params() {
  fe::EstimatorParams p;
  p.fsm.start_in_stance = true;
  return p;
}

}  // namespace

TEST(Estimator, FootForceStepThroughThePipelineFollowsOneMinusGammaPowerK) {
  fe::Estimator est;
  FakeQuadruped robot(kDt);
  const Eigen::Vector3d F(12.0, -7.0, 90.0);
  const int k0 = 100;  // first sample whose interval carries F on foot 0
  const double gamma = est.observer().gamma();
  double max_err = 0.0, max_other = 0.0;
  for (int k = 0; k < 400; ++k) {
    Eigen::VectorXd Stau(18);
    for (int j = 0; j < 18; ++j) Stau[j] = 2.0 * std::cos(0.03 * k + 0.5 * j);
    std::array<Eigen::Vector3d, 4> f_W{};
    for (auto& f : f_W) f.setZero();
    if (k >= k0) f_W[0] = F;
    const fe::DynamicsTerms& dyn = k == 0 ? robot.terms() : robot.step(Stau, f_W);
    const auto& out = est.update(k * kDt, dyn, {false, false, false, false}, {0.5, 0.5, 0.5, 0.5});
    ASSERT_EQ(out.status, fe::UpdateStatus::kOk);
    const Eigen::Vector3d expected = k < k0 ? Eigen::Vector3d::Zero()
                                            : Eigen::Vector3d(F * (1.0 - std::pow(gamma, k - k0 + 1)));
    max_err = std::max(max_err, (out.legs[0].f_hat_W - expected).cwiseAbs().maxCoeff());
    for (int i = 1; i < 4; ++i) max_other = std::max(max_other, out.legs[i].f_hat_W.cwiseAbs().maxCoeff());
  }
  std::printf("foot-force step: max error %.3g N on the loaded foot, %.3g N on the others\n",
              max_err, max_other);
  EXPECT_LT(max_err, 6e-12);  // measured 6.1e-13
  EXPECT_LT(max_other, 3e-13);  // measured 2.9e-14
}

TEST(Estimator, DetectsEarlyTouchdownHoldsThenBalancesAndLiftsOffOnSchedule) {
  const auto stream = early_contact_stream(1200);
  fe::Estimator est(standing_params());
  int early_at = -1, stance_at = -1, swing_at = -1, s_hat_off_at = -1;
  for (int k = 0; k < 700; ++k) {
    const Sample& s = stream[k];
    const auto& out = est.update(s.t, s.dyn, s.s_phi, s.phi);
    ASSERT_EQ(out.status, fe::UpdateStatus::kOk);
    for (const auto& leg : out.legs) {
      ASSERT_GE(leg.p_contact, 0.0);
      ASSERT_LE(leg.p_contact, 1.0);
    }
    const fe::LegMode m = out.legs[0].mode;
    if (m == fe::LegMode::kEarlyContact && early_at < 0) early_at = k;
    if (m == fe::LegMode::kStance && early_at >= 0 && stance_at < 0) stance_at = k;
    if (k >= 600 && m == fe::LegMode::kSwing && swing_at < 0) swing_at = k;
    if (k >= 600 && !out.legs[0].s_hat && s_hat_off_at < 0) s_hat_off_at = k;
    if (k > 100 && k < 600) {
      for (int i = 1; i < 4; ++i) ASSERT_EQ(out.legs[i].mode, fe::LegMode::kStance) << k;
    }
  }
  std::printf("early touchdown at tick 260: EarlyContact at %d, Stance at %d; lift-off at 600: "
              "Swing at %d, s_hat off at %d\n", early_at, stance_at, swing_at, s_hat_off_at);
  // Detection needs f_z ~ 44 N, reached ~4 ticks into the 150 N step (tau = 10.6 ms).
  EXPECT_GE(early_at, 261);
  EXPECT_LE(early_at, 266);
  EXPECT_EQ(stance_at, early_at + 10);  // t_delay = 10 ms
  EXPECT_EQ(swing_at, 600);
  // Lift-off needs P(c) <= 0.4, i.e. f_z < 36 N: ~15 ticks into the 150 N decay.
  EXPECT_GE(s_hat_off_at, 610);
  EXPECT_LE(s_hat_off_at, 618);
  // The log holds leg 0's three transitions with their times.
  int n0 = 0;
  for (int i = 0; i < est.transitions().size(); ++i) {
    const auto& tr = est.transitions()[i];
    if (tr.leg != 0) continue;
    ++n0;
    if (tr.to == fe::LegMode::kEarlyContact) {
      EXPECT_EQ(tr.time_s, early_at * kDt);
    }
  }
  EXPECT_GE(n0, 3);
}

TEST(Estimator, NonFiniteInputsAreRefusedWithoutTouchingTheState) {
  const auto stream = early_contact_stream(500);
  fe::Estimator clean(standing_params()), dirty(standing_params());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  // Each corruption is inserted as an extra sample before tick k.
  const std::vector<std::pair<int, std::function<void(Sample&)>>> corruptions{
      {50, [&](Sample& s) { s.dyn.p[7] = nan; }},
      {120, [&](Sample& s) { s.dyn.CTu[0] = inf; }},
      {200, [&](Sample& s) { s.dyn.g[3] = -inf; }},
      {262, [&](Sample& s) { s.dyn.Stau[10] = nan; }},  // right at the early contact
      {270, [&](Sample& s) { s.dyn.J_leg[2](1, 1) = nan; }},
      {300, [&](Sample& s) { s.dyn.p_WF[1].z() = inf; }},
      {350, [&](Sample& s) { s.phi[3] = nan; }},
      {400, [&](Sample& s) { s.t = nan; }},
  };
  std::size_t next = 0;
  for (int k = 0; k < 500; ++k) {
    if (next < corruptions.size() && corruptions[next].first == k) {
      Sample bad = stream[k];
      corruptions[next].second(bad);
      const fe::EstimatorOutput before = dirty.output();
      const std::vector<double> state_before = dirty.serialize();
      const auto& out = dirty.update(bad.t, bad.dyn, bad.s_phi, bad.phi);
      EXPECT_EQ(out.status, fe::UpdateStatus::kRejectedNonFinite) << "tick " << k;
      EXPECT_EQ(out.rejected, next + 1);
      // Everything but the status and the refusal counter is as before.
      fe::EstimatorOutput cmp = out;
      cmp.status = before.status;
      cmp.rejected = before.rejected;
      expect_same(cmp, before);
      EXPECT_EQ(dirty.observer().tau_d(), before.tau_d);
      const std::vector<double> state_after = dirty.serialize();
      ASSERT_EQ(state_after.size(), state_before.size());
      std::size_t n_diff = 0;
      for (std::size_t j = 0; j < state_after.size(); ++j) n_diff += state_after[j] != state_before[j];
      EXPECT_EQ(n_diff, 2u);  // the status and the refusal counter
      ++next;
    }
    const Sample& s = stream[k];
    clean.update(s.t, s.dyn, s.s_phi, s.phi);
    const auto& out = dirty.update(s.t, s.dyn, s.s_phi, s.phi);
    ASSERT_EQ(out.status, fe::UpdateStatus::kOk);
    // The next good sample continues exactly as if the bad one never came.
    fe::EstimatorOutput cmp = out;
    cmp.rejected = clean.output().rejected;
    expect_same(cmp, clean.output());
  }
  EXPECT_EQ(next, corruptions.size());
}

TEST(Estimator, TimeMustIncrease) {
  const auto stream = early_contact_stream(3);
  fe::Estimator est;
  EXPECT_EQ(est.update(0.0, stream[0].dyn, stream[0].s_phi, stream[0].phi).status, fe::UpdateStatus::kOk);
  EXPECT_EQ(est.update(0.0, stream[1].dyn, stream[1].s_phi, stream[1].phi).status,
            fe::UpdateStatus::kRejectedTime);
  EXPECT_EQ(est.update(-1.0, stream[1].dyn, stream[1].s_phi, stream[1].phi).status,
            fe::UpdateStatus::kRejectedTime);
  EXPECT_EQ(est.update(kDt, stream[1].dyn, stream[1].s_phi, stream[1].phi).status, fe::UpdateStatus::kOk);
  EXPECT_EQ(est.output().accepted, 2u);
  EXPECT_EQ(est.output().rejected, 2u);
  EXPECT_EQ(fe::update_status_name(fe::UpdateStatus::kRejectedTime), "rejected: time not increasing");
}

TEST(Estimator, WrongSizesThrow) {
  fe::Estimator est;
  FakeQuadruped robot;
  fe::DynamicsTerms dyn = robot.terms();
  dyn.g = Eigen::VectorXd::Zero(12);
  try {
    est.update(0.0, dyn, {}, {});
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("DynamicsTerms::g has size 12"), std::string::npos) << e.what();
  }
}

TEST(Estimator, ParameterValidationNamesParameterAndValue) {
  const auto msg_of = [](const fe::EstimatorParams& p) {
    try {
      fe::Estimator e(p);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  fe::EstimatorParams p;
  p.nu = 12;
  EXPECT_NE(msg_of(p).find("parameter nu = 12 is invalid"), std::string::npos) << msg_of(p);
  p = {};
  p.observer.cutoff_hz = 600.0;
  EXPECT_NE(msg_of(p).find("parameter cutoff_hz = 600 is invalid: must be < 0.5 / sample_period = 500 Hz"), std::string::npos) << msg_of(p);
  p = {};
  p.observer.dt = -1e-3;
  EXPECT_NE(msg_of(p).find("parameter sample_period = -0.001 is invalid: must be in (0, 1] s"), std::string::npos) << msg_of(p);
  p = {};
  p.hysteresis.off_level = 0.7;
  EXPECT_NE(msg_of(p).find("hysteresis.off_level = 0.7 is invalid: must be <= hysteresis.on_level = 0.5"), std::string::npos) << msg_of(p);
  p = {};
  p.contact.fusion.var_w = -0.998;
  EXPECT_NE(msg_of(p).find("parameter fusion.var_w = -0.998"), std::string::npos) << msg_of(p);
  p = {};
  p.fsm.t_delay_s = std::numeric_limits<double>::infinity();
  EXPECT_NE(msg_of(p).find("parameter t_delay = inf"), std::string::npos) << msg_of(p);
  p = {};
  p.force_map.damping_max_m = 0.0;
  EXPECT_NE(msg_of(p).find("parameter force_map.damping_max = 0 is invalid"), std::string::npos) << msg_of(p);
  EXPECT_EQ(msg_of(fe::EstimatorParams{}), "");
}

TEST(Estimator, SerializeRestoresBitIdenticallyAndCopiesAreSnapshots) {
  const auto stream = early_contact_stream(1200);
  fe::Estimator a(standing_params());
  for (int k = 0; k < 265; ++k) a.update(stream[k].t, stream[k].dyn, stream[k].s_phi, stream[k].phi);
  ASSERT_EQ(a.output().legs[0].mode, fe::LegMode::kEarlyContact);  // mid-event, timers running
  const std::vector<double> snap = a.serialize();
  fe::Estimator copy = a;
  fe::Estimator restored(standing_params());
  restored.deserialize(snap);
  expect_same(restored.output(), a.output());
  for (int k = 265; k < 1200; ++k) {
    const Sample& s = stream[k];
    a.update(s.t, s.dyn, s.s_phi, s.phi);
    copy.update(s.t, s.dyn, s.s_phi, s.phi);
    restored.update(s.t, s.dyn, s.s_phi, s.phi);
    expect_same(copy.output(), a.output());
    expect_same(restored.output(), a.output());
  }
  EXPECT_EQ(restored.serialize(), a.serialize());
  EXPECT_EQ(restored.transitions().total(), a.transitions().total());
}

TEST(Estimator, BadSnapshotsAreRefusedAndLeaveTheEstimatorUnchanged) {
  const auto stream = early_contact_stream(100);
  fe::Estimator a;
  for (const auto& s : stream) a.update(s.t, s.dyn, s.s_phi, s.phi);
  const std::vector<double> snap = a.serialize();

  fe::Estimator b;
  b.update(stream[0].t, stream[0].dyn, stream[0].s_phi, stream[0].phi);
  const std::vector<double> b_state = b.serialize();
  const auto expect_refused = [&](std::vector<double> data, const std::string& what) {
    try {
      b.deserialize(data);
      ADD_FAILURE() << "accepted: " << what;
    } catch (const std::invalid_argument& e) {
      SUCCEED() << e.what();
    }
    EXPECT_EQ(b.serialize(), b_state) << what;
  };
  expect_refused({snap.begin(), snap.end() - 1}, "truncated");
  std::vector<double> longer = snap;
  longer.push_back(0.0);
  expect_refused(longer, "too long");
  std::vector<double> magic = snap;
  magic[0] = 1.0;
  expect_refused(magic, "bad magic");
  std::vector<double> flag = snap;
  flag[7] = 0.5;  // the observer's initialized flag
  expect_refused(flag, "bad flag");

  fe::EstimatorParams other;
  other.observer.kind = fe::ObserverKind::kContinuous;
  fe::Estimator c(other);
  EXPECT_THROW(c.deserialize(snap), std::invalid_argument);
  fe::EstimatorParams wider;
  wider.nu = 19;
  fe::Estimator d(wider);
  EXPECT_THROW(d.deserialize(snap), std::invalid_argument);
}

TEST(Estimator, IndependentInstancesDoNotInteract) {
  const auto stream = early_contact_stream(800);
  fe::EstimatorParams pc = standing_params();
  pc.observer.kind = fe::ObserverKind::kContinuous;
  pc.hysteresis = {0.6, 0.3};
  // Interleaved, fed different (shifted) streams.
  fe::Estimator a(standing_params()), b(pc);
  std::vector<fe::EstimatorOutput> out_a, out_b;
  for (int k = 0; k < 700; ++k) {
    out_a.push_back(a.update(stream[k].t, stream[k].dyn, stream[k].s_phi, stream[k].phi));
    const Sample& s = stream[k + 100];
    out_b.push_back(b.update(s.t, s.dyn, s.s_phi, s.phi));
  }
  fe::Estimator a_alone(standing_params()), b_alone(pc);
  for (int k = 0; k < 700; ++k) {
    expect_same(a_alone.update(stream[k].t, stream[k].dyn, stream[k].s_phi, stream[k].phi), out_a[k]);
  }
  for (int k = 0; k < 700; ++k) {
    const Sample& s = stream[k + 100];
    expect_same(b_alone.update(s.t, s.dyn, s.s_phi, s.phi), out_b[k]);
  }
}

TEST(Estimator, ObserverBankRunsTheThreeObserversOnIdenticalInputs) {
  const auto stream = early_contact_stream(400);
  fe::ObserverBank bank(15.0, kDt, 18);
  std::array<fe::Estimator, 3> est{fe::Estimator(), fe::Estimator(), fe::Estimator()};
  for (int k = 0; k < 3; ++k) {
    fe::EstimatorParams p;
    p.observer.kind = static_cast<fe::ObserverKind>(k);
    est[k] = fe::Estimator(p);
  }
  for (const Sample& s : stream) {
    ASSERT_TRUE(bank.update(s.dyn));
    for (int k = 0; k < 3; ++k) {
      const auto kind = static_cast<fe::ObserverKind>(k);
      const auto& out = est[k].update(s.t, s.dyn, s.s_phi, s.phi);
      ASSERT_EQ(bank.tau_d(kind), out.tau_d);
      for (int i = 0; i < 4; ++i) ASSERT_EQ(bank.foot_force(kind, i).f_W, out.legs[i].f_hat_W);
    }
  }
  fe::DynamicsTerms bad = stream.back().dyn;
  bad.p[0] = std::nan("");
  const Eigen::VectorXd before = bank.tau_d(fe::ObserverKind::kDiscrete);
  EXPECT_FALSE(bank.update(bad));
  EXPECT_EQ(bank.tau_d(fe::ObserverKind::kDiscrete), before);
}

TEST(Estimator, RandomInputsGiveFiniteOutputsAndProbabilitiesInRange) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> big(-1e4, 1e4), unit(0.0, 1.0), q(-3.0, 3.0);
  std::bernoulli_distribution coin(0.5), rare(0.05);
  fe::Estimator est;
  fe::DynamicsTerms dyn = FakeQuadruped().terms();
  for (int k = 0; k < 5000; ++k) {
    for (int j = 0; j < 18; ++j) {
      dyn.p[j] = big(rng);
      dyn.CTu[j] = big(rng);
      dyn.g[j] = big(rng);
      dyn.Stau[j] = big(rng);
    }
    std::array<bool, 4> s_phi{};
    std::array<double, 4> phi{};
    for (int i = 0; i < 4; ++i) {
      // Some legs exactly straight (singular), some random.
      dyn.J_leg[i] = fe::testing::leg_jacobian(q(rng), q(rng), rare(rng) ? 0.0 : q(rng), 1.0);
      dyn.p_WF[i] = Eigen::Vector3d(big(rng), big(rng), big(rng)) * 1e-4;
      s_phi[i] = coin(rng);
      phi[i] = unit(rng);
    }
    const auto& out = est.update(k * kDt, dyn, s_phi, phi);
    ASSERT_EQ(out.status, fe::UpdateStatus::kOk);
    ASSERT_TRUE(out.tau_d.allFinite());
    for (const auto& leg : out.legs) {
      ASSERT_TRUE(leg.f_hat_W.allFinite());
      ASSERT_GE(leg.p_contact, 0.0);
      ASSERT_LE(leg.p_contact, 1.0);
    }
  }
}

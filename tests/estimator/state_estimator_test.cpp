// The trunk state estimator (state_estimator.hpp) against closed forms and invariants.
// Tolerances are about 10x the measured residuals (measured values in the comments).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "footfall/estimator/state_estimator.hpp"

namespace fe = footfall::estimator;

namespace {

constexpr double kDt = 1e-3;
constexpr double kG = 9.81;
constexpr double kFootHeight = 0.02;  // a stance foot's point (sphere centre) above z = 0 [m]

// A trunk moving with a known acceleration over feet fixed in World.
struct Truth {
  Eigen::Vector3d p_WB{0.1, -0.2, 0.5};
  Eigen::Vector3d v_WB = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_WB = Eigen::Vector3d::Zero();
  Eigen::Quaterniond quat_WB{Eigen::AngleAxisd(0.1, Eigen::Vector3d(1, 2, 3).normalized())};
  std::array<Eigen::Vector3d, fe::kNumLegs> p_WF{
      Eigen::Vector3d(0.4, -0.3, kFootHeight), Eigen::Vector3d(0.4, 0.1, kFootHeight),
      Eigen::Vector3d(-0.2, -0.3, kFootHeight), Eigen::Vector3d(-0.2, 0.1, kFootHeight)};
};

fe::StateEstimatorParams params() {
  fe::StateEstimatorParams p;
  p.dt = kDt;
  p.gravity = kG;
  p.foot_height = kFootHeight;
  return p;
}

// The noiseless sensor values of `truth` (feet at rest: rdot = v_WF - v_WB = -v_WB).
fe::StateEstimatorInput exact_input(double t, const Truth& truth, double contact = 1.0) {
  fe::StateEstimatorInput in;
  in.t_s = t;
  in.quat_WB = truth.quat_WB;
  in.f_B = truth.quat_WB.conjugate() * (truth.a_WB + Eigen::Vector3d(0, 0, kG));
  for (int leg = 0; leg < fe::kNumLegs; ++leg) {
    in.r_W[leg] = truth.p_WF[leg] - truth.p_WB;
    in.rdot_W[leg] = -truth.v_WB;
    in.contact[leg] = contact;
  }
  return in;
}

// Seeded white noise on the sensor values (std::mt19937_64 + std::normal_distribution: the
// test's own numbers, not compared across standard libraries).
struct Noise {
  double accel = 0.05, r = 1e-3, rdot = 0.05;
  std::mt19937_64 rng{7};
  std::normal_distribution<double> n01{0.0, 1.0};
  Eigen::Vector3d draw(double s) { return s * Eigen::Vector3d(n01(rng), n01(rng), n01(rng)); }
  void apply(fe::StateEstimatorInput& in) {
    in.f_B += draw(accel);
    for (int leg = 0; leg < fe::kNumLegs; ++leg) {
      in.r_W[leg] += draw(r);
      in.rdot_W[leg] += draw(rdot);
    }
  }
};

}  // namespace

// Outside fact (geometry): on flat ground at z = 0 a foot sphere's centre, where the leg
// kinematics end, is its own radius above the ground. With feet of four radii the height rows
// must use each leg's radius (foot_height + rho_i): then a trunk started 5 cm too high settles
// on the truth; with one radius for all legs (the first leg's, what the filter did before) the
// trunk settles off by about the mean radius difference (measured values in the comments).
TEST(StateEstimator, EachLegsFootRadiusSetsItsHeightRow) {
  const std::array<double, fe::kNumLegs> rho{0.02, 0.025, 0.03, 0.035};
  Truth truth;
  for (int leg = 0; leg < fe::kNumLegs; ++leg) truth.p_WF[leg].z() = rho[leg];
  const auto settle = [&](const std::array<double, fe::kNumLegs>& radius_used) {
    fe::StateEstimatorParams p = params();
    p.foot_height = 0.0;  // the contact points are on z = 0
    fe::StateEstimator f(p);
    f.reset(truth.p_WB + Eigen::Vector3d(0, 0, 0.05));
    for (int k = 0; k <= 3000; ++k) {
      fe::StateEstimatorInput in = exact_input(k * kDt, truth);
      in.foot_radius = radius_used;
      EXPECT_EQ(f.update(in).status, fe::StateEstimatorStatus::kOk);
    }
    return f.output().p_WB.z() - truth.p_WB.z();
  };
  const double per_leg = settle(rho);
  const double first_legs = settle({rho[0], rho[0], rho[0], rho[0]});
  std::printf("trunk height error after 3 s: per-leg radii %.3g m, the first leg's %.3g m\n",
              per_leg, first_legs);
  EXPECT_LT(std::abs(per_leg), 1e-8);  // measured 1.5e-10 m
  EXPECT_GT(std::abs(first_legs), 5e-3);  // mean(rho) - rho[0] = 7.5 mm
}

// Outside fact: under constant acceleration a, p(t) = p0 + v0 t + a t^2 / 2, v(t) = v0 + a t.
// The prediction is exact for it, so with consistent (noiseless) kinematics every innovation
// is zero and the estimate stays on the closed form; a prediction error of one dt^2 a / 2 per
// step (e.g. p += dt v only) would leave a residual of order 1e-4 m here.
TEST(StateEstimator, ConstantAccelerationMatchesClosedForm) {
  Truth truth;
  const Eigen::Vector3d p0 = truth.p_WB, v0(0.3, -0.2, 0.1), a(0.7, -0.4, 0.25);
  truth.v_WB = v0;
  truth.a_WB = a;
  fe::StateEstimator f(params());
  f.reset(p0, v0);
  double max_p = 0, max_v = 0;
  for (int k = 0; k <= 2000; ++k) {
    const double t = k * kDt;
    truth.p_WB = p0 + v0 * t + 0.5 * a * t * t;
    truth.v_WB = v0 + a * t;
    const auto& out = f.update(exact_input(t, truth));
    ASSERT_EQ(out.status, fe::StateEstimatorStatus::kOk);
    max_p = std::max(max_p, (out.p_WB - truth.p_WB).norm());
    max_v = std::max(max_v, (out.v_WB - truth.v_WB).norm());
  }
  std::printf("constant acceleration: max |p error| %.3g m, max |v error| %.3g m/s\n", max_p, max_v);
  // Measured: 7.5e-15 m, 1.2e-14 m/s (round-off; the same filter with p += dt v, as in the
  // Cheetah 3 code, leaves 7.1e-4 m and 7.1e-5 m/s).
  EXPECT_LT(max_p, 1e-13);
  EXPECT_LT(max_v, 1e-13);
  EXPECT_LT((f.output().a_W - a).norm(), 1e-12);
}

// Outside fact: under a linearly growing acceleration a(t) = a0 + j t, p(t) = p0 + v0 t +
// a0 t^2 / 2 + j t^3 / 6: the (2 a_{k-1} + a_k) / 6 weights of the prediction are exact for
// it (a single-sample acceleration would be off by j dt^2 / 2 per step in v). Also over a gap:
// refused (NaN) samples are bridged by one prediction over the whole gap, which stays exact.
TEST(StateEstimator, LinearAccelerationAndGapsMatchClosedForm) {
  Truth truth;
  const Eigen::Vector3d p0 = truth.p_WB, v0(-0.1, 0.2, 0.0), a0(0.5, 0.3, -0.2), j(1.5, -2.0, 0.8);
  fe::StateEstimator f(params());
  f.reset(p0, v0);
  double max_p = 0, max_v = 0;
  int bridged = 0;
  for (int k = 0; k <= 1500; ++k) {
    const double t = k * kDt;
    truth.p_WB = p0 + v0 * t + a0 * t * t / 2 + j * t * t * t / 6;
    truth.v_WB = v0 + a0 * t + j * t * t / 2;
    truth.a_WB = a0 + j * t;
    fe::StateEstimatorInput in = exact_input(t, truth);
    if (k >= 700 && k < 705) {  // a 5-sample burst of corrupted IMU data
      in.f_B.x() = std::nan("");
      EXPECT_EQ(f.update(in).status, fe::StateEstimatorStatus::kRejectedNonFinite);
      continue;
    }
    const auto& out = f.update(in);
    ASSERT_EQ(out.status, fe::StateEstimatorStatus::kOk);
    if (out.gap_intervals == 6) ++bridged;
    max_p = std::max(max_p, (out.p_WB - truth.p_WB).norm());
    max_v = std::max(max_v, (out.v_WB - truth.v_WB).norm());
  }
  EXPECT_EQ(bridged, 1);
  EXPECT_EQ(f.output().rejected, 5u);
  std::printf("linear acceleration + gap: max |p error| %.3g m, max |v error| %.3g m/s\n", max_p,
              max_v);
  // Measured: 1.9e-15 m, 4.0e-15 m/s (p += dt v instead: 1.4e-3 m, 2.7e-4 m/s).
  EXPECT_LT(max_p, 1e-13);
  EXPECT_LT(max_v, 1e-13);
}

// A standing robot (four feet in contact, noisy IMU and kinematics) started from a wrong
// guess. Invariants: v_WB and z converge to the truth (observable: stance-foot kinematics and
// the foot-height rows); x, y keep the initial offset (nothing measures them absolutely) and
// the feet are carried with it, so p_WF - p_WB still matches the kinematics.
TEST(StateEstimator, StaticRobotConvergesFromWrongGuess) {
  Truth truth;
  Noise noise;
  fe::StateEstimator f(params());
  const Eigen::Vector3d dp(0.05, -0.04, 0.08), dv(0.3, -0.2, 0.1);
  f.reset(truth.p_WB + dp, dv);
  double z_err_late = 0, v_err_late = 0;
  for (int k = 0; k <= 3000; ++k) {
    fe::StateEstimatorInput in = exact_input(k * kDt, truth);
    noise.apply(in);
    const auto& out = f.update(in);
    ASSERT_EQ(out.status, fe::StateEstimatorStatus::kOk);
    if (k >= 2000) {
      z_err_late = std::max(z_err_late, std::abs(out.p_WB.z() - truth.p_WB.z()));
      v_err_late = std::max(v_err_late, (out.v_WB - truth.v_WB).norm());
    }
  }
  const auto& out = f.output();
  std::printf("static: last second max |z error| %.3g m, max |v error| %.3g m/s; x, y offset "
              "%.4g, %.4g m (initial %.3g, %.3g); std x %.3g z %.3g v %.3g\n",
              z_err_late, v_err_late, out.p_WB.x() - truth.p_WB.x(),
              out.p_WB.y() - truth.p_WB.y(), dp.x(), dp.y(), out.p_WB_std.x(), out.p_WB_std.z(),
              out.v_WB_std.norm());
  // Measured over the last second: |z error| <= 0.19 mm, |v error| <= 4.0 mm/s (from 8 cm and
  // 0.37 m/s at the start).
  EXPECT_LT(z_err_late, 2e-3);
  EXPECT_LT(v_err_late, 0.04);
  // Unobservable horizontal offset: kept (measured 1.8 mm and 0.5 mm away from dp).
  EXPECT_NEAR(out.p_WB.x() - truth.p_WB.x(), dp.x(), 0.02);
  EXPECT_NEAR(out.p_WB.y() - truth.p_WB.y(), dp.y(), 0.02);
  for (int leg = 0; leg < fe::kNumLegs; ++leg) {
    const Eigen::Vector3d r_est = out.p_WF[leg] - out.p_WB;
    EXPECT_LT((r_est - (truth.p_WF[leg] - truth.p_WB)).norm(), 3e-3) << "leg " << leg;
  }
  // The filter's own uncertainty says the same: z and v small, x, y large.
  EXPECT_LT(out.p_WB_std.z(), 5e-3);
  EXPECT_GT(out.p_WB_std.x(), 5.0 * out.p_WB_std.z());
  EXPECT_LT(out.v_WB_std.norm(), 0.05);
}

// The accelerometer bias states: a standing robot whose accelerometer reads a constant bias.
// Outside fact: with the velocity observed (stance-foot kinematics: v = 0), the only constant
// f_B offset consistent with it is the bias, so b_B converges to it and the velocity error
// has zero mean; without the bias states the same bias leaves a steady velocity error of
// b times the velocity loop's time constant.
TEST(StateEstimator, AccelerometerBiasIsEstimated) {
  const Eigen::Vector3d bias(0.03, -0.02, 0.05);
  const auto run = [&](bool estimate, Eigen::Vector3d& b_est) {
    Truth truth;
    Noise noise;
    fe::StateEstimatorParams p = params();
    p.estimate_accel_bias = estimate;
    fe::StateEstimator f(p);
    f.reset(truth.p_WB, Eigen::Vector3d::Zero());
    Eigen::Vector3d v_mean = Eigen::Vector3d::Zero();
    int n = 0;
    for (int k = 0; k <= 8000; ++k) {
      fe::StateEstimatorInput in = exact_input(k * kDt, truth);
      noise.apply(in);
      in.f_B += bias;
      const auto& out = f.update(in);
      if (k >= 4000) {
        v_mean += out.v_WB - truth.v_WB;
        ++n;
      }
    }
    b_est = f.output().accel_bias_B;
    return Eigen::Vector3d(v_mean / n);
  };
  Eigen::Vector3d b_on, b_off;
  const Eigen::Vector3d v_on = run(true, b_on), v_off = run(false, b_off);
  std::printf("bias: estimated (%.4g, %.4g, %.4g) of (%.3g, %.3g, %.3g) m/s^2; mean v error "
              "with %.3g, without %.3g m/s\n",
              b_on.x(), b_on.y(), b_on.z(), bias.x(), bias.y(), bias.z(), v_on.norm(),
              v_off.norm());
  // Measured: the estimate within 1.0e-3 m/s^2 of the bias; mean velocity error over the last
  // 4 s 1.6e-4 m/s with the bias states, 5.2e-3 m/s without.
  EXPECT_LT((b_on - bias).norm(), 0.01);
  EXPECT_EQ(b_off, Eigen::Vector3d::Zero());
  EXPECT_LT(v_on.norm(), 2e-3);
  EXPECT_GT(v_off.norm(), 5.0 * v_on.norm());
}

namespace {

// Standing robot whose leg 0 starts slipping at t = 0.5 s: its foot slides +x at 0.2 m/s,
// so its kinematics (r_0 grows, rdot_0 = +0.2 m/s x) disagree with a static trunk. Returns
// the largest trunk position and velocity error over the run.
struct SlipResult {
  double p_err = 0, v_err = 0;
};
SlipResult run_slip(double contact_leg0) {
  Truth truth;
  fe::StateEstimator f(params());
  f.reset(truth.p_WB, Eigen::Vector3d::Zero());
  SlipResult res;
  const Eigen::Vector3d slip_v(0.2, 0.0, 0.0);
  for (int k = 0; k <= 1500; ++k) {
    const double t = k * kDt;
    fe::StateEstimatorInput in = exact_input(t, truth);
    if (t >= 0.5) {
      in.r_W[0] += slip_v * (t - 0.5);
      in.rdot_W[0] += slip_v;
      in.contact[0] = contact_leg0;
    }
    const auto& out = f.update(in);
    res.p_err = std::max(res.p_err, (out.p_WB - truth.p_WB).norm());
    res.v_err = std::max(res.v_err, (out.v_WB - truth.v_WB).norm());
  }
  return res;
}

}  // namespace

// The contact weighting: a slipping foot that the contact estimate calls swing (P(c) = 0, or
// 0.2, about the fused P(c) of a swing foot in the paper trot) does not pull the trunk; the
// same foot fully trusted (P(c) = 1) does (one of four legs: about a quarter of the slip).
TEST(StateEstimator, SlippingFootIsDownWeightedByContactEstimate) {
  const SlipResult trusted = run_slip(1.0);
  const SlipResult partly = run_slip(0.2);
  const SlipResult swing = run_slip(0.0);
  std::printf("slip: trusted %.3g m %.3g m/s; P(c) 0.2: %.3g m %.3g m/s; swing %.3g m %.3g m/s\n",
              trusted.p_err, trusted.v_err, partly.p_err, partly.v_err, swing.p_err, swing.v_err);
  // Measured: trusted 5.0 cm, 5.0 cm/s (a quarter of the slip speed); P(c) = 0.2: 3.7e-5 m,
  // 3.9e-5 m/s; swing 5.8e-6 m, 6.1e-6 m/s.
  EXPECT_GT(trusted.v_err, 0.03);
  EXPECT_GT(trusted.p_err, 0.03);
  EXPECT_LT(partly.v_err, 4e-4);
  EXPECT_LT(partly.p_err, 4e-4);
  EXPECT_LT(swing.v_err, 6e-5);
  EXPECT_LT(swing.p_err, 6e-5);
}

// The swing foot's own state follows its kinematics (the position row is not down-weighted),
// so it touches down where the leg put it: with trust 0 the estimated foot tracks p_WB + r.
TEST(StateEstimator, SwingFootFollowsKinematics) {
  Truth truth;
  fe::StateEstimator f(params());
  f.reset(truth.p_WB, Eigen::Vector3d::Zero());
  double worst = 0;
  for (int k = 0; k <= 400; ++k) {
    const double t = k * kDt;
    fe::StateEstimatorInput in = exact_input(t, truth);
    // Leg 2 swings: its foot moves on a circle of 5 cm radius at 2 Hz.
    const Eigen::Vector3d moving =
        truth.p_WF[2] + 0.05 * Eigen::Vector3d(std::cos(4 * M_PI * t) - 1, 0, std::sin(4 * M_PI * t) + 1);
    in.r_W[2] = moving - truth.p_WB;
    in.contact[2] = 0.0;
    const auto& out = f.update(in);
    if (k > 10) worst = std::max(worst, (out.p_WF[2] - moving).norm());
  }
  std::printf("swing foot: max |p_WF error| %.3g m\n", worst);
  // Measured 3.4e-8 m (the swing random walk of 0.32 m per tick against a 2 mm row).
  EXPECT_LT(worst, 4e-7);
}

// A rolling foot sphere: its centre moves at u = omega_K x (rho n) while the foot is in
// contact (the robot is static here; the foot body turns at 0.6 rad/s about y, rho = 2 cm:
// u = 1.2 cm/s in x). Given u_stance, the velocity rows are consistent and the trunk velocity
// stays exact; treating the centre as fixed (u = 0) reads the rolling as trunk motion.
TEST(StateEstimator, RollingFootVelocityIsAccountedFor) {
  const Eigen::Vector3d u = Eigen::Vector3d(0.0, 0.6, 0.0).cross(Eigen::Vector3d(0, 0, 0.02));
  const auto run = [&](bool give_u) {
    Truth truth;
    fe::StateEstimator f(params());
    f.reset(truth.p_WB, Eigen::Vector3d::Zero());
    double worst = 0;
    for (int k = 0; k <= 1000; ++k) {
      const double t = k * kDt;
      fe::StateEstimatorInput in = exact_input(t, truth);
      for (int leg = 0; leg < fe::kNumLegs; ++leg) {
        in.r_W[leg] += u * t;
        in.rdot_W[leg] += u;
        if (give_u) in.u_stance_W[leg] = u;
      }
      worst = std::max(worst, (f.update(in).v_WB - truth.v_WB).norm());
    }
    return worst;
  };
  const double with_u = run(true), without_u = run(false);
  std::printf("rolling feet: max |v error| with u %.3g m/s, without %.3g m/s\n", with_u,
              without_u);
  // Measured: 1.7e-15 m/s with u (the feet are also predicted along u); 1.2e-2 m/s (the whole
  // rolling speed) without.
  EXPECT_LT(with_u, 1e-12);
  EXPECT_GT(without_u, 0.5 * u.norm());
}

// Outside fact (the header's definition): sigma(c) = stance^c swing^(1-c), clamped c.
TEST(StateEstimator, TrustBlendIsGeometric) {
  EXPECT_DOUBLE_EQ(fe::StateEstimator::blend_std(0.1, 10.0, 1.0), 0.1);
  EXPECT_DOUBLE_EQ(fe::StateEstimator::blend_std(0.1, 10.0, 0.0), 10.0);
  EXPECT_NEAR(fe::StateEstimator::blend_std(0.1, 10.0, 0.5), 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(fe::StateEstimator::blend_std(0.1, 10.0, 1.7), 0.1);
  EXPECT_DOUBLE_EQ(fe::StateEstimator::blend_std(0.1, 10.0, -0.3), 10.0);
  // The trust used is reported, clamped.
  fe::StateEstimator f(params());
  Truth truth;
  fe::StateEstimatorInput in = exact_input(0.0, truth);
  in.contact = {1.5, -0.5, 0.25, 1.0};
  const auto& out = f.update(in);
  EXPECT_EQ(out.contact[0], 1.0);
  EXPECT_EQ(out.contact[1], 0.0);
  EXPECT_EQ(out.contact[2], 0.25);
}

TEST(StateEstimator, RefusesBadSamplesAndKeepsState) {
  Truth truth;
  fe::StateEstimator f(params());
  f.update(exact_input(0.0, truth));
  f.update(exact_input(kDt, truth));
  const fe::StateEstimator before = f;
  fe::StateEstimatorInput bad = exact_input(2 * kDt, truth);
  bad.r_W[3].z() = INFINITY;
  EXPECT_EQ(f.update(bad).status, fe::StateEstimatorStatus::kRejectedNonFinite);
  EXPECT_EQ(f.update(exact_input(kDt, truth)).status, fe::StateEstimatorStatus::kRejectedTime);
  bad = exact_input(2 * kDt, truth);
  bad.contact[1] = std::nan("");
  EXPECT_EQ(f.update(bad).status, fe::StateEstimatorStatus::kRejectedNonFinite);
  bad = exact_input(2 * kDt, truth);
  bad.quat_WB.coeffs() *= 0.1;  // not an attitude
  EXPECT_EQ(f.update(bad).status, fe::StateEstimatorStatus::kRejectedNonFinite);
  EXPECT_EQ(f.output().rejected, 4u);
  EXPECT_TRUE(f.state() == before.state());
  EXPECT_TRUE(f.covariance() == before.covariance());
  EXPECT_EQ(f.output().time_s, before.output().time_s);
}

TEST(StateEstimator, ParametersAreValidatedWithNames) {
  const auto message = [](auto mutate) {
    fe::StateEstimatorParams p = params();
    mutate(p);
    try {
      fe::StateEstimator f(p);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message([](auto& p) { p.dt = 0; }).find("parameter sample_period = 0 is invalid: must be in (0, 1] s"),
            std::string::npos);
  EXPECT_NE(message([](auto& p) { p.accel_noise_std = -1; }).find("parameter state_estimator.accel_noise = -1 is invalid: must be in [0, 1000] m/s2"),
            std::string::npos);
  EXPECT_NE(message([](auto& p) { p.foot_swing_noise_std = 0; }).find("parameter state_estimator.foot_swing_noise = 0"),
            std::string::npos);
  EXPECT_NE(message([](auto& p) { p.kinematic_position_std = NAN; })
                .find("parameter state_estimator.kinematic_position_std = nan"),
            std::string::npos);
  EXPECT_NE(message([](auto& p) { p.foot_height = 1e3; }).find("parameter state_estimator.foot_height = 1000 is invalid: must be in [-100, 100] m"),
            std::string::npos);
  EXPECT_EQ(message([](auto&) {}), "no error");
}

// Snapshot and restore: the restored filter continues bit-identically (and so does a copy,
// which is also a full snapshot); a snapshot of other parameters or a damaged one is refused.
TEST(StateEstimator, SerializeRestoresBitIdentically) {
  Truth truth;
  truth.v_WB = Eigen::Vector3d(0.1, 0, 0);
  Noise noise;
  fe::StateEstimator a(params());
  std::vector<fe::StateEstimatorInput> inputs;
  for (int k = 0; k < 600; ++k) {
    fe::StateEstimatorInput in = exact_input(k * kDt, truth, k < 300 ? 1.0 : 0.3);
    noise.apply(in);
    inputs.push_back(in);
  }
  for (int k = 0; k < 300; ++k) a.update(inputs[k]);
  const std::vector<double> snap = a.serialize();
  fe::StateEstimator b(params());
  b.deserialize(snap);
  EXPECT_EQ(b.serialize(), snap);
  for (int k = 300; k < 600; ++k) {
    const auto& oa = a.update(inputs[k]);
    const auto& ob = b.update(inputs[k]);
    ASSERT_TRUE(oa.p_WB == ob.p_WB && oa.v_WB == ob.v_WB) << "sample " << k;
  }
  EXPECT_EQ(a.serialize(), b.serialize());

  fe::StateEstimatorParams other = params();
  other.accel_noise_std *= 2;
  fe::StateEstimator c(other);
  EXPECT_THROW(c.deserialize(snap), std::invalid_argument);
  std::vector<double> cut(snap.begin(), snap.end() - 1);
  EXPECT_THROW(b.deserialize(cut), std::invalid_argument);
  std::vector<double> longer = snap;
  longer.push_back(0.0);
  EXPECT_THROW(b.deserialize(longer), std::invalid_argument);
  std::vector<double> bad = snap;
  bad[0] = 1.0;
  EXPECT_THROW(b.deserialize(bad), std::invalid_argument);
  // A refused snapshot leaves the filter unchanged.
  EXPECT_EQ(b.serialize(), a.serialize());
}

// leg_kinematics: r = p_WF - p_WB_used and rdot = J qd + w x r (outside fact: the velocity of
// a point of a moving body, v_WF - v_WB = w x r + the leg's own contribution J qd), checked on
// hand-built terms.
TEST(StateEstimator, LegKinematicsFromDynamicsTerms) {
  fe::DynamicsTerms dyn;
  const Eigen::Vector3d p_used(1.0, 2.0, 0.5), w_W(0.3, -0.2, 0.5);
  Eigen::Matrix<double, 12, 1> qd;
  for (int j = 0; j < 12; ++j) qd[j] = 0.1 * (j + 1);
  for (int leg = 0; leg < fe::kNumLegs; ++leg) {
    dyn.p_WF[leg] = p_used + Eigen::Vector3d(0.3 * leg, -0.1, -0.5);
    dyn.J_leg[leg] = Eigen::Matrix3d::Identity() * (leg + 1);
  }
  fe::StateEstimatorInput in;
  fe::leg_kinematics(dyn, p_used, w_W, qd, in);
  for (int leg = 0; leg < fe::kNumLegs; ++leg) {
    const Eigen::Vector3d r = Eigen::Vector3d(0.3 * leg, -0.1, -0.5);
    EXPECT_LT((in.r_W[leg] - r).norm(), 1e-15);
    const Eigen::Vector3d expect = (leg + 1.0) * qd.segment<3>(3 * leg) + w_W.cross(r);
    EXPECT_LT((in.rdot_W[leg] - expect).norm(), 1e-15);
  }
}

// Momentum observers against closed forms (observer.hpp has the derivations).
// Tolerances are about 10x the measured residuals (measured values in the comments).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "footfall/estimator/observer.hpp"

namespace fe = footfall::estimator;
using fe::ObserverKind;

namespace {

constexpr double kDt = 1e-3;
constexpr double kPi = std::numbers::pi;

fe::ObserverParams params(ObserverKind kind, double cutoff_hz = 15.0, double dt = kDt) {
  fe::ObserverParams p;
  p.kind = kind;
  p.cutoff_hz = cutoff_hz;
  p.dt = dt;
  return p;
}

Eigen::VectorXd scalar(double v) { return Eigen::VectorXd::Constant(1, v); }

// 1-DOF, constant inertia m, constant gravity term g (C = 0). Torque and disturbance are held
// over each interval, so p_k = p_{k-1} + dt (Stau_k - g + ext_k) is the exact solution.
struct OneDof {
  double g = 1.3;
  std::vector<double> p, Stau, ext;  // index k: sample k; Stau_k, ext_k act over (k-1, k]
};

OneDof one_dof_run(int n, double ext_step_start_s = -1.0, double ext_step = 0.0,
                   bool rich_ext = true) {
  OneDof r;
  r.p.assign(n + 1, 0.0);
  r.Stau.assign(n + 1, 0.0);
  r.ext.assign(n + 1, 0.0);
  r.p[0] = 0.4;  // start moving: the p_0 term must be absorbed
  for (int k = 1; k <= n; ++k) {
    const double t = (k - 1) * kDt;
    r.Stau[k] = 4.0 * std::sin(2 * kPi * 2.5 * t) + 1.5 * ((k % 400) < 200 ? 1.0 : -1.0);
    double e = 0.0;
    if (rich_ext) {
      e += (k >= 500 && k < 1500) ? 2.0 : 0.0;
      e += 0.8 * std::sin(2 * kPi * 7.0 * t) + 0.3 * std::cos(2 * kPi * 40.0 * t);
    }
    if (ext_step_start_s >= 0.0 && t >= ext_step_start_s - 1e-12) e += ext_step;
    r.ext[k] = e;
    r.p[k] = r.p[k - 1] + kDt * (r.Stau[k] - r.g + r.ext[k]);
  }
  return r;
}

// Runs an observer over a 1-DOF record, returns tau_d per sample.
std::vector<double> run_observer(ObserverKind kind, const OneDof& r) {
  fe::MomentumObserver obs(params(kind), 1);
  std::vector<double> out;
  const Eigen::VectorXd zero = scalar(0.0), g = scalar(r.g);
  for (std::size_t k = 0; k < r.p.size(); ++k) {
    out.push_back(obs.update(scalar(r.p[k]), zero, g, scalar(r.Stau[k]))[0]);
  }
  return out;
}

// y_k = a y_{k-1} + (1 - a) x_k, y_0 = 0.
std::vector<double> first_order(const std::vector<double>& x, double a) {
  std::vector<double> y(x.size(), 0.0);
  for (std::size_t k = 1; k < x.size(); ++k) y[k] = a * y[k - 1] + (1 - a) * x[k];
  return y;
}

}  // namespace

TEST(Observer, DiscreteEqualsFirstOrderFilterOfTrueDisturbanceOneDof) {
  const OneDof r = one_dof_run(3000);
  fe::MomentumObserver probe(params(ObserverKind::kDiscrete), 1);
  const double gamma = probe.gamma();
  const std::vector<double> y = first_order(r.ext, gamma);
  const std::vector<double> tau = run_observer(ObserverKind::kDiscrete, r);
  double max_err = 0.0;
  for (std::size_t k = 0; k < y.size(); ++k) max_err = std::max(max_err, std::abs(tau[k] - y[k]));
  std::printf("1-DOF discrete vs filtered true disturbance: max |error| = %.3g N m\n", max_err);
  EXPECT_LT(max_err, 5e-13);  // measured 5.3e-14 (|tau_d| up to ~3 N m, |beta p| up to ~100)
}

TEST(Observer, IntegralEqualsEulerPoleFilterOfTrueDisturbanceOneDof) {
  const OneDof r = one_dof_run(3000);
  fe::MomentumObserver probe(params(ObserverKind::kIntegral), 1);
  const double a = probe.pole();
  EXPECT_DOUBLE_EQ(a, 1.0 - 2 * kPi * 15.0 * kDt);
  const std::vector<double> y = first_order(r.ext, a);
  const std::vector<double> tau = run_observer(ObserverKind::kIntegral, r);
  double max_err = 0.0;
  for (std::size_t k = 0; k < y.size(); ++k) max_err = std::max(max_err, std::abs(tau[k] - y[k]));
  std::printf("1-DOF integral vs Euler-pole filtered true disturbance: max |error| = %.3g N m\n",
              max_err);
  EXPECT_LT(max_err, 5e-13);  // measured 5.5e-14
}

TEST(Observer, ContinuousIsNotExactItsErrorIsTheUnderweightedMomentumRate) {
  const OneDof r = one_dof_run(3000);
  fe::MomentumObserver probe(params(ObserverKind::kContinuous), 1);
  const double gamma = probe.gamma(), lambda = probe.lambda();
  const std::vector<double> y = first_order(r.ext, gamma);
  const std::vector<double> tau = run_observer(ObserverKind::kContinuous, r);
  // Closed form of its error: (kappa - 1) LPF[(p_k - p_{k-1}) / dt], kappa = gamma lambda dt/(1-gamma).
  const double kappa = gamma * lambda * kDt / (1.0 - gamma);
  std::vector<double> pdot(r.p.size(), 0.0);
  for (std::size_t k = 1; k < r.p.size(); ++k) pdot[k] = (r.p[k] - r.p[k - 1]) / kDt;
  const std::vector<double> lpf_pdot = first_order(pdot, gamma);
  double max_err = 0.0, max_model_residual = 0.0, sum_sq = 0.0;
  for (std::size_t k = 0; k < y.size(); ++k) {
    const double err = tau[k] - y[k];
    max_err = std::max(max_err, std::abs(err));
    sum_sq += err * err;
    max_model_residual = std::max(max_model_residual, std::abs(err - (kappa - 1.0) * lpf_pdot[k]));
  }
  const double rms = std::sqrt(sum_sq / static_cast<double>(y.size()));
  std::printf("1-DOF continuous vs filtered true disturbance: max |error| = %.4f N m, RMS %.4f N m "
              "(kappa = %.5f); residual of the error model %.3g\n",
              max_err, rms, kappa, max_model_residual);
  EXPECT_NEAR(kappa, 0.9537, 1e-4);
  // Measured: max |error| 0.34 N m, RMS 0.20 N m on momentum rates up to ~7 N m; the error
  // model leaves 6e-14.
  EXPECT_GT(max_err, 0.1);
  EXPECT_LT(max_model_residual, 1e-12);
}

TEST(Observer, StepResponseFollowsOneMinusPolePowerK) {
  // Constant external torque F from the interval ending at sample k0 on; the applied
  // torque keeps the momentum changing (only the disturbance is a step).
  const double F = 3.0;
  const int k0 = 201;  // first sample whose interval carries F (t_{k0-1} = 0.2 s)
  const OneDof r = one_dof_run(1200, 0.2, F, /*rich_ext=*/false);
  ASSERT_EQ(r.ext[k0 - 1], 0.0);
  ASSERT_EQ(r.ext[k0], F);
  for (ObserverKind kind : {ObserverKind::kDiscrete, ObserverKind::kIntegral}) {
    fe::MomentumObserver probe(params(kind), 1);
    const double a = probe.pole();
    const std::vector<double> tau = run_observer(kind, r);
    double max_err = 0.0;
    for (int k = 0; k < static_cast<int>(tau.size()); ++k) {
      const double expected = k < k0 ? 0.0 : F * (1.0 - std::pow(a, k - k0 + 1));
      max_err = std::max(max_err, std::abs(tau[k] - expected));
    }
    std::printf("step response %s: max |tau_d - F (1 - a^k)| = %.3g N m (a = %.6f)\n",
                std::string(fe::observer_kind_name(kind)).c_str(), max_err, a);
    EXPECT_LT(max_err, 1e-12) << fe::observer_kind_name(kind);  // measured 1.2e-13, 7e-14
  }
  // The continuous observer only follows 1 - gamma^k when the momentum does not change
  // (a static push held by the actuators): its error is proportional to pdot.
  {
    fe::MomentumObserver obs(params(ObserverKind::kContinuous), 1);
    const double gamma = obs.gamma();
    double max_err = 0.0;
    for (int k = 0; k <= 600; ++k) {
      const double ext = k >= k0 ? F : 0.0;
      // p constant: Stau - g + ext = 0.
      const double tau = obs.update(scalar(0.4), scalar(0.0), scalar(1.3), scalar(1.3 - ext))[0];
      const double expected = k < k0 ? 0.0 : F * (1.0 - std::pow(gamma, k - k0 + 1));
      max_err = std::max(max_err, std::abs(tau - expected));
    }
    std::printf("step response continuous, momentum held: max error %.3g N m\n", max_err);
    EXPECT_LT(max_err, 1e-12);  // measured 6e-14
  }
}

TEST(Observer, DiscreteRecursionIdentity) {
  // tau_d_k = gamma tau_d_{k-1} + (1 - gamma) [(p_k - p_{k-1})/dt - x_k] for any inputs
  // (nu = 5, random-ish momentum, not generated by any dynamics).
  fe::MomentumObserver obs(params(ObserverKind::kDiscrete), 5);
  const double gamma = obs.gamma();
  Eigen::VectorXd p_prev, tau_prev = Eigen::VectorXd::Zero(5);
  double max_err = 0.0;
  for (int k = 0; k < 2000; ++k) {
    Eigen::VectorXd p(5), CTu(5), g(5), Stau(5);
    for (int i = 0; i < 5; ++i) {
      p[i] = std::sin(0.01 * k * (i + 1)) * (i + 1);
      CTu[i] = std::cos(0.013 * k + i);
      g[i] = 0.5 * i;
      Stau[i] = std::sin(0.03 * k - i);
    }
    const Eigen::VectorXd tau = obs.update(p, CTu, g, Stau);
    if (k > 0) {
      const Eigen::VectorXd expected =
          gamma * tau_prev + (1 - gamma) * ((p - p_prev) / kDt - (Stau + CTu - g));
      max_err = std::max(max_err, (tau - expected).cwiseAbs().maxCoeff());
    } else {
      EXPECT_EQ(tau.cwiseAbs().maxCoeff(), 0.0);
    }
    p_prev = p;
    tau_prev = tau;
  }
  std::printf("discrete recursion identity: max residual %.3g\n", max_err);
  EXPECT_LT(max_err, 1e-12);  // measured 9e-14 (|beta p| ~ 500)
}

// ---------------------------------------------------------------------------------------------
// 2-link pendulum in a vertical plane, closed form. Angles from the downward vertical, q2
// relative to link 1; point-mass-plus-inertia links.
namespace {

struct TwoLink {
  double m1 = 1.2, m2 = 0.9;         // [kg]
  double l1 = 0.35;                  // [m]
  double lc1 = 0.16, lc2 = 0.19;     // COM distances [m]
  double I1 = 0.015, I2 = 0.011;     // about the COMs [kg m^2]
  double g0 = 9.81;

  Eigen::Matrix2d M(const Eigen::Vector2d& q) const {
    const double c2 = std::cos(q[1]);
    Eigen::Matrix2d m;
    m(0, 0) = I1 + I2 + m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2 + 2 * l1 * lc2 * c2);
    m(0, 1) = m(1, 0) = I2 + m2 * (lc2 * lc2 + l1 * lc2 * c2);
    m(1, 1) = I2 + m2 * lc2 * lc2;
    return m;
  }
  double h(const Eigen::Vector2d& q) const { return m2 * l1 * lc2 * std::sin(q[1]); }
  // Coriolis/centrifugal vector C(q, qd) qd (Christoffel factorization).
  Eigen::Vector2d Cqd(const Eigen::Vector2d& q, const Eigen::Vector2d& qd) const {
    const double hh = h(q);
    return {-hh * (2 * qd[0] * qd[1] + qd[1] * qd[1]), hh * qd[0] * qd[0]};
  }
  // C^T qd = Mdot qd - C qd = dT/dq.
  Eigen::Vector2d CTqd(const Eigen::Vector2d& q, const Eigen::Vector2d& qd) const {
    return {0.0, -h(q) * qd[0] * (qd[0] + qd[1])};
  }
  Eigen::Vector2d grav(const Eigen::Vector2d& q) const {
    const double s1 = std::sin(q[0]), s12 = std::sin(q[0] + q[1]);
    return {(m1 * lc1 + m2 * l1) * g0 * s1 + m2 * lc2 * g0 * s12, m2 * lc2 * g0 * s12};
  }
  Eigen::Vector2d qdd(const Eigen::Vector2d& q, const Eigen::Vector2d& qd,
                      const Eigen::Vector2d& tau) const {
    return M(q).ldlt().solve(tau - Cqd(q, qd) - grav(q));
  }
};

struct Trajectory {
  std::vector<Eigen::Vector2d> q, qd, tau;  // tau[k]: held over (k-1, k]; tau[0] = 0
};

// PD tracking of fast sinusoids, torque computed at each sample and held (ZOH); RK4 with
// n_sub substeps per sample.
Trajectory simulate(const TwoLink& arm, int n, int n_sub) {
  Trajectory tr;
  Eigen::Vector2d q = Eigen::Vector2d::Zero(), qd = Eigen::Vector2d::Zero();
  tr.q.push_back(q);
  tr.qd.push_back(qd);
  tr.tau.push_back(Eigen::Vector2d::Zero());
  const double h = kDt / n_sub;
  for (int k = 1; k <= n; ++k) {
    const double t = (k - 1) * kDt;
    const double w1 = 2 * kPi * 1.2, w2 = 2 * kPi * 1.9;
    const Eigen::Vector2d qr(1.3 * std::sin(w1 * t), 1.6 * std::sin(w2 * t + 0.7));
    const Eigen::Vector2d qdr(1.3 * w1 * std::cos(w1 * t), 1.6 * w2 * std::cos(w2 * t + 0.7));
    const Eigen::Vector2d tau(80.0 * (qr[0] - q[0]) + 6.0 * (qdr[0] - qd[0]),
                              40.0 * (qr[1] - q[1]) + 3.0 * (qdr[1] - qd[1]));
    for (int s = 0; s < n_sub; ++s) {
      const Eigen::Vector2d k1q = qd, k1v = arm.qdd(q, qd, tau);
      const Eigen::Vector2d k2q = qd + 0.5 * h * k1v, k2v = arm.qdd(q + 0.5 * h * k1q, k2q, tau);
      const Eigen::Vector2d k3q = qd + 0.5 * h * k2v, k3v = arm.qdd(q + 0.5 * h * k2q, k3q, tau);
      const Eigen::Vector2d k4q = qd + h * k3v, k4v = arm.qdd(q + h * k3q, k4q, tau);
      q += h / 6.0 * (k1q + 2 * k2q + 2 * k3q + k4q);
      qd += h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    }
    tr.q.push_back(q);
    tr.qd.push_back(qd);
    tr.tau.push_back(tau);
  }
  return tr;
}

struct RmsTriple {
  double continuous = 0, discrete = 0, integral = 0;
};

// Feeds all three observers identical samples (q_meas, qd_meas) and returns the RMS of
// tau_d over both joints (the true disturbance is zero).
RmsTriple observer_rms(const TwoLink& arm, const std::vector<Eigen::Vector2d>& q,
                       const std::vector<Eigen::Vector2d>& qd,
                       const std::vector<Eigen::Vector2d>& tau) {
  std::array<fe::MomentumObserver, 3> obs{
      fe::MomentumObserver(params(ObserverKind::kContinuous), 2),
      fe::MomentumObserver(params(ObserverKind::kDiscrete), 2),
      fe::MomentumObserver(params(ObserverKind::kIntegral), 2)};
  std::array<double, 3> sum_sq{};
  for (std::size_t k = 0; k < q.size(); ++k) {
    const Eigen::VectorXd p = arm.M(q[k]) * qd[k];
    const Eigen::VectorXd CTu = arm.CTqd(q[k], qd[k]);
    const Eigen::VectorXd g = arm.grav(q[k]);
    const Eigen::VectorXd Stau = tau[k];
    for (int i = 0; i < 3; ++i) sum_sq[i] += obs[i].update(p, CTu, g, Stau).squaredNorm();
  }
  const double n = 2.0 * static_cast<double>(q.size());
  return {std::sqrt(sum_sq[0] / n), std::sqrt(sum_sq[1] / n), std::sqrt(sum_sq[2] / n)};
}

}  // namespace

TEST(TwoLinkPendulum, ClosedFormCoriolisTransposeIsDkineticEnergyDq) {
  // C^T qd must equal Mdot qd - C qd; Mdot by central difference along qd.
  const TwoLink arm;
  double max_err = 0.0;
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector2d q(std::sin(0.7 * i) * 2.0, std::cos(1.3 * i) * 2.5);
    const Eigen::Vector2d qd(3.0 * std::sin(0.9 * i + 1), 4.0 * std::cos(0.4 * i));
    const double eps = 1e-6;
    const Eigen::Matrix2d Mdot = (arm.M(q + eps * qd) - arm.M(q - eps * qd)) / (2 * eps);
    max_err = std::max(max_err, (Mdot * qd - arm.Cqd(q, qd) - arm.CTqd(q, qd)).cwiseAbs().maxCoeff());
  }
  std::printf("C^T qd vs Mdot qd - C qd (central difference): max residual %.3g\n", max_err);
  EXPECT_LT(max_err, 1e-9);  // finite-difference truncation and round-off, measured 5e-11
}

TEST(TwoLinkPendulum, DiscreteBeatsContinuousOnExactAndQuantizedSamples) {
  const TwoLink arm;
  const int n = 3000;  // 3 s at 1 kHz
  const Trajectory tr = simulate(arm, n, 100);
  // Integration error check: halving the substeps changes the samples by far less than
  // the observer errors under test.
  {
    const Trajectory coarse = simulate(arm, n, 50);
    double max_dq = 0.0, max_dqd = 0.0, max_qd = 0.0;
    for (int k = 0; k <= n; ++k) {
      max_dq = std::max(max_dq, (tr.q[k] - coarse.q[k]).cwiseAbs().maxCoeff());
      max_dqd = std::max(max_dqd, (tr.qd[k] - coarse.qd[k]).cwiseAbs().maxCoeff());
      max_qd = std::max(max_qd, tr.qd[k].cwiseAbs().maxCoeff());
    }
    std::printf("2-link: max |qd| %.1f rad/s; RK4 h vs 2h: |dq| %.2g rad, |dqd| %.2g rad/s\n",
                max_qd, max_dq, max_dqd);
    EXPECT_LT(max_dqd, 1e-11);  // measured 9e-13 rad/s
    EXPECT_GT(max_qd, 5.0);  // it does swing hard
  }

  const RmsTriple exact = observer_rms(arm, tr.q, tr.qd, tr.tau);

  // Quantized encoders (2e-4 rad) and backward-differenced velocities.
  const double quantum = 2e-4;
  std::vector<Eigen::Vector2d> q_m(tr.q.size()), qd_m(tr.q.size());
  for (std::size_t k = 0; k < tr.q.size(); ++k) {
    q_m[k] = (tr.q[k] / quantum).array().round() * quantum;
    qd_m[k] = k == 0 ? Eigen::Vector2d::Zero() : Eigen::Vector2d((q_m[k] - q_m[k - 1]) / kDt);
  }
  const RmsTriple quant = observer_rms(arm, q_m, qd_m, tr.tau);

  const double ratio_exact = exact.continuous / exact.discrete;
  const double ratio_quant = quant.continuous / quant.discrete;
  std::printf("2-link exact samples:    RMS continuous %.4g, discrete %.4g, integral %.4g N m; "
              "continuous/discrete %.2f, integral/discrete %.3f\n",
              exact.continuous, exact.discrete, exact.integral, ratio_exact,
              exact.integral / exact.discrete);
  std::printf("2-link quantized 2e-4:   RMS continuous %.4g, discrete %.4g, integral %.4g N m; "
              "continuous/discrete %.2f, integral/discrete %.3f\n",
              quant.continuous, quant.discrete, quant.integral, ratio_quant,
              quant.integral / quant.discrete);

  // Measured: exact 0.931 / 0.0582 / 0.0584 N m (ratio 16.0, integral/discrete 1.004);
  // quantized 1.774 / 1.554 / 1.631 N m (ratio 1.14, integral/discrete 1.05).
  // The paper's claim, on exact samples: at least 10x better.
  EXPECT_LE(exact.discrete, 0.1 * exact.continuous);
  EXPECT_NEAR(exact.integral / exact.discrete, 1.0, 0.1);
  // With quantization the gap shrinks but the discrete observer still wins.
  EXPECT_LT(ratio_quant, ratio_exact);
  EXPECT_GT(ratio_quant, 1.0);
}

// ---------------------------------------------------------------------------------------------
TEST(Observer, NamesRoundTripAndUnknownNameThrows) {
  for (ObserverKind k : {ObserverKind::kContinuous, ObserverKind::kDiscrete, ObserverKind::kIntegral}) {
    EXPECT_EQ(fe::observer_kind_from_name(fe::observer_kind_name(k)), k);
  }
  try {
    fe::observer_kind_from_name("kalman");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("\"kalman\""), std::string::npos) << e.what();
  }
}

TEST(Observer, CutoffConversionAndGains) {
  EXPECT_DOUBLE_EQ(fe::cutoff_hz_to_lambda(15.0), 30.0 * kPi);
  fe::MomentumObserver obs(params(ObserverKind::kDiscrete), 3);
  EXPECT_DOUBLE_EQ(obs.gamma(), std::exp(-30.0 * kPi * kDt));
  EXPECT_DOUBLE_EQ(obs.beta(), (1.0 - obs.gamma()) / (obs.gamma() * kDt));
  // beta = lambda (exp(lambda dt) - 1) / (lambda dt): 4.9 % above lambda at 15 Hz, 1 kHz.
  const double x = obs.lambda() * kDt;
  EXPECT_NEAR(obs.beta() / obs.lambda(), std::expm1(x) / x, 1e-12);
  EXPECT_NEAR(obs.beta() / obs.lambda(), 1.0486, 1e-4);
}

TEST(Observer, ParameterValidationNamesParameterAndValue) {
  const auto expect_throw = [](const fe::ObserverParams& p, int nu, const std::string& name,
                               const std::string& value) {
    try {
      fe::MomentumObserver obs(p, nu);
      FAIL() << "no throw for " << name;
    } catch (const std::invalid_argument& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(name), std::string::npos) << msg;
      EXPECT_NE(msg.find(value), std::string::npos) << msg;
    }
  };
  expect_throw(params(ObserverKind::kDiscrete, -1.0), 1, "parameter cutoff_hz ", "-1");
  expect_throw(params(ObserverKind::kDiscrete, 0.0), 1, "parameter cutoff_hz ", "0");
  expect_throw(params(ObserverKind::kDiscrete, std::nan("")), 1, "parameter cutoff_hz ", "nan");
  expect_throw(params(ObserverKind::kDiscrete, 500.0), 1, "parameter cutoff_hz ", "500");
  expect_throw(params(ObserverKind::kIntegral, 160.0), 1, "parameter cutoff_hz ", "160");
  expect_throw(params(ObserverKind::kDiscrete, 15.0, 0.0), 1, "parameter sample_period ", "0");
  expect_throw(params(ObserverKind::kDiscrete), 0, "nu", "0");
  expect_throw(params(static_cast<ObserverKind>(7)), 1, "parameter observer = 7 is invalid: must be 0 (continuous), 1 (discrete) or 2 (integral)", "7");
  EXPECT_NO_THROW(fe::MomentumObserver(params(ObserverKind::kIntegral, 150.0), 1));
  EXPECT_NO_THROW(fe::MomentumObserver(params(ObserverKind::kDiscrete, 160.0), 1));
}

TEST(Observer, CopyAndSaveLoadAreFullSnapshots) {
  const OneDof r = one_dof_run(800);
  for (ObserverKind kind : {ObserverKind::kContinuous, ObserverKind::kDiscrete, ObserverKind::kIntegral}) {
    fe::MomentumObserver a(params(kind), 1);
    const Eigen::VectorXd zero = scalar(0.0), g = scalar(r.g);
    for (int k = 0; k < 400; ++k) a.update(scalar(r.p[k]), zero, g, scalar(r.Stau[k]));
    fe::MomentumObserver copy = a;
    std::vector<double> saved;
    fe::StateWriter w(saved);
    a.save_state(w);
    fe::MomentumObserver restored(params(kind), 1);
    fe::StateReader rd(saved);
    restored.load_state(rd);
    EXPECT_TRUE(rd.at_end());
    for (int k = 400; k <= 800; ++k) {
      const double ta = a.update(scalar(r.p[k]), zero, g, scalar(r.Stau[k]))[0];
      const double tc = copy.update(scalar(r.p[k]), zero, g, scalar(r.Stau[k]))[0];
      const double tr = restored.update(scalar(r.p[k]), zero, g, scalar(r.Stau[k]))[0];
      ASSERT_EQ(ta, tc);  // bit-identical
      ASSERT_EQ(ta, tr);
    }
    // A snapshot of another size is refused.
    fe::MomentumObserver other(params(kind), 2);
    fe::StateReader rd2(saved);
    EXPECT_THROW(other.load_state(rd2), std::invalid_argument);
  }
}

TEST(Observer, ResetRestartsFromTheNextSample) {
  fe::MomentumObserver obs(params(ObserverKind::kDiscrete), 1);
  obs.update(scalar(1.0), scalar(0), scalar(0), scalar(0));
  obs.update(scalar(2.0), scalar(0), scalar(0), scalar(0));
  EXPECT_NE(obs.tau_d()[0], 0.0);
  obs.reset();
  EXPECT_FALSE(obs.initialized());
  EXPECT_EQ(obs.update(scalar(5.0), scalar(0), scalar(0), scalar(0))[0], 0.0);
}

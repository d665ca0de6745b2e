// Sensors: encoder quantization and differencing, the velocity low-pass, noise levels, gyro
// bias, determinism and parameter validation.
//
// Tolerances: deterministic checks (quantization, differencing, the low-pass closed form) are
// exact up to floating-point rounding and use bounds about 10x above the measured residual.
// Statistical checks use a fixed seed (so they are deterministic) and bounds of about 6 standard
// errors: the sample standard deviation of N normal draws has a standard error of
// sigma / sqrt(2 N), the sample mean sigma / sqrt(N).
#include "footfall/model/sensors.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace footfall::model {
namespace {

SensorParams quiet_params() {
  SensorParams p;
  p.tau_noise_std = 0;
  p.orientation_noise_std = 0;
  p.gyro_noise_std = 0;
  p.gyro_bias_std = 0;
  p.position_noise_std = 0;
  p.velocity_noise_std = 0;
  return p;
}

// A smoothly varying true state at sample k (varied so that every channel changes).
TrueSample moving_truth(int k, double dt) {
  TrueSample s;
  s.t = k * dt;
  const double t = s.t;
  s.quat_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.3 * std::sin(t), Eigen::Vector3d::UnitZ()) *
                              Eigen::AngleAxisd(0.1 * std::cos(2 * t), Eigen::Vector3d::UnitY()) *
                              Eigen::AngleAxisd(0.05 * t, Eigen::Vector3d::UnitX()));
  s.p_WB = Eigen::Vector3d(0.1 * t, 0.02 * std::sin(t), 0.48 + 0.01 * std::cos(3 * t));
  s.v_WB = Eigen::Vector3d(0.1, 0.02 * std::cos(t), -0.03 * std::sin(3 * t));
  s.w_WB = Eigen::Vector3d(0.2 * std::sin(5 * t), -0.4 * std::cos(t), 0.3);
  for (int j = 0; j < kNumJoints; ++j) {
    s.q[j] = 0.5 * std::sin(0.7 * t + j) + 0.1 * j;
    s.qd[j] = 0.35 * std::cos(0.7 * t + j);
    s.tau_cmd[j] = 20.0 * std::sin(2.0 * t + 0.3 * j);
  }
  return s;
}

// Rotation vector of R_a^-1 R_b (body axes).
Eigen::Vector3d rotation_error(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  const Eigen::AngleAxisd aa(a.conjugate() * b);
  return aa.angle() * aa.axis();
}

struct Stats {
  double n = 0, sum = 0, sum2 = 0;
  void add(double x) {
    n += 1;
    sum += x;
    sum2 += x * x;
  }
  double mean() const { return sum / n; }
  double std() const { return std::sqrt((sum2 - sum * sum / n) / (n - 1)); }
};

TEST(Sensors, DefaultResolutionIsTwoPiOverCountsTimesGear) {
  const Sensors s;
  const double hip = 2 * std::numbers::pi / (4096 * 7.667);
  const double knee = 2 * std::numbers::pi / (4096 * 8.846);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    EXPECT_DOUBLE_EQ(s.resolution()[3 * leg + 0], hip);
    EXPECT_DOUBLE_EQ(s.resolution()[3 * leg + 1], hip);
    EXPECT_DOUBLE_EQ(s.resolution()[3 * leg + 2], knee);
  }
  EXPECT_NEAR(hip, 2.0e-4, 1e-6);
}

TEST(Sensors, QuantizationWithinHalfACountAndOnTheGrid) {
  Sensors s(quiet_params());
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  double worst = 0;  // max |q_meas - q| / resolution
  for (int k = 0; k < 2000; ++k) {
    TrueSample t;
    t.t = k * s.params().dt;
    for (int j = 0; j < kNumJoints; ++j) t.q[j] = angle(gen);
    const MeasuredSample m = s.sample(t);
    for (int j = 0; j < kNumJoints; ++j) {
      const double res = s.resolution()[j];
      const double err = std::abs(m.q[j] - t.q[j]) / res;
      worst = std::max(worst, err);
      ASSERT_LE(err, 0.5 + 1e-9) << "joint " << j << " q " << t.q[j];
      const double counts = m.q[j] / res;
      ASSERT_NEAR(counts, std::round(counts), 1e-9) << "joint " << j;
      ASSERT_EQ(m.q[j], std::round(counts) * res) << "joint " << j;  // bit-exact grid point
    }
  }
  EXPECT_GT(worst, 0.49);  // the bound is reached, i.e. rounding, not truncation or a finer grid
  std::printf("quantization: worst |q_meas - q| = %.6f counts over 24000 angles\n", worst);
}

TEST(Sensors, FirstSampleHasNoVelocity) {
  Sensors s(quiet_params());
  TrueSample t = moving_truth(0, s.params().dt);
  const MeasuredSample m0 = s.sample(t);
  EXPECT_FALSE(m0.qd_valid);
  EXPECT_TRUE(m0.qd.isZero(0));
  const MeasuredSample m1 = s.sample(moving_truth(1, s.params().dt));
  EXPECT_TRUE(m1.qd_valid);
  s.reset();
  EXPECT_FALSE(s.sample(moving_truth(5, s.params().dt)).qd_valid);  // any start time after reset
}

TEST(Sensors, DifferencedRampRateWithinOneCountPerSample) {
  Sensors s(quiet_params());
  const double dt = s.params().dt;
  SensorJointVector rate, q0;
  for (int j = 0; j < kNumJoints; ++j) {
    rate[j] = (j % 2 ? -1.0 : 1.0) * (0.013 + 0.71 * j);  // 0.013 .. 7.8 rad/s, both signs
    q0[j] = 0.1 * j - 0.5;
  }
  const int n = 3000;
  double worst = 0;  // max |qd - rate| in counts per sample
  MeasuredSample first, last;
  for (int k = 0; k < n; ++k) {
    TrueSample t;
    t.t = k * dt;
    t.q = q0 + rate * t.t;
    const MeasuredSample m = s.sample(t);
    if (k == 0) first = m;
    last = m;
    if (k == 0) continue;
    for (int j = 0; j < kNumJoints; ++j) {
      const double per_count = s.resolution()[j] / dt;
      const double err = std::abs(m.qd[j] - rate[j]) / per_count;
      worst = std::max(worst, err);
      ASSERT_LE(err, 1.0 + 1e-6) << "joint " << j << " sample " << k;
      const double counts = m.qd[j] / per_count;  // a whole number of counts per sample
      ASSERT_NEAR(counts, std::round(counts), 1e-9) << "joint " << j;
    }
  }
  // Over the whole run the differences telescope: mean rate is exact to one count per run.
  for (int j = 0; j < kNumJoints; ++j) {
    const double mean = (last.q[j] - first.q[j]) / ((n - 1) * dt);
    EXPECT_NEAR(mean, rate[j], s.resolution()[j] / ((n - 1) * dt));
  }
  std::printf("ramp: worst |qd - rate| = %.4f counts/dt\n", worst);
}

TEST(Sensors, LowPassStepResponseMatchesFirstOrderClosedForm) {
  SensorParams p = quiet_params();
  p.velocity_cutoff_hz = 15.0;  // the paper's observer cutoff
  Sensors s(p);
  const double dt = p.dt;
  const double tau = 1.0 / (2 * std::numbers::pi * p.velocity_cutoff_hz);
  // Joint angles sit a quarter count off the grid and, from sample kStep on, advance by a whole
  // number of counts per sample: the differenced velocity is an exact step from 0 to rate.
  constexpr int kStep = 10, kSteps = 200, kCountsPerSample = 37;
  double worst = 0;
  for (int k = 0; k < kStep + kSteps; ++k) {
    TrueSample t;
    t.t = k * dt;
    const int advance = std::max(0, k - (kStep - 1)) * kCountsPerSample;
    for (int j = 0; j < kNumJoints; ++j) t.q[j] = (100 * j + 0.25 + advance) * s.resolution()[j];
    const MeasuredSample m = s.sample(t);
    if (k == 0) continue;
    // The step covers the interval (t_{kStep-1}, t_kStep]: closed form from t_{kStep-1}.
    const double elapsed = std::max(0.0, t.t - (kStep - 1) * dt);
    for (int j = 0; j < kNumJoints; ++j) {
      const double rate = kCountsPerSample * s.resolution()[j] / dt;
      const double expected = rate * (1.0 - std::exp(-elapsed / tau));
      worst = std::max(worst, std::abs(m.qd[j] - expected) / rate);
      ASSERT_NEAR(m.qd[j], expected, 1e-13 * rate) << "joint " << j << " sample " << k;
    }
  }
  std::printf("low-pass step: worst relative error vs 1 - exp(-t/tau) = %.3g\n", worst);
}

TEST(Sensors, LowPassOffPassesTheDifference) {
  SensorParams p = quiet_params();
  p.velocity_cutoff_hz = 0;
  Sensors s(p);
  TrueSample t;
  s.sample(t);
  t.t = p.dt;
  t.q.setConstant(10 * s.resolution()[2] + 1e-9);  // exactly 10 counts on the knees
  const MeasuredSample m = s.sample(t);
  EXPECT_NEAR(m.qd[2], 10 * s.resolution()[2] / p.dt, 1e-9);
}

TEST(Sensors, NoiseStandardDeviations) {
  SensorParams p;
  p.tau_noise_std = 0.7;
  p.orientation_noise_std = 2e-3;
  p.gyro_noise_std = 3e-2;
  p.gyro_bias_std = 1e-2;
  p.position_noise_std = 4e-3;
  p.velocity_noise_std = 5e-2;
  p.seed = 12345;
  Sensors s(p);
  const int n = 20000;
  Stats tau, ori, gyro, pos, vel;
  for (int k = 0; k < n; ++k) {
    const TrueSample t = moving_truth(k, p.dt);
    const MeasuredSample m = s.sample(t);
    for (int j = 0; j < kNumJoints; ++j) tau.add(m.tau[j] - t.tau_cmd[j]);
    const Eigen::Vector3d e = rotation_error(t.quat_WB, m.quat_WB);
    const Eigen::Vector3d g = m.w_B - t.quat_WB.conjugate() * t.w_WB - s.gyro_bias();
    for (int i = 0; i < 3; ++i) {
      ori.add(e[i]);
      gyro.add(g[i]);
      pos.add(m.p_WB[i] - t.p_WB[i]);
      vel.add(m.v_WB[i] - t.v_WB[i]);
    }
  }
  struct Row {
    const char* name;
    const Stats& st;
    double sigma;
  };
  for (const Row& r :
       {Row{"tau", tau, p.tau_noise_std}, Row{"orientation", ori, p.orientation_noise_std},
        Row{"gyro", gyro, p.gyro_noise_std}, Row{"position", pos, p.position_noise_std},
        Row{"velocity", vel, p.velocity_noise_std}}) {
    const double std_err = 1.0 / std::sqrt(2.0 * r.st.n);  // relative, of the sample std
    std::printf("noise %-11s: %6.0f draws, std %.5g (set %.5g, ratio %.4f), mean %.3g\n", r.name,
                r.st.n, r.st.std(), r.sigma, r.st.std() / r.sigma, r.st.mean());
    EXPECT_NEAR(r.st.std() / r.sigma, 1.0, 6 * std_err) << r.name;
    EXPECT_NEAR(r.st.mean(), 0.0, 6 * r.sigma / std::sqrt(r.st.n)) << r.name;
  }
}

TEST(Sensors, GyroBiasConstantWithinARunAndDrawnPerSeed) {
  SensorParams p = quiet_params();
  p.gyro_bias_std = 5e-3;
  Sensors s(p);
  const Eigen::Vector3d bias = s.gyro_bias();
  EXPECT_GT(bias.norm(), 0.0);
  for (int k = 0; k < 1000; ++k) {
    const TrueSample t = moving_truth(k, p.dt);
    const MeasuredSample m = s.sample(t);
    // Body-frame reading: R_WB^T w_WB plus the same bias every sample.
    const Eigen::Vector3d w_B = t.quat_WB.toRotationMatrix().transpose() * t.w_WB;
    ASSERT_LT((m.w_B - w_B - bias).cwiseAbs().maxCoeff(), 1e-15) << "sample " << k;
  }
  EXPECT_EQ(s.gyro_bias(), bias);
  s.reset();
  EXPECT_EQ(s.gyro_bias(), bias);  // reset restarts the stream: the same bias

  // Across runs (seeds) the bias is N(0, gyro_bias_std^2) per axis.
  Stats across;
  for (std::uint64_t seed = 0; seed < 2000; ++seed) {
    p.seed = seed;
    const Sensors r(p);
    for (int i = 0; i < 3; ++i) across.add(r.gyro_bias()[i]);
  }
  std::printf("gyro bias over 2000 seeds: std %.5g (set %.5g), mean %.3g\n", across.std(),
              p.gyro_bias_std, across.mean());
  EXPECT_NEAR(across.std() / p.gyro_bias_std, 1.0, 6 / std::sqrt(2.0 * across.n));
}

TEST(Sensors, NoiselessChannelsPassTruth) {
  Sensors s(quiet_params());
  for (int k = 0; k < 100; ++k) {
    const TrueSample t = moving_truth(k, s.params().dt);
    const MeasuredSample m = s.sample(t);
    EXPECT_EQ(m.t, t.t);
    EXPECT_EQ(m.tau, t.tau_cmd);
    EXPECT_EQ(m.p_WB, t.p_WB);
    EXPECT_EQ(m.v_WB, t.v_WB);
    EXPECT_LT(m.quat_WB.angularDistance(t.quat_WB), 1e-12);
  }
}

bool bit_identical(const MeasuredSample& a, const MeasuredSample& b) {
  auto same = [](const auto& x, const auto& y) {
    return std::memcmp(x.data(), y.data(), sizeof(double) * static_cast<std::size_t>(x.size())) ==
           0;
  };
  return std::memcmp(&a.t, &b.t, sizeof a.t) == 0 && a.qd_valid == b.qd_valid && same(a.q, b.q) &&
         same(a.qd, b.qd) && same(a.tau, b.tau) && same(a.quat_WB.coeffs(), b.quat_WB.coeffs()) &&
         same(a.w_B, b.w_B) && same(a.p_WB, b.p_WB) && same(a.v_WB, b.v_WB);
}

std::vector<MeasuredSample> run(Sensors& s, int n) {
  std::vector<MeasuredSample> out;
  for (int k = 0; k < n; ++k) out.push_back(s.sample(moving_truth(k, s.params().dt)));
  return out;
}

TEST(Sensors, DeterministicPerSeed) {
  SensorParams p;
  p.velocity_cutoff_hz = 15;
  p.seed = 42;
  Sensors a(p), b(p);
  const auto ra = run(a, 1000), rb = run(b, 1000);
  for (std::size_t k = 0; k < ra.size(); ++k) ASSERT_TRUE(bit_identical(ra[k], rb[k])) << k;

  a.reset();  // the same stream again
  const auto ra2 = run(a, 1000);
  for (std::size_t k = 0; k < ra.size(); ++k) ASSERT_TRUE(bit_identical(ra[k], ra2[k])) << k;

  p.seed = 43;
  Sensors c(p);
  const auto rc = run(c, 1000);
  int differing = 0;
  for (std::size_t k = 0; k < ra.size(); ++k) {
    differing += ra[k].tau != rc[k].tau;
    EXPECT_EQ(ra[k].q, rc[k].q);  // encoders have no noise
  }
  EXPECT_EQ(differing, 1000);
  EXPECT_NE(a.gyro_bias(), c.gyro_bias());
}

TEST(Sensors, ZeroNoiseOnOneChannelLeavesTheOthersUnchanged) {
  SensorParams p;
  p.seed = 9;
  Sensors a(p);
  p.tau_noise_std = 0;  // every draw is still made
  Sensors b(p);
  const auto ra = run(a, 50), rb = run(b, 50);
  for (std::size_t k = 0; k < ra.size(); ++k) {
    EXPECT_EQ(ra[k].w_B, rb[k].w_B);
    EXPECT_EQ(ra[k].p_WB, rb[k].p_WB);
    EXPECT_EQ(ra[k].v_WB, rb[k].v_WB);
  }
}

// The exception message from constructing Sensors with p.
std::string construct_error(const SensorParams& p) {
  try {
    Sensors s(p);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no exception)";
}

TEST(Sensors, ValidationNamesTheParameterAndValue) {
  const SensorParams ok;
  EXPECT_NO_THROW(ok.validate());
  struct Case {
    void (*set)(SensorParams&);
    const char* expected;
  };
  const Case cases[] = {
      {[](SensorParams& p) { p.dt = -0.001; },
       "SensorParams.dt must be finite and > 0 (got -0.001)"},
      {[](SensorParams& p) { p.dt = 0; }, "SensorParams.dt must be finite and > 0 (got 0)"},
      {[](SensorParams& p) { p.encoder_counts_per_motor_rev = 0; },
       "SensorParams.encoder_counts_per_motor_rev must be > 0 (got 0)"},
      {[](SensorParams& p) { p.gear_ratio[4] = 0; },
       "SensorParams.gear_ratio[4] (FL hip) must be finite and > 0 (got 0)"},
      {[](SensorParams& p) { p.gear_ratio[11] = -8.846; },
       "SensorParams.gear_ratio[11] (RL knee) must be finite and > 0 (got -8.846)"},
      {[](SensorParams& p) { p.velocity_cutoff_hz = -15; },
       "SensorParams.velocity_cutoff_hz must be finite and >= 0 (got -15)"},
      {[](SensorParams& p) { p.tau_noise_std = std::nan(""); },
       "SensorParams.tau_noise_std must be finite and >= 0 (got nan)"},
      {[](SensorParams& p) { p.orientation_noise_std = -1; },
       "SensorParams.orientation_noise_std must be finite and >= 0 (got -1)"},
      {[](SensorParams& p) { p.gyro_noise_std = -1; },
       "SensorParams.gyro_noise_std must be finite and >= 0 (got -1)"},
      {[](SensorParams& p) { p.gyro_bias_std = std::numeric_limits<double>::infinity(); },
       "SensorParams.gyro_bias_std must be finite and >= 0 (got inf)"},
      {[](SensorParams& p) { p.position_noise_std = -0.5; },
       "SensorParams.position_noise_std must be finite and >= 0 (got -0.5)"},
      {[](SensorParams& p) { p.velocity_noise_std = -2; },
       "SensorParams.velocity_noise_std must be finite and >= 0 (got -2)"},
  };
  for (const Case& c : cases) {
    SensorParams p;
    c.set(p);
    EXPECT_EQ(construct_error(p), c.expected);
  }
}

TEST(Sensors, SampleRejectsBadTimingAndInputs) {
  Sensors s(quiet_params());
  TrueSample t;
  t.t = 1.0;
  s.sample(t);
  t.t = 1.002;  // a skipped sample
  try {
    s.sample(t);
    FAIL() << "no exception for a skipped sample";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("must be dt = 0.001 s apart"), std::string::npos)
        << e.what();
  }
  t.t = 1.001;
  EXPECT_NO_THROW(s.sample(t));  // the failed call changed nothing

  TrueSample bad = t;
  bad.t = 1.002;
  bad.quat_WB.coeffs() << 0, 0, 0, 2;
  EXPECT_THROW(s.sample(bad), std::invalid_argument);
  bad = t;
  bad.t = 1.002;
  bad.q[3] = std::nan("");
  try {
    s.sample(bad);
    FAIL() << "no exception for a NaN joint angle";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("TrueSample.q is not finite"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace footfall::model

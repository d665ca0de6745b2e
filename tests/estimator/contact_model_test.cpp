// Contact models, Kalman fusion and hysteresis (contact_model.hpp).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>

#include "footfall/estimator/contact_model.hpp"

namespace fe = footfall::estimator;

TEST(ContactModels, TableOneValues) {
  const fe::PhaseModelParams ph;  // Table I: means 0 / 1, variances 0.05
  // Values from the formulas by hand (Python math.erf).
  EXPECT_NEAR(fe::phase_contact_probability(true, 0.5, ph), 0.9746526813225317, 1e-15);
  EXPECT_NEAR(fe::phase_contact_probability(true, 0.1, ph), 0.6726110799325948, 1e-15);
  EXPECT_NEAR(fe::phase_contact_probability(false, 0.8, ph), 0.18571999443691628, 1e-15);
  // At the switch points both branches give even odds.
  EXPECT_NEAR(fe::phase_contact_probability(true, 0.0, ph), 0.5, 1e-5);
  EXPECT_NEAR(fe::phase_contact_probability(false, 1.0, ph), 0.5, 1e-5);
  // With Table I's symmetric parameters the swing branch is 1 - the stance branch.
  for (double phi = -0.2; phi <= 1.2; phi += 0.01) {
    EXPECT_NEAR(fe::phase_contact_probability(false, phi, ph),
                1.0 - fe::phase_contact_probability(true, phi, ph), 1e-15);
  }
  const fe::HeightModelParams hm;  // mu 0 m, var 0.1 m^2
  EXPECT_DOUBLE_EQ(fe::height_contact_probability(0.0, hm), 0.5);
  EXPECT_NEAR(fe::height_contact_probability(-0.05, hm), 0.5628164694185541, 1e-15);
  EXPECT_NEAR(fe::height_contact_probability(-std::sqrt(0.1), hm), 0.8413447460685429, 1e-15);
  EXPECT_LT(fe::height_contact_probability(0.1, hm), 0.5);  // higher foot, less likely
  const fe::ForceModelParams fm;  // mu 40 N, var 25 N^2
  EXPECT_DOUBLE_EQ(fe::force_contact_probability(40.0, fm), 0.5);
  EXPECT_NEAR(fe::force_contact_probability(47.0, fm), 0.9192433407662289, 1e-15);
  EXPECT_NEAR(fe::force_contact_probability(45.0, fm), 0.8413447460685429, 1e-15);
  EXPECT_LT(fe::force_contact_probability(0.0, fm), 1e-14);
}

TEST(ContactModels, PhaseModelIsClampedWhereTheErfSumIsNoProbability) {
  fe::PhaseModelParams ph;
  ph.var_c0 = 0.001;  // sharp touchdown, vague lift-off
  ph.var_c1 = 1.0;
  const double phi = -0.5;
  const double raw = 0.5 * (std::erf((phi - ph.mu_c0) / std::sqrt(2 * ph.var_c0)) +
                            std::erf((ph.mu_c1 - phi) / std::sqrt(2 * ph.var_c1)));
  ASSERT_LT(raw, -0.05);  // the printed form goes negative here (-0.067)
  EXPECT_EQ(fe::phase_contact_probability(true, phi, ph), 0.0);
  ph = {};
  ph.mu_cbar0 = 0.9;  // unordered swing means: the erf sum exceeds 1
  ph.mu_cbar1 = 0.1;
  EXPECT_EQ(fe::phase_contact_probability(false, 0.5, ph), 1.0);
}

TEST(ContactFusion, OneUpdateMatchesHandComputation) {
  // Defaults: Sigma_w = 0.998, Sigma_v1 = 0.841, Sigma_v2 = 0.930 (per leg), u = 0.3,
  // z1 = 0.6, z2 = 0.9. By hand:
  //   S = H Sigma- H^T + Sigma_v = [[1.839, 0.998], [0.998, 1.928]], det S = 2.549588
  //   K = 0.998 [1, 1] S^-1 = 0.998 [0.930, 0.841] / 2.549588 = [0.3640352873, 0.3291975017]
  //   x+ = 0.3 + K [0.6 - 0.3; 0.9 - 0.3] = 0.3 + 0.1092105862 + 0.1975185010 = 0.6067290872
  //   Sigma+ = (1 - K1 - K2) 0.998 = 0.3061536766
  const fe::ContactFusion fusion;
  EXPECT_NEAR(fusion.fuse(0.3, 0.6, 0.9), 0.6067290872, 1e-10);
  EXPECT_NEAR(fusion.posterior_variance(), 0.3061536766, 1e-10);
  EXPECT_NEAR(fusion.weight_phase() + fusion.weight_height() + fusion.weight_force(), 1.0, 1e-15);
  // The closed-form weights are the gain's: K1 = w_height, K2 = w_force.
  EXPECT_NEAR(fusion.weight_height(), 0.3640352873, 1e-10);
  EXPECT_NEAR(fusion.weight_force(), 0.3291975017, 1e-10);
}

namespace {

// Eqs. 12, 13, 17 (with the inverse), 18, 19 with full 4 x 4 / 8 x 8 matrices.
struct GeneralKalman {
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero(), B = Eigen::Matrix4d::Identity();
  Eigen::Matrix<double, 8, 4> H;
  Eigen::Matrix4d Sigma_w;
  Eigen::Matrix<double, 8, 8> Sigma_v = Eigen::Matrix<double, 8, 8>::Zero();
  Eigen::Vector4d x = Eigen::Vector4d::Zero();
  Eigen::Matrix4d Sigma = Eigen::Matrix4d::Identity();

  explicit GeneralKalman(const fe::FusionParams& p) {
    H << Eigen::Matrix4d::Identity(), Eigen::Matrix4d::Identity();
    Sigma_w = p.var_w * Eigen::Matrix4d::Identity();
    Sigma_v.topLeftCorner<4, 4>() = p.var_v1 * Eigen::Matrix4d::Identity();
    Sigma_v.bottomRightCorner<4, 4>() = p.var_v2 * Eigen::Matrix4d::Identity();
  }
  void step(const Eigen::Vector4d& u, const Eigen::Vector4d& z1, const Eigen::Vector4d& z2) {
    const Eigen::Vector4d x_pred = A * x + B * u;
    const Eigen::Matrix4d S_pred = A * Sigma * A.transpose() + Sigma_w;
    Eigen::Matrix<double, 8, 1> z;
    z << z1, z2;
    const Eigen::Matrix<double, 8, 8> S = H * S_pred * H.transpose() + Sigma_v;
    const Eigen::Matrix<double, 4, 8> K = S_pred * H.transpose() * S.inverse();
    x = x_pred + K * (z - H * x_pred);
    Sigma = (Eigen::Matrix4d::Identity() - K * H) * S_pred;
  }
};

}  // namespace

TEST(ContactFusion, ClosedFormEqualsGeneralMatrixKalman) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const fe::FusionParams& fp :
       {fe::FusionParams{}, fe::FusionParams{0.2, 1.5, 0.05}, fe::FusionParams{3.0, 0.4, 0.9}}) {
    fe::ContactModelParams cp;
    cp.fusion = fp;
    const fe::ContactFusion fusion(cp);
    GeneralKalman kf(fp);
    double max_err = 0.0;
    for (int k = 0; k < 200; ++k) {
      Eigen::Vector4d u, z1, z2;
      for (int i = 0; i < 4; ++i) {
        u[i] = unit(rng);
        z1[i] = unit(rng);
        z2[i] = unit(rng);
      }
      kf.step(u, z1, z2);
      for (int i = 0; i < 4; ++i) {
        max_err = std::max(max_err, std::abs(kf.x[i] - fusion.fuse(u[i], z1[i], z2[i])));
        max_err = std::max(max_err, std::abs(kf.Sigma(i, i) - fusion.posterior_variance()));
      }
      // The legs decouple: off-diagonal posterior covariance stays zero.
      EXPECT_LT((kf.Sigma - Eigen::Matrix4d(kf.Sigma.diagonal().asDiagonal())).cwiseAbs().maxCoeff(),
                1e-14);
    }
    std::printf("closed form vs 8x8 Kalman (var_w %.3g): max |difference| %.3g\n", fp.var_w, max_err);
    EXPECT_LT(max_err, 5e-15);  // measured 3.3e-16
  }
}

TEST(ContactFusion, ProbabilityStaysInUnitIntervalOverRandomInputs) {
  std::mt19937_64 rng(2018);
  std::uniform_real_distribution<double> phi_d(-0.5, 1.5), z_d(-2.0, 2.0), f_d(-2000.0, 2000.0);
  std::uniform_real_distribution<double> mean_d(-1.0, 2.0), var_d(1e-6, 10.0), cov_d(1e-6, 100.0);
  std::bernoulli_distribution coin(0.5);
  double lo = 1.0, hi = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    fe::ContactModelParams cp;
    if (trial > 0) {  // trial 0 keeps the defaults
      cp.phase = {mean_d(rng), var_d(rng), mean_d(rng), var_d(rng),
                  mean_d(rng), var_d(rng), mean_d(rng), var_d(rng)};
      cp.height = {z_d(rng), var_d(rng)};
      cp.force = {f_d(rng) / 10.0, var_d(rng) * 100.0};
      cp.fusion = {cov_d(rng), cov_d(rng), cov_d(rng)};
    }
    const fe::ContactFusion fusion(cp);
    for (int k = 0; k < 500; ++k) {
      const auto pc = fusion.evaluate(coin(rng), phi_d(rng), z_d(rng), f_d(rng));
      for (double v : {pc.phase, pc.height, pc.force, pc.fused}) {
        ASSERT_TRUE(std::isfinite(v));
        ASSERT_GE(v, 0.0);
        ASSERT_LE(v, 1.0);
      }
      lo = std::min(lo, pc.fused);
      hi = std::max(hi, pc.fused);
    }
  }
  EXPECT_LT(lo, 0.05);  // the inputs did cover the range
  EXPECT_GT(hi, 0.95);
  // Extreme measurements saturate the models, never leave [0, 1].
  const fe::ContactFusion fusion;
  for (double big : {1e300, -1e300}) {
    const auto pc = fusion.evaluate(true, big, big, big);
    EXPECT_GE(pc.fused, 0.0);
    EXPECT_LE(pc.fused, 1.0);
  }
}

TEST(ContactFusion, ParameterValidationNamesParameterAndValue) {
  const auto expect_throw = [](const fe::ContactModelParams& p, const std::string& name,
                               const std::string& value) {
    try {
      fe::ContactFusion f(p);
      FAIL() << "no throw for " << name;
    } catch (const std::invalid_argument& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(name), std::string::npos) << msg;
      EXPECT_NE(msg.find(value), std::string::npos) << msg;
    }
  };
  fe::ContactModelParams p;
  p.height.var_zg_m2 = 0.0;
  expect_throw(p, "parameter height.variance ", "= 0 ");
  p = {};
  p.force.var_fc_N2 = -25.0;
  expect_throw(p, "parameter force.variance ", "-25");
  p = {};
  p.phase.var_c1 = std::numeric_limits<double>::infinity();
  expect_throw(p, "parameter phase.var_c1", "inf");
  p = {};
  p.phase.mu_cbar0 = 3.5;
  expect_throw(p, "parameter phase.mu_cbar0", "3.5");
  p = {};
  p.fusion.var_v2 = 0.0;
  expect_throw(p, "parameter fusion.var_v2", "0");
  p = {};
  p.height.mu_zg_m = std::nan("");
  expect_throw(p, "parameter height.mean ", "nan");
}

// ---------------------------------------------------------------------------------------------
namespace {
int count_switches(const fe::HysteresisParams& hp, const std::vector<double>& p) {
  fe::Hysteresis h(hp);
  int switches = 0;
  bool prev = h.state();
  for (double v : p) {
    const bool s = h.update(v);
    switches += s != prev;
    prev = s;
  }
  return switches;
}
}  // namespace

TEST(Hysteresis, NoChatterOnNoisyProbabilityNearThreshold) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> noise(-0.045, 0.045);  // spread 0.09 < band 0.1
  const fe::HysteresisParams band;  // on 0.5, off 0.4
  fe::HysteresisParams single;
  single.on_level = single.off_level = 0.45;  // eq. 26 with one threshold

  // Hovering in the middle of the band: no switch at all, while one threshold chatters.
  std::vector<double> hover(10000);
  for (double& v : hover) v = 0.45 + noise(rng);
  EXPECT_EQ(count_switches(band, hover), 0);
  const int single_switches = count_switches(single, hover);
  std::printf("noisy P(c) at 0.45: %d switches with one threshold, 0 with the band\n",
              single_switches);
  EXPECT_GT(single_switches, 1000);

  // A slow rise and fall through the band with the same noise: exactly one on, one off.
  std::vector<double> ramp;
  for (int k = 0; k < 4000; ++k) {
    const double trend = k < 2000 ? 0.2 + 0.5 * k / 2000.0 : 0.7 - 0.5 * (k - 2000) / 2000.0;
    ramp.push_back(trend + noise(rng));
  }
  EXPECT_EQ(count_switches(band, ramp), 2);
  EXPECT_GT(count_switches(single, ramp), 2);
}

TEST(Hysteresis, LevelsAreStrictOnAndInclusiveOff) {
  fe::Hysteresis h;  // on 0.5, off 0.4
  EXPECT_FALSE(h.update(0.5));     // not > on
  EXPECT_TRUE(h.update(0.5000001));
  EXPECT_TRUE(h.update(0.4000001));
  EXPECT_FALSE(h.update(0.4));     // <= off
  EXPECT_FALSE(h.update(std::nan("")));  // NaN keeps the state
  h.set_state(true);
  EXPECT_TRUE(h.update(std::nan("")));
}

TEST(Hysteresis, ParameterValidation) {
  const auto msg_of = [](const fe::HysteresisParams& p) {
    try {
      fe::Hysteresis h(p);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(msg_of({1.5, 0.4}).find("hysteresis.on_level = 1.5"), std::string::npos);
  EXPECT_NE(msg_of({0.5, 0.6}).find("hysteresis.off_level = 0.6"), std::string::npos);
  EXPECT_NE(msg_of({0.5, -0.1}).find("hysteresis.off_level = -0.1"), std::string::npos);
  EXPECT_EQ(msg_of({0.5, 0.5}), "");  // one threshold is allowed (eq. 26)
}

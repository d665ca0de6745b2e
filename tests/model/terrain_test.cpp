// Terrain height fields against closed forms, finite differences and their stated statistics.
// Tolerance rule: about 10x the measured residual (printed where it is not exact), or a
// statistical bound of several seed-to-seed standard deviations for the rough terrain.
#include "footfall/model/terrain.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <iostream>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace footfall::model {
namespace {

constexpr double kPi = std::numbers::pi;

// Normal from central finite differences of height(): the check that gradient() and normal()
// agree with the height field they describe.
Eigen::Vector3d fd_normal(const Terrain& t, double x, double y, double step = 1e-6) {
  const double hx = (t.height(x + step, y) - t.height(x - step, y)) / (2 * step);
  const double hy = (t.height(x, y + step) - t.height(x, y - step)) / (2 * step);
  return Eigen::Vector3d(-hx, -hy, 1.0).normalized();
}

// Worst |normal - fd normal| over seeded random points in [lo, hi]^2; also checks that
// height/gradient/sample agree exactly and that the normal is a unit vector pointing up.
double max_fd_normal_error(const Terrain& t, double lo, double hi, int n = 2000,
                           std::function<bool(double, double)> skip = {}) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(lo, hi);
  double worst = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = u(rng), y = u(rng);
    if (skip && skip(x, y)) continue;
    const TerrainSample s = t.sample(x, y);
    EXPECT_EQ(s.height, t.height(x, y));
    EXPECT_EQ(s.gradient, t.gradient(x, y));
    const Eigen::Vector3d n = t.normal(x, y);
    EXPECT_NEAR(n.norm(), 1.0, 1e-15);
    EXPECT_GT(n.z(), 0.0);
    worst = std::max(worst, (n - fd_normal(t, x, y)).cwiseAbs().maxCoeff());
  }
  return worst;
}

template <typename F>
void expect_invalid(F&& make, const std::string& needle) {
  try {
    make();
    ADD_FAILURE() << "no std::invalid_argument; expected a message naming '" << needle << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos)
        << "message '" << e.what() << "' does not name '" << needle << "'";
  }
}

// ---------------------------------------------------------------------------------------------

TEST(Terrain, FlatIsConstantWithUpNormal) {
  const FlatTerrain t({0.3});
  for (double x : {-10.0, 0.0, 3.5})
    for (double y : {-2.0, 0.0, 7.0}) {
      EXPECT_EQ(t.height(x, y), 0.3);
      EXPECT_EQ(t.normal(x, y), Eigen::Vector3d::UnitZ());
      EXPECT_EQ(t.gradient(x, y), Eigen::Vector2d::Zero());
    }
}

TEST(Terrain, SlopeAlongXMatchesClosedForm) {
  const double a = 0.2;
  const SlopeTerrain t(SlopeParams::incline_along_x(a, 0.1));
  const Eigen::Vector3d n_expected(-std::sin(a), 0.0, std::cos(a));
  for (double x : {-3.0, 0.0, 1.25})
    for (double y : {-1.0, 4.0}) {
      EXPECT_NEAR(t.height(x, y), 0.1 + x * std::tan(a), 1e-15);
      EXPECT_NEAR((t.normal(x, y) - n_expected).norm(), 0.0, 1e-15);
    }
}

TEST(Terrain, SlopeFromNormalMatchesPlaneEquation) {
  SlopeParams p;
  p.normal = Eigen::Vector3d(0.1, -0.2, 0.9);  // not normalized on purpose
  p.height_at_origin = -0.05;
  const SlopeTerrain t(p);
  const Eigen::Vector3d n = p.normal.normalized();
  EXPECT_NEAR((t.plane_normal() - n).norm(), 0.0, 1e-15);
  for (double x : {-2.0, 0.5, 3.0})
    for (double y : {-1.5, 2.0}) {
      // Points on the plane satisfy n . (p - p0) = 0 with p0 = (0, 0, h0).
      const Eigen::Vector3d on_plane(x, y, t.height(x, y));
      EXPECT_NEAR(n.dot(on_plane - Eigen::Vector3d(0, 0, p.height_at_origin)), 0.0, 1e-15);
      EXPECT_NEAR((t.normal(x, y) - n).norm(), 0.0, 1e-15);
    }
}

TEST(Terrain, StepUpAndDownEdgeProfile) {
  for (const double after : {0.08, -0.06}) {  // up, then down
    StepParams p;
    p.x_edge = 1.0;
    p.height_before = 0.02;
    p.height_after = after;
    p.smoothing_width = 0.04;
    const StepTerrain t(p);
    const double dh = after - 0.02, w = p.smoothing_width;
    EXPECT_EQ(t.height(-5.0, 0.3), 0.02);
    EXPECT_EQ(t.height(1.0 - w / 2, 0.0), 0.02);  // smoothing band starts exactly here
    EXPECT_EQ(t.height(1.0 + w / 2, 0.0), after);
    EXPECT_EQ(t.height(9.0, -2.0), after);
    EXPECT_NEAR(t.height(1.0, 0.0), 0.02 + dh / 2, 1e-15);  // mid-edge: mean of the levels
    // Peak slope 15/8 dh/w at the edge; normal tilts away from the riser.
    EXPECT_NEAR(t.gradient(1.0, 0.0).x(), 15.0 / 8.0 * dh / w, 1e-12);
    EXPECT_EQ(t.gradient(1.0, 0.0).y(), 0.0);
    EXPECT_LT(t.normal(1.0, 0.0).x() * dh, 0.0);
    EXPECT_EQ(t.normal(0.5, 0.0), Eigen::Vector3d::UnitZ());
    // Monotone across the band.
    double prev = t.height(1.0 - w, 0.0);
    for (double x = 1.0 - w; x <= 1.0 + w; x += w / 50) {
      const double h = t.height(x, 0.0);
      EXPECT_GE((h - prev) * dh, -1e-15);
      prev = h;
    }
  }
}

TEST(Terrain, SharpStepIsAJumpAtTheEdge) {
  StepParams p;
  p.x_edge = 0.5;
  p.height_before = 0.0;
  p.height_after = 0.1;
  p.smoothing_width = 0.0;
  const StepTerrain t(p);
  EXPECT_EQ(t.height(std::nextafter(0.5, 0.0), 0.0), 0.0);
  EXPECT_EQ(t.height(0.5, 0.0), 0.1);  // the edge belongs to the upper level
  EXPECT_EQ(t.normal(0.5, 0.0), Eigen::Vector3d::UnitZ());
}

TEST(Terrain, BoxesPlateauEdgesAndOverlapMax) {
  BoxesParams p;
  p.base_height = 0.01;
  p.edge_width = 0.02;
  p.blocks = {Block{0.0, 1.0, 0.0, 1.0, 0.11},   // 10 cm block
              Block{0.5, 1.5, 0.5, 1.5, 0.16}};  // overlapping, 5 cm higher
  const BoxesTerrain t(p);
  EXPECT_EQ(t.height(-1.0, -1.0), 0.01);          // outside
  EXPECT_EQ(t.height(0.25, 0.25), 0.11);          // block 0 plateau
  EXPECT_EQ(t.height(1.25, 1.25), 0.16);          // block 1 plateau
  EXPECT_EQ(t.height(0.75, 0.75), 0.16);          // overlap: the higher block
  EXPECT_NEAR(t.height(0.0, 0.25), 0.06, 1e-15);  // on block 0's edge: half way up
  EXPECT_EQ(t.height(-0.01, 0.25), 0.01);         // w/2 outside: base
  EXPECT_EQ(t.height(0.01, 0.25), 0.11);          // w/2 inside: top
  EXPECT_EQ(t.normal(0.25, 0.25), Eigen::Vector3d::UnitZ());
  EXPECT_LT(t.normal(0.0, 0.25).x(), -0.5);  // edge at x_min faces -x
  EXPECT_GT(t.normal(0.25, 1.0).y(), 0.5);   // edge at y_max faces +y

  p.edge_width = 0.0;  // sharp: closed footprint
  const BoxesTerrain sharp(p);
  EXPECT_EQ(sharp.height(0.0, 0.0), 0.11);
  EXPECT_EQ(sharp.height(std::nextafter(0.0, -1.0), 0.0), 0.01);
  EXPECT_EQ(sharp.height(1.5, 1.5), 0.16);
  EXPECT_EQ(sharp.normal(0.0, 0.0), Eigen::Vector3d::UnitZ());
}

TEST(Terrain, NormalsMatchFiniteDifferenceGradients) {
  StepParams sp;
  sp.x_edge = 0.3;
  sp.height_after = 0.07;
  sp.smoothing_width = 0.02;
  BoxesParams bp;
  bp.edge_width = 0.03;
  bp.blocks = {Block{-0.4, 0.1, -0.3, 0.2, 0.05}, Block{0.3, 0.6, 0.25, 0.5, 0.12}};  // disjoint
  SlopeParams slope;
  slope.normal = Eigen::Vector3d(0.2, 0.3, 1.0);
  RoughParams rp;
  rp.amplitude = 0.02;
  rp.correlation_length = 0.15;
  const auto rough = std::make_shared<RoughTerrain>(rp);
  const auto step = std::make_shared<StepTerrain>(sp);
  const CompositeTerrain composite({rough, step});

  struct Case {
    const char* name;
    const Terrain& t;
  };
  const SlopeTerrain slope_t(slope);
  const BoxesTerrain boxes_t(bp);
  const Case cases[] = {{"slope", slope_t},
                        {"step", *step},
                        {"boxes", boxes_t},
                        {"rough", *rough},
                        {"rough+step", composite}};
  for (const auto& c : cases) {
    // Points concentrated around the features (edges at |x|, |y| < 1).
    const double err = max_fd_normal_error(c.t, -0.7, 0.7);
    std::cout << "[ measured ] fd normal error " << c.name << ": " << err << "\n";
    EXPECT_LT(err, 1e-6) << c.name;  // measured <= 1e-8
  }
}

// ---------------------------------------------------------------------------------------------

TEST(RoughTerrain, SameSeedIsBitIdenticalOtherSeedDiffers) {
  RoughParams p;
  p.seed = 12345;
  const RoughTerrain a(p), b(p);
  p.seed = 12346;
  const RoughTerrain c(p);
  double max_diff = 0.0;
  for (int i = 0; i < 200; ++i) {
    const double x = -3.0 + 0.031 * i, y = 1.7 - 0.017 * i;
    const TerrainSample sa = a.sample(x, y), sb = b.sample(x, y);
    EXPECT_EQ(std::memcmp(&sa.height, &sb.height, sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(sa.gradient.data(), sb.gradient.data(), 2 * sizeof(double)), 0);
    max_diff = std::max(max_diff, std::abs(sa.height - c.height(x, y)));
  }
  EXPECT_GT(max_diff, 0.5 * p.amplitude);
}

TEST(RoughTerrain, ConstQueriesAreThreadSafe) {
  const RoughTerrain t(RoughParams{});
  std::vector<double> serial(1000), parallel(1000);
  for (int i = 0; i < 1000; ++i) serial[i] = t.height(0.01 * i, -0.02 * i);
  auto work = [&](int begin, int end) {
    for (int i = begin; i < end; ++i) parallel[i] = t.height(0.01 * i, -0.02 * i);
  };
  std::thread t1(work, 0, 500), t2(work, 500, 1000);
  t1.join();
  t2.join();
  EXPECT_EQ(serial, parallel);
}

// Empirical statistics of several realizations on a large grid: mean, RMS, RMS slope and the
// normalized correlation at a lag of one correlation length along x and y (target 1/e).
TEST(RoughTerrain, EmpiricalStatisticsMatchParameters) {
  const double A = 0.01, ell = 0.2;
  const double spacing = ell / 4;  // lag ell = 4 grid steps
  const int n = 400;               // 80 ell x 80 ell window
  const int lag = 4;
  double worst_rms = 0, worst_mean = 0, worst_rho = 0, worst_rho_vs_own = 0, worst_slope = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    RoughParams p;
    p.amplitude = A;
    p.correlation_length = ell;
    p.seed = seed;
    p.mean_height = 0.3;
    const RoughTerrain t(p);
    std::vector<double> h(static_cast<std::size_t>(n) * n);
    double sum = 0, sum_sq = 0, sum_gx2 = 0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const TerrainSample s = t.sample(i * spacing, j * spacing);
        h[i * n + j] = s.height - p.mean_height;
        sum += h[i * n + j];
        sum_sq += h[i * n + j] * h[i * n + j];
        sum_gx2 += s.gradient.x() * s.gradient.x();
      }
    const double count = double(n) * n;
    const double mean = sum / count, rms = std::sqrt(sum_sq / count);
    const double slope_rms = std::sqrt(sum_gx2 / count);
    double cx = 0, cy = 0, vx = 0, vy = 0;
    for (int i = 0; i + lag < n; ++i)
      for (int j = 0; j + lag < n; ++j) {
        const double h0 = h[i * n + j];
        cx += h0 * h[(i + lag) * n + j];
        cy += h0 * h[i * n + j + lag];
        vx += h0 * h0;
      }
    vy = vx;
    const double rho_x = cx / vx, rho_y = cy / vy;
    // The realization's own covariance at the same lags (exact, from its waves).
    double own_x = 0, own_y = 0;
    for (std::size_t k = 0; k < t.wave_kx().size(); ++k) {
      own_x += std::cos(t.wave_kx()[k] * ell);
      own_y += std::cos(t.wave_ky()[k] * ell);
    }
    own_x /= double(t.wave_kx().size());
    own_y /= double(t.wave_kx().size());
    std::cout << "[ measured ] seed " << seed << ": mean " << mean << " rms/A " << rms / A
              << " slope_rms/(sqrt2 A/l) " << slope_rms / (std::sqrt(2.0) * A / ell) << " rho_x "
              << rho_x << " rho_y " << rho_y << " (own " << own_x << ", " << own_y << "; target "
              << std::exp(-1.0) << ")\n";
    worst_mean = std::max(worst_mean, std::abs(mean));
    worst_rms = std::max(worst_rms, std::abs(rms / A - 1));
    worst_slope = std::max(worst_slope, std::abs(slope_rms / (std::sqrt(2.0) * A / ell) - 1));
    worst_rho =
        std::max({worst_rho, std::abs(rho_x - std::exp(-1.0)), std::abs(rho_y - std::exp(-1.0))});
    worst_rho_vs_own =
        std::max({worst_rho_vs_own, std::abs(rho_x - own_x), std::abs(rho_y - own_y)});
    // Hard bound of the construction.
    for (double v : h) ASSERT_LE(std::abs(v), A * std::sqrt(2.0 * p.num_waves));
  }
  std::cout << "[ measured ] worst: |mean| " << worst_mean << " |rms/A-1| " << worst_rms
            << " |slope/expected-1| " << worst_slope << " |rho-1/e| " << worst_rho << " |rho-own| "
            << worst_rho_vs_own << "\n";
  // Measured over seeds 1-6 (80 l window): |mean| 0.008 A, rms 0.7 %, slope 4 %, rho 0.013
  // from 1/e, 0.006 from the realization's own covariance (finite window).
  EXPECT_LT(worst_mean, 0.05 * A);
  EXPECT_LT(worst_rms, 0.03);
  EXPECT_LT(worst_slope, 0.10);
  EXPECT_LT(worst_rho, 0.04);
  EXPECT_LT(worst_rho_vs_own, 0.02);
}

// The realization's exact covariance vs the Gaussian target, direction-averaged, at several
// lags and seeds: the stratified wave sample's quadrature error.
TEST(RoughTerrain, RealizationCovarianceApproximatesGaussian) {
  RoughParams p;
  p.correlation_length = 0.2;
  double worst = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    p.seed = seed;
    const RoughTerrain t(p);
    for (double r_over_l : {0.25, 0.5, 1.0, 1.5, 2.0, 3.0}) {
      const double r = r_over_l * p.correlation_length;
      double rho = 0;
      const int directions = 36;
      for (int d = 0; d < directions; ++d) {
        const double a = kPi * d / directions;
        for (std::size_t k = 0; k < t.wave_kx().size(); ++k)
          rho += std::cos(r * (t.wave_kx()[k] * std::cos(a) + t.wave_ky()[k] * std::sin(a)));
      }
      rho /= double(directions) * double(t.wave_kx().size());
      worst = std::max(worst, std::abs(rho - std::exp(-r_over_l * r_over_l)));
    }
  }
  std::cout << "[ measured ] worst |direction-averaged rho - exp(-r^2/l^2)|: " << worst << "\n";
  EXPECT_LT(worst, 0.01);  // measured 0.0024 over seeds 1-20
}

// ---------------------------------------------------------------------------------------------

TEST(CompositeTerrain, IsTheSumOfItsParts) {
  RoughParams rp;
  rp.seed = 7;
  StepParams sp;
  sp.height_after = -0.05;
  const auto rough = std::make_shared<RoughTerrain>(rp);
  const auto step = std::make_shared<StepTerrain>(sp);
  const auto slope = std::make_shared<SlopeTerrain>(SlopeParams::incline_along_x(0.1));
  const CompositeTerrain t({rough, step, slope});
  for (int i = 0; i < 100; ++i) {
    const double x = -0.3 + 0.006 * i, y = 0.2 - 0.004 * i;
    EXPECT_EQ(t.height(x, y), rough->height(x, y) + step->height(x, y) + slope->height(x, y));
    const Eigen::Vector2d g = rough->gradient(x, y) + step->gradient(x, y) + slope->gradient(x, y);
    EXPECT_EQ(t.gradient(x, y), g);
    EXPECT_EQ(t.normal(x, y), Eigen::Vector3d(-g.x(), -g.y(), 1.0).normalized());
  }
}

TEST(TerrainSpec, BuildsEveryKindLikeTheConstructors) {
  BoxesParams bp;
  bp.blocks = {Block{0, 1, 0, 1, 0.1}};
  RoughParams rp;
  rp.seed = 3;
  CompositeParams cp;
  cp.parts = {TerrainSpec{rp}, TerrainSpec{StepParams{}}};
  const std::vector<std::pair<TerrainSpec, std::shared_ptr<const Terrain>>> cases = {
      {TerrainSpec{FlatParams{0.2}}, std::make_shared<FlatTerrain>(FlatParams{0.2})},
      {TerrainSpec{StepParams{}}, std::make_shared<StepTerrain>(StepParams{})},
      {TerrainSpec{bp}, std::make_shared<BoxesTerrain>(bp)},
      {TerrainSpec{SlopeParams::incline_along_x(0.3)},
       std::make_shared<SlopeTerrain>(SlopeParams::incline_along_x(0.3))},
      {TerrainSpec{rp}, std::make_shared<RoughTerrain>(rp)},
      {TerrainSpec{cp},
       std::make_shared<CompositeTerrain>(std::vector<std::shared_ptr<const Terrain>>{
           std::make_shared<RoughTerrain>(rp), std::make_shared<StepTerrain>(StepParams{})})},
  };
  const char* names[] = {"flat", "step", "boxes", "slope", "rough", "composite"};
  for (std::size_t i = 0; i < cases.size(); ++i) {
    EXPECT_EQ(terrain_kind_name(cases[i].first), names[i]);
    const auto built = make_terrain(cases[i].first);
    for (double x : {-0.5, 0.0, 0.01, 0.5})
      for (double y : {-0.2, 0.4}) {
        EXPECT_EQ(built->height(x, y), cases[i].second->height(x, y)) << names[i];
        EXPECT_EQ(built->normal(x, y), cases[i].second->normal(x, y)) << names[i];
      }
  }
  EXPECT_EQ(terrain_kind_name(TerrainSpec{}), "flat");
}

TEST(TerrainSpec, BadParametersNameTheParameter) {
  StepParams sp;
  sp.smoothing_width = -0.01;
  expect_invalid([&] { make_terrain({sp}); }, "smoothing_width");
  sp.smoothing_width = 0.02;
  sp.height_after = NAN;
  expect_invalid([&] { make_terrain({sp}); }, "height_after");
  expect_invalid([&] { make_terrain({FlatParams{INFINITY}}); }, "height");

  RoughParams rp;
  rp.correlation_length = 0.0;
  expect_invalid([&] { make_terrain({rp}); }, "correlation_length");
  rp = {};
  rp.amplitude = -1;
  expect_invalid([&] { make_terrain({rp}); }, "amplitude");
  rp = {};
  rp.num_waves = 0;
  expect_invalid([&] { make_terrain({rp}); }, "num_waves");
  rp.num_waves = 12;  // not a multiple of the 8 directions per band
  expect_invalid([&] { make_terrain({rp}); }, "num_waves");

  BoxesParams bp;
  bp.edge_width = 0.05;
  bp.blocks = {Block{0, 1, 0, 1, 0.1}, Block{0, 0.04, 0, 1, 0.1}};
  expect_invalid([&] { make_terrain({bp}); }, "blocks[1].x_max - x_min");
  bp.blocks = {Block{0, 1, 0, 1, -0.1}};
  expect_invalid([&] { make_terrain({bp}); }, "blocks[0].top");

  SlopeParams slp;
  slp.normal = Eigen::Vector3d(1, 0, 0);
  expect_invalid([&] { make_terrain({slp}); }, "normal");
  expect_invalid([] { SlopeParams::incline_along_x(2.0); }, "angle");

  expect_invalid([] { make_terrain({CompositeParams{}}); }, "parts");
  CompositeParams cp;
  cp.parts = {TerrainSpec{FlatParams{}}, TerrainSpec{RoughParams{0.01, -1.0}}};
  expect_invalid([&] { make_terrain({cp}); }, "parts[1]: RoughTerrain: correlation_length");
  expect_invalid([] { CompositeTerrain({nullptr}); }, "parts[0]");
}

}  // namespace
}  // namespace footfall::model

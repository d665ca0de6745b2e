// Foot contact: the force law against its formula, its invariants (no pulling, friction inside
// the cone and against the slip), and the Simbody force element in a one-ball system
// (simulate_ball_on_terrain) against closed forms: static penetration m g / k, creep speed on a
// slope, rolling acceleration on a slope, and the force following a step's normal.
// Tolerance rule: about 10x the measured residual (printed as "[ measured ]").
#include "footfall/model/contact.hpp"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <cmath>
#include <cstring>
#include <iostream>
#include <memory>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

#include "footfall/model/terrain.hpp"

namespace footfall::model {
namespace {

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

// The law written out independently for flat ground at height h0 (normal +z).
Eigen::Vector3d flat_formula(const ContactParams& p, double h0, const Eigen::Vector3d& p_WS,
                             const Eigen::Vector3d& v_WS) {
  const double d = h0 + p.foot_radius - p_WS.z();
  if (d <= 0) return Eigen::Vector3d::Zero();
  const double fn = std::max(0.0, p.stiffness * d * (1.0 - p.dissipation * v_WS.z()));
  const Eigen::Vector2d vt = v_WS.head<2>();
  const Eigen::Vector2d ft = -p.friction_coefficient * fn * vt /
                             std::sqrt(vt.squaredNorm() + p.slip_velocity * p.slip_velocity);
  return Eigen::Vector3d(ft.x(), ft.y(), fn);
}

TEST(ContactParams, DefaultsValidateAndBadFieldsAreNamed) {
  EXPECT_NO_THROW(ContactParams{}.validate());
  const auto with = [](auto set) {
    ContactParams p;
    set(p);
    return p;
  };
  expect_invalid([&] { with([](auto& p) { p.stiffness = 0; }).validate(); }, "stiffness");
  expect_invalid([&] { with([](auto& p) { p.dissipation = -1; }).validate(); }, "dissipation");
  expect_invalid([&] { with([](auto& p) { p.friction_coefficient = NAN; }).validate(); },
                 "friction_coefficient");
  expect_invalid([&] { with([](auto& p) { p.slip_velocity = 0; }).validate(); }, "slip_velocity");
  expect_invalid([&] { with([](auto& p) { p.foot_radius = -0.02; }).validate(); }, "foot_radius");
}

TEST(FootContactLaw, MatchesFormulaOverPenetrationAndVelocitySweep) {
  const ContactParams p;
  const double h0 = 0.05;
  const FlatTerrain ground({h0});
  double worst = 0;
  int in_contact = 0;
  for (double d : {-1e-3, 0.0, 1e-5, 1e-4, 1e-3, 3e-3, 1e-2})
    for (double vz : {-2.0, -0.6, -0.5, -0.1, 0.0, 0.1, 1.0, 3.0})
      for (const Eigen::Vector2d& vt : {Eigen::Vector2d(0, 0), Eigen::Vector2d(1e-3, 0),
                                        Eigen::Vector2d(0.02, -0.01), Eigen::Vector2d(-0.5, 0.3)}) {
        const Eigen::Vector3d p_WS(0.3, -0.2, h0 + p.foot_radius - d);
        const Eigen::Vector3d v_WS(vt.x(), vt.y(), vz);
        const FootContact c = compute_foot_contact(ground, p_WS, v_WS, p);
        const Eigen::Vector3d expected = flat_formula(p, h0, p_WS, v_WS);
        worst = std::max(worst, (c.f_W - expected).norm() / std::max(1.0, expected.norm()));
        EXPECT_EQ(c.in_contact, d > 0);
        EXPECT_NEAR(c.penetration, std::max(d, 0.0), 1e-15);
        EXPECT_NEAR(c.signed_distance, -d, 1e-15);
        EXPECT_NEAR(c.penetration_rate, -vz, 1e-15);
        EXPECT_NEAR(c.normal_force, expected.z(), 1e-9);
        EXPECT_NEAR((c.p_WC - Eigen::Vector3d(0.3, -0.2, h0)).norm(), 0.0, 1e-15);
        in_contact += c.in_contact;
      }
  std::cout << "[ measured ] worst relative |f - formula|: " << worst << "\n";
  // Measured 3.5e-13: d = h0 + r - z loses digits for d << z (eps z / d).
  EXPECT_LT(worst, 5e-12);
  EXPECT_GT(in_contact, 0);
}

// On a slope the tangent-plane geometry is exact: penetration, normal, contact point and the
// normal/tangential split of the velocity all follow from the plane.
TEST(FootContactLaw, SlopeMatchesPlaneGeometry) {
  ContactParams p;
  const SlopeTerrain slope(SlopeParams::incline_along_x(0.3, 0.1));
  const Eigen::Vector3d n = slope.plane_normal();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst = 0;
  for (int i = 0; i < 500; ++i) {
    const double d = 0.004 * (u(rng) + 0.5);  // -2 mm .. 6 mm
    const Eigen::Vector3d p_WC_exp(u(rng), u(rng), 0.0);
    const Eigen::Vector3d on_plane(p_WC_exp.x(), p_WC_exp.y(),
                                   slope.height(p_WC_exp.x(), p_WC_exp.y()));
    const Eigen::Vector3d p_WS = on_plane + (p.foot_radius - d) * n;
    const Eigen::Vector3d v_WS(u(rng), u(rng), u(rng));
    const FootContact c = compute_foot_contact(slope, p_WS, v_WS, p);
    const double ddot = -n.dot(v_WS);
    const Eigen::Vector3d vt = v_WS - n.dot(v_WS) * n;
    const double fn = d > 0 ? std::max(0.0, p.stiffness * d * (1 + p.dissipation * ddot)) : 0.0;
    const Eigen::Vector3d f =
        fn * n - p.friction_coefficient * fn * vt /
                     std::sqrt(vt.squaredNorm() + p.slip_velocity * p.slip_velocity);
    EXPECT_NEAR(c.penetration, std::max(d, 0.0), 1e-15);
    EXPECT_NEAR((c.normal - n).norm(), 0.0, 1e-15);
    EXPECT_NEAR((c.p_WC - on_plane).norm(), 0.0, 1e-15);
    EXPECT_NEAR((c.v_slip_W - vt).norm(), 0.0, 1e-14);
    worst = std::max(worst, (c.f_W - f).norm() / std::max(1.0, f.norm()));
  }
  std::cout << "[ measured ] slope: worst relative |f - formula|: " << worst << "\n";
  EXPECT_LT(worst, 1e-10);  // measured 1e-11 (eps z / d, as above)
}

// Random states over rough + step ground: never pulls, friction strictly inside the cone,
// tangent to the surface and against the slip; nothing out of contact.
TEST(FootContactLaw, NeverPullsAndFrictionStaysInConeAgainstSlip) {
  const ContactParams p;
  RoughParams rp;
  rp.amplitude = 0.01;
  StepParams sp;
  sp.height_after = 0.05;
  const CompositeTerrain ground(
      {std::make_shared<RoughTerrain>(rp), std::make_shared<StepTerrain>(sp)});
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int contacts = 0, separating = 0;
  for (int i = 0; i < 20000; ++i) {
    const double x = 0.1 * u(rng), y = 0.1 * u(rng);
    const Eigen::Vector3d p_WS(x, y, ground.height(x, y) + p.foot_radius - 0.006 * u(rng));
    const Eigen::Vector3d v_WS = 2.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    const Eigen::Vector3d w_WB = 10.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    const FootContact c = compute_foot_contact(ground, p_WS, v_WS, w_WB, p);
    ASSERT_GE(c.normal_force, 0.0);
    ASSERT_GE(c.f_W.dot(c.normal), -1e-12);
    const Eigen::Vector3d f_t = c.f_W - c.normal_force * c.normal;
    ASSERT_NEAR(f_t.dot(c.normal), 0.0, 1e-9);
    ASSERT_LE(f_t.norm(), p.friction_coefficient * c.normal_force * (1 + 1e-12));
    if (!c.in_contact) {
      ASSERT_EQ(c.f_W, Eigen::Vector3d::Zero());
      ASSERT_EQ(c.penetration, 0.0);
      continue;
    }
    ++contacts;
    if (c.penetration_rate <= -1.0 / p.dissipation) {  // separating faster than 1/c
      ++separating;
      ASSERT_EQ(c.normal_force, 0.0);
      ASSERT_EQ(c.f_W, Eigen::Vector3d::Zero());
    }
    if (c.normal_force > 0 && c.v_slip_W.norm() > 1e-9) {
      ASSERT_LT(f_t.dot(c.v_slip_W), 0.0);
      ASSERT_LT(f_t.normalized().cross(c.v_slip_W.normalized()).norm(), 1e-9);  // antiparallel
    }
  }
  EXPECT_GT(contacts, 5000);
  EXPECT_GT(separating, 100);
}

TEST(FootContactLaw, ZeroOutOfContactReportsClearance) {
  const ContactParams p;
  const FlatTerrain ground({0.1});
  const FootContact c = compute_foot_contact(
      ground, Eigen::Vector3d(1, 2, 0.1 + p.foot_radius + 0.03), Eigen::Vector3d(0.3, 0, -1.0), p);
  EXPECT_FALSE(c.in_contact);
  EXPECT_EQ(c.penetration, 0.0);
  EXPECT_EQ(c.normal_force, 0.0);
  EXPECT_EQ(c.f_W, Eigen::Vector3d::Zero());
  EXPECT_NEAR(c.signed_distance, 0.03, 1e-15);
  EXPECT_NEAR(foot_signed_distance(ground, Eigen::Vector3d(1, 2, 0.1 + p.foot_radius + 0.03),
                                   p.foot_radius),
              0.03, 1e-15);
  // Exactly touching is not contact either.
  EXPECT_FALSE(compute_foot_contact(ground, Eigen::Vector3d(0, 0, 0.1 + p.foot_radius),
                                    Eigen::Vector3d::Zero(), p)
                   .in_contact);
  EXPECT_EQ(contact_potential_energy(0.002, p), 0.5 * p.stiffness * 0.002 * 0.002);
}

// Slip is the velocity of the foot body's material point at C: a rolling sphere has none.
TEST(FootContactLaw, RollingWithoutSlipHasNoFriction) {
  const ContactParams p;
  const FlatTerrain ground({0.0});
  const double d = 0.001, rho = p.foot_radius - d;
  const Eigen::Vector3d p_WS(0, 0, rho);
  const Eigen::Vector3d v_WS(0.4, 0, 0);
  const Eigen::Vector3d w_WB(0, 0.4 / rho, 0);  // rolling along +x
  const FootContact rolling = compute_foot_contact(ground, p_WS, v_WS, w_WB, p);
  EXPECT_NEAR(rolling.v_slip_W.norm(), 0.0, 1e-15);
  EXPECT_NEAR(rolling.f_W.head<2>().norm(), 0.0, 1e-12);
  const FootContact sliding = compute_foot_contact(ground, p_WS, v_WS, p);  // no rotation
  EXPECT_LT(sliding.f_W.x(), -0.9 * p.friction_coefficient * sliding.normal_force);
}

// ---------------------------------------------------------------------------------------------
// The Simbody force element in a one-ball MultibodySystem.

TEST(FootContactElement, FreeBallSettlesAtStaticPenetrationWithFallingEnergy) {
  ContactParams p;
  BallRunConfig cfg;
  cfg.mass = 45.0 / 4;                                           // a quarter of the robot
  cfg.p_WS0 = Eigen::Vector3d(0.2, -0.1, p.foot_radius + 0.01);  // 1 cm drop
  cfg.duration = 2.0;
  cfg.sample_interval = 1e-3;
  const auto ground = std::make_shared<FlatTerrain>(FlatParams{0.0});
  const auto run = simulate_ball_on_terrain(ground, p, cfg);
  ASSERT_EQ(run.size(), 2001u);
  const BallSample& end = run.back();
  const double d_static = cfg.mass * cfg.gravity / p.stiffness;
  const double err_d = std::abs(end.contact.penetration - d_static);
  const double err_f = std::abs(end.contact.normal_force - cfg.mass * cfg.gravity);
  double energy_rise = 0;
  bool touched = false;
  for (std::size_t i = 1; i < run.size(); ++i) {
    energy_rise = std::max(energy_rise, run[i].energy - run[i - 1].energy);
    touched |= run[i].contact.in_contact;
    // What calcForce applied is the reported contact force at the contact point.
    EXPECT_NEAR((run[i].applied_force_W - run[i].contact.f_W).norm(), 0.0, 1e-12);
    const Eigen::Vector3d m = (run[i].contact.p_WC - run[i].p_WS).cross(run[i].contact.f_W);
    EXPECT_NEAR((run[i].applied_moment_W - m).norm(), 0.0, 1e-12);
  }
  std::cout << "[ measured ] d - mg/k = " << end.contact.penetration - d_static
            << " m (mg/k = " << d_static
            << "), f_n - mg = " << end.contact.normal_force - cfg.mass * cfg.gravity
            << " N, max energy rise per ms " << energy_rise << " J, |v| " << end.v_WS.norm()
            << ", xy drift " << (end.p_WS.head<2>() - cfg.p_WS0.head<2>()).norm() << "\n";
  EXPECT_TRUE(touched);
  EXPECT_TRUE(end.contact.in_contact);
  // Settling rate c g / 2 = 9.8 /s: e^-19.6 after 2 s. Measured: d 8e-12 m, f_n 5e-7 N,
  // |v| 2e-9 m/s, energy rise 9e-16 J (rounding), no xy drift.
  EXPECT_LT(err_d, 1e-10);
  EXPECT_LT(err_f, 5e-6);
  EXPECT_LT(end.v_WS.norm(), 2e-8);
  EXPECT_LT((end.p_WS.head<2>() - cfg.p_WS0.head<2>()).norm(), 1e-12);
  EXPECT_LT(energy_rise, 1e-9);  // dissipation only: energy never rises beyond integrator error
  // The start is 1 cm above contact at rest: energy = m g z; the end loses the drop.
  EXPECT_NEAR(run.front().energy, cfg.mass * cfg.gravity * cfg.p_WS0.z(), 1e-9);
}

// A ball that cannot roll creeps down a slope at the regularized-friction speed
// v = v_eps s / sqrt(1 - s^2), s = tan(theta) / mu.
TEST(FootContactElement, SlidingBallCreepsDownSlopeAtRegularizedSpeed) {
  ContactParams p;
  const double theta = 10.0 * std::numbers::pi / 180.0;
  const auto slope = std::make_shared<SlopeTerrain>(SlopeParams::incline_along_x(theta));
  BallRunConfig cfg;
  cfg.mass = 2.0;
  cfg.can_rotate = false;
  const double d0 = cfg.mass * cfg.gravity * std::cos(theta) / p.stiffness;
  cfg.p_WS0 = (p.foot_radius - d0) * slope->plane_normal();  // resting on the plane at x = 0
  cfg.duration = 0.5;
  cfg.sample_interval = 0.05;
  const auto run = simulate_ball_on_terrain(slope, p, cfg);
  const double s = std::tan(theta) / p.friction_coefficient;
  const double v_expected = p.slip_velocity * s / std::sqrt(1 - s * s);
  const Eigen::Vector3d downhill(-std::cos(theta), 0, -std::sin(theta));
  const BallSample& end = run.back();
  const double v = end.v_WS.dot(downhill);
  std::cout << "[ measured ] creep " << v << " m/s vs closed form " << v_expected << " (rel err "
            << v / v_expected - 1 << "), off-direction " << (end.v_WS - v * downhill).norm()
            << ", f_n - m g cos "
            << end.contact.normal_force - cfg.mass * cfg.gravity * std::cos(theta) << "\n";
  // Measured: 4e-6 relative, 3e-15 m/s off the downhill line, 1e-12 N.
  EXPECT_NEAR(v / v_expected, 1.0, 5e-5);
  EXPECT_LT((end.v_WS - v * downhill).norm(), 1e-12);
  EXPECT_NEAR(end.contact.normal_force, cfg.mass * cfg.gravity * std::cos(theta), 1e-10);
}

// A free ball rolls down the slope: friction applied at the contact point (not the centre)
// gives a = g sin(theta) / (1 + I / (m rho^2)) with lever arm rho = r - d. Without the moment
// it would only creep (previous test), with the arm r the value differs by 0.3 %.
TEST(FootContactElement, FreeBallRollsDownSlopeWithRigidBodyAcceleration) {
  ContactParams p;
  const double theta = 10.0 * std::numbers::pi / 180.0;
  const auto slope = std::make_shared<SlopeTerrain>(SlopeParams::incline_along_x(theta));
  BallRunConfig cfg;
  cfg.mass = 1.0;
  const double d0 = cfg.mass * cfg.gravity * std::cos(theta) / p.stiffness;
  cfg.p_WS0 = (p.foot_radius - d0) * slope->plane_normal();
  cfg.duration = 0.4;
  cfg.sample_interval = 0.1;
  const auto run = simulate_ball_on_terrain(slope, p, cfg);
  const Eigen::Vector3d downhill(-std::cos(theta), 0, -std::sin(theta));
  const double a = (run[4].v_WS - run[2].v_WS).dot(downhill) / (run[4].t - run[2].t);
  const double r = p.foot_radius, rho = r - d0;
  const double I = 0.4 * cfg.mass * r * r;
  const double a_expected = cfg.gravity * std::sin(theta) / (1 + I / (cfg.mass * rho * rho));
  std::cout << "[ measured ] rolling a = " << a << " vs " << a_expected << " (rel err "
            << a / a_expected - 1 << "); slip " << run[4].contact.v_slip_W.norm() << " m/s\n";
  EXPECT_NEAR(a / a_expected, 1.0, 1e-7);     // measured 8e-10
  EXPECT_GT(run[4].v_WS.dot(downhill), 0.3);  // really rolling, not creeping (mm/s)
}

// Frictionless ball sliding into a step up: the force is always along the terrain normal under
// the ball's centre (no friction), pushes back (-x) on the riser, and the ball never climbs.
TEST(FootContactElement, ForceFollowsStepNormalAndRiserPushesBack) {
  ContactParams p;
  p.friction_coefficient = 0.0;
  StepParams sp;
  sp.x_edge = 0.0;
  sp.height_before = 0.0;
  sp.height_after = 0.05;
  sp.smoothing_width = 0.02;
  const auto step = std::make_shared<StepTerrain>(sp);
  BallRunConfig cfg;
  cfg.mass = 2.0;
  cfg.can_rotate = false;
  const double d0 = cfg.mass * cfg.gravity / p.stiffness;
  cfg.p_WS0 = Eigen::Vector3d(-0.1, 0, p.foot_radius - d0);
  cfg.v_WS0 = Eigen::Vector3d(0.5, 0, 0);
  cfg.duration = 1.0;
  cfg.sample_interval = 1e-3;
  const auto run = simulate_ball_on_terrain(step, p, cfg);
  double worst_dir = 0, max_x = -1, min_fx = 0;
  for (const BallSample& s : run) {
    max_x = std::max(max_x, s.p_WS.x());
    if (!s.contact.in_contact || s.contact.normal_force == 0) continue;
    const Eigen::Vector3d n = step->normal(s.p_WS.x(), s.p_WS.y());
    worst_dir = std::max(worst_dir, (s.contact.f_W.normalized() - n).norm());
    min_fx = std::min(min_fx, s.contact.f_W.x());
    EXPECT_LE(s.contact.f_W.x(), 1e-12);
  }
  std::cout << "[ measured ] step: worst |f/|f| - n| " << worst_dir << ", max x " << max_x
            << ", min f_x " << min_fx << " N, final v_x " << run.back().v_WS.x() << "\n";
  EXPECT_LT(worst_dir, 1e-14);           // measured 1.6e-16
  EXPECT_LT(min_fx, -1.0);               // the riser pushed back
  EXPECT_LT(max_x, sp.x_edge);           // never past the riser's middle
  EXPECT_LE(run.back().v_WS.x(), 1e-9);  // stopped or going back
}

// Stepping down: a sliding ball leaves the upper level, lands on the lower one and rests there
// at the static penetration.
TEST(FootContactElement, BallRollsOffStepDownAndRestsOnLowerLevel) {
  ContactParams p;
  StepParams sp;
  sp.x_edge = 0.05;
  sp.height_before = 0.05;
  sp.height_after = 0.0;
  const auto step = std::make_shared<StepTerrain>(sp);
  BallRunConfig cfg;
  cfg.mass = 2.0;
  cfg.can_rotate = false;
  const double d0 = cfg.mass * cfg.gravity / p.stiffness;
  cfg.p_WS0 = Eigen::Vector3d(0.0, 0, 0.05 + p.foot_radius - d0);
  cfg.v_WS0 = Eigen::Vector3d(1.0, 0, 0);
  cfg.duration = 2.0;
  cfg.sample_interval = 0.01;
  const auto run = simulate_ball_on_terrain(step, p, cfg);
  const BallSample& end = run.back();
  bool left_ground = false;  // fell over the edge: a flight phase before landing below
  for (const BallSample& s : run) left_ground |= !s.contact.in_contact;
  std::cout << "[ measured ] step down: final x " << end.p_WS.x() << ", z - (r - mg/k) "
            << end.p_WS.z() - (p.foot_radius - d0) << ", |v| " << end.v_WS.norm() << "\n";
  EXPECT_TRUE(left_ground);
  EXPECT_GT(end.p_WS.x(), sp.x_edge + sp.smoothing_width);
  EXPECT_NEAR(end.p_WS.z(), p.foot_radius - d0, 1e-10);  // measured 1.2e-12
  EXPECT_LT(end.v_WS.norm(), 1e-7);
}

TEST(FootContactElement, RunsAreBitIdentical) {
  ContactParams p;
  RoughParams rp;
  rp.seed = 99;
  const auto ground = make_terrain({CompositeParams{{TerrainSpec{rp}, TerrainSpec{StepParams{}}}}});
  BallRunConfig cfg;
  cfg.p_WS0 = Eigen::Vector3d(-0.05, 0.01, 0.06);
  cfg.v_WS0 = Eigen::Vector3d(0.4, 0.1, 0);
  cfg.w_WB0 = Eigen::Vector3d(1, -2, 0.5);
  cfg.duration = 0.5;
  cfg.sample_interval = 0.01;
  const auto a = simulate_ball_on_terrain(ground, p, cfg);
  const auto b = simulate_ball_on_terrain(ground, p, cfg);
  ASSERT_EQ(a.size(), b.size());
  bool any_contact = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    any_contact |= a[i].contact.in_contact;
    EXPECT_EQ(std::memcmp(a[i].p_WS.data(), b[i].p_WS.data(), sizeof(double) * 3), 0);
    EXPECT_EQ(std::memcmp(a[i].v_WS.data(), b[i].v_WS.data(), sizeof(double) * 3), 0);
    EXPECT_EQ(std::memcmp(a[i].contact.f_W.data(), b[i].contact.f_W.data(), sizeof(double) * 3), 0);
  }
  EXPECT_TRUE(any_contact);
}

TEST(FootContactElement, BadInputsAreNamed) {
  const auto ground = std::make_shared<FlatTerrain>();
  BallRunConfig cfg;
  cfg.mass = 0;
  expect_invalid([&] { simulate_ball_on_terrain(ground, {}, cfg); }, "mass");
  cfg = {};
  cfg.sample_interval = -1;
  expect_invalid([&] { simulate_ball_on_terrain(ground, {}, cfg); }, "sample_interval");
  cfg = {};
  ContactParams p;
  p.slip_velocity = -1;
  expect_invalid([&] { simulate_ball_on_terrain(ground, p, cfg); }, "slip_velocity");
  expect_invalid([&] { simulate_ball_on_terrain(nullptr, {}, cfg); }, "terrain");
  cfg.can_rotate = false;
  cfg.w_WB0 = Eigen::Vector3d(1, 0, 0);
  expect_invalid([&] { simulate_ball_on_terrain(ground, {}, cfg); }, "w_WB0");
}

}  // namespace
}  // namespace footfall::model

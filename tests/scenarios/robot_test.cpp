// Any quadruped URDF: the values derived from the robot (robot_defaults.hpp) against
// Cheetah 3's hand-set constants and against Simbody's forward kinematics; every test robot of
// tests/model/urdf/ stands (normal force within 1 % of m g, no drift) and trots 4 s at
// 0.5 m/s without falling; the leg map from the command line equals the scenario file's; a
// robot that falls fails stand and run.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <tuple>

#include "footfall/model/plant.hpp"
#include "footfall/model/robot_description.hpp"
#include "footfall/model/sensors.hpp"
#include "footfall/model/terrain.hpp"
#include "footfall/scenarios/cli_options.hpp"
#include "footfall/scenarios/robot_defaults.hpp"
#include "footfall/scenarios/scenario_file.hpp"
#include "footfall/scenarios/simulation.hpp"
#include "footfall/scenarios/stand.hpp"
#include "footfall/scenarios/suite.hpp"

namespace fsc = footfall::scenarios;
namespace fm = footfall::model;

namespace {

std::string urdf(const std::string& name) {
  return std::string(FOOTFALL_SOURCE_DIR) + "/tests/model/urdf/" + name;
}

const std::vector<std::string> kRobots = {"unitree_style_12kg.urdf", "anybotics_style_80kg.urdf",
                                          "odri_style_3kg.urdf", "arm_on_trunk_14kg.urdf"};

// Leg joints followed by zeros for the extra joints (an arm at its default pose).
Eigen::VectorXd with_extra(const fm::RobotDescription& robot, const Eigen::VectorXd& legs) {
  Eigen::VectorXd all = Eigen::VectorXd::Zero(robot.num_revolute());
  all.head(12) = legs;
  return all;
}

}  // namespace

TEST(RobotDefaults, Cheetah3DerivesItsHandSetConstants) {
  // Outside facts: Cheetah 3's hand-set controller constants (control/locomotion.hpp,
  // balance.hpp, stand.hpp): nominal (0, -0.8, 1.6) rad, body height 0.479 m, hips
  // (+-0.3, +-0.173) m, fall height 0.25 m, kp 300, kd 8, contact stiffness 1e5 N/m.
  const fm::RobotDescription robot = fm::load_quadruped(fm::embedded_cheetah3_urdf());
  const fsc::RobotDefaults d = fsc::derive_robot_defaults(robot);
  for (int leg = 0; leg < 4; ++leg) {
    EXPECT_EQ(d.knee_sign[leg], 1);
    // stance fraction 0.7 vs the constants' 0.6967 (0.687 m legs at 0.8 rad): 5 mrad.
    EXPECT_NEAR(d.nominal_joints[3 * leg + 0], 0.0, 1e-12);
    EXPECT_NEAR(d.nominal_joints[3 * leg + 1], -0.8, 0.01);
    EXPECT_NEAR(d.nominal_joints[3 * leg + 2], 1.6, 0.02);
    EXPECT_NEAR(std::abs(d.p_BH[leg].x()), 0.3, 2e-3);
    EXPECT_NEAR(std::abs(d.p_BH[leg].y()), 0.173, 1e-6);
  }
  EXPECT_NEAR(d.body_height, 0.479, 3e-3);
  EXPECT_NEAR(d.fall_height, 0.25, 2e-3);
  EXPECT_NEAR(d.stand_kp, 300.0, 1e-9);  // the scale laws are anchored on Cheetah 3
  EXPECT_NEAR(d.stand_kd, 8.0, 1e-9);
  EXPECT_NEAR(d.contact_stiffness, 1e5, 1e-6);
  EXPECT_NEAR(d.total_mass, robot.total_mass(), 1e-12);
}

TEST(RobotDefaults, Cheetah3DerivesItsHandSetFootGains) {
  // The foot-inertia scale laws are anchored on Cheetah 3: its own derivation gives its
  // hand-set swing, stance-damping and hold gains bit for bit.
  const fm::RobotDescription robot = fm::load_quadruped(fm::embedded_cheetah3_urdf());
  const fsc::RobotDefaults d = fsc::derive_robot_defaults(robot);
  EXPECT_EQ(d.scale_foot_min, 1.0);
  EXPECT_EQ(d.scale_foot_max, 1.0);
  fsc::SimulationConfig cfg;
  fsc::apply_robot_defaults(d, cfg);
  const footfall::control::ControllerParams ref;
  EXPECT_EQ(cfg.controller.swing.gains.kp, ref.swing.gains.kp);
  EXPECT_EQ(cfg.controller.swing.gains.kd, ref.swing.gains.kd);
  EXPECT_EQ(cfg.controller.stance_damping, ref.stance_damping);
  EXPECT_EQ(cfg.controller.event.hold_gains.kp, ref.event.hold_gains.kp);
  EXPECT_EQ(cfg.controller.event.hold_gains.kd, ref.event.hold_gains.kd);
  EXPECT_EQ(cfg.controller.swing.ff_mass, ref.swing.ff_mass);
}

TEST(RobotDefaults, FootInertiaOfAPointMassLegIsClosedForm) {
  // Closed form: a leg whose only mass is a point m at the foot has M_leg = m J^T J, so
  // Lambda = (J M_leg^-1 J^T)^-1 = m I; with an armature a on the knee (M_leg += a e3 e3^T)
  // Lambda = J^-T M_leg J^-1 = m I + a w w^T, w = J^-T e3. J from Simbody (foot_jacobian),
  // independent of the derivation's Newton-Euler passes.
  fm::RobotDescription robot = fm::load_quadruped(urdf("unitree_style_12kg.urdf"));
  const fsc::RobotDefaults d = fsc::derive_robot_defaults(robot);
  const double m = 0.7, a = 0.05;
  for (const fm::LegDesc& l : *robot.legs) {
    for (int r = 0; r < 3; ++r) {
      fm::BodyDesc& b = robot.bodies[static_cast<std::size_t>(l.body[r])];
      b.transmission.reset();  // no rotor
      b.mass = r == 2 ? m : 0.0;
      b.I_Bcom.setZero();
      b.p_BCom = l.p_KF;
    }
    robot.bodies[static_cast<std::size_t>(l.body[2])].armature = a;
  }
  const auto Lambda = fsc::foot_inertias(robot, d.nominal_joints);
  const fm::RobotModel model(robot);
  const Eigen::VectorXd q = model.make_q(Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero(),
                                         with_extra(robot, d.nominal_joints));
  for (int leg = 0; leg < 4; ++leg) {
    const Eigen::Matrix3d J = model.foot_jacobian(q, leg).block<3, 3>(0, 6 + 3 * leg);
    const Eigen::Vector3d w = J.transpose().inverse() * Eigen::Vector3d::UnitZ();
    const Eigen::Matrix3d expected = m * Eigen::Matrix3d::Identity() + a * w * w.transpose();
    EXPECT_LT((Lambda[static_cast<std::size_t>(leg)] - expected).norm(), 1e-9 * expected.norm())
        << leg;
  }
}

TEST(RobotDefaults, NominalStanceAgreesWithSimbodyAndLimits) {
  // The derivation's own forward kinematics against Simbody's: the foot straight below the
  // hip joint, stance_fraction x leg length down; every joint within its URDF limits; the
  // knee sign is the limits' larger side (ANYbotics-style: front negative, hind positive).
  for (const std::string& f : kRobots) {
    const fm::RobotDescription robot = fm::load_quadruped(urdf(f));
    const fsc::RobotDefaults d = fsc::derive_robot_defaults(robot);
    const fm::RobotModel model(robot);
    const Eigen::VectorXd q = model.make_q(Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero(),
                                           with_extra(robot, d.nominal_joints));
    for (int leg = 0; leg < 4; ++leg) {
      const auto& l = (*robot.legs)[leg];
      const double L = robot.bodies[l.body[2]].X_PJ.translation().norm() + l.p_KF.norm();
      const Eigen::Vector3d p_F = model.foot_position(q, leg);
      // Hip joint position: the hip body's origin (its joint frame) in the trunk.
      const Eigen::Vector3d p_H =
          robot.bodies[l.body[0]].X_PJ.translation() + robot.bodies[l.body[1]].X_PJ.translation();
      EXPECT_NEAR(p_F.x(), p_H.x(), 1e-9) << f << " leg " << leg;  // abad 0: hip at rest
      EXPECT_NEAR(p_H.z() - p_F.z(), 0.7 * L, 1e-9) << f << " leg " << leg;
      EXPECT_NEAR(p_F.x(), d.p_BH[leg].x(), 1e-9);
      for (int r = 0; r < 3; ++r) {
        const auto& b = robot.bodies[l.body[r]];
        EXPECT_GE(d.nominal_joints[3 * leg + r], b.lower) << f << " " << b.joint;
        EXPECT_LE(d.nominal_joints[3 * leg + r], b.upper) << f << " " << b.joint;
      }
    }
    if (f == "anybotics_style_80kg.urdf") {
      EXPECT_EQ(d.knee_sign[0], -1);
      EXPECT_EQ(d.knee_sign[1], -1);
      EXPECT_EQ(d.knee_sign[2], 1);
      EXPECT_EQ(d.knee_sign[3], 1);
    }
    if (f == "unitree_style_12kg.urdf") {
      EXPECT_EQ(d.knee_sign[0], -1);
    }
    // The composite COM at the nominal stance equals Simbody's whole-system COM.
    EXPECT_LT((model.com_position(q) - d.p_BCom).norm(), 1e-9) << f;
  }
}

TEST(RobotDefaults, ALateralComOffsetMovesTheFootholds) {
  // The Unitree-style robot with its trunk's COM moved 40 mm to the left and 20 mm forward
  // (5.2 of 12.72 kg: c_y = 16.4 mm, pybullet's Mini Cheetah has 13 mm). Statics: the derived
  // foothold centres are the feet under the hips moved sideways by the composite COM's c_y
  // and not forward by its c_x (robot_defaults.hpp), and the offsets are the mass-weighted
  // means (closed form). Closed loop, 4 s at 0.5 m/s: with the footholds under the hips the
  // trunk leans (largest roll measured 17.2 deg), with them moved by c_y it rolls like
  // the symmetric robot (8.1 deg; symmetric 7.6 deg).
  std::ifstream in(urdf("unitree_style_12kg.urdf"));
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string from = R"(<link name="trunk"><inertial><origin xyz="0.01 0 0"/>)";
  std::string text = ss.str();
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), R"(<link name="trunk"><inertial><origin xyz="0.03 0.04 0"/>)");
  const std::string file = (std::filesystem::temp_directory_path() /
                            ("footfall_lateral_com_" + std::to_string(::getpid()) + ".urdf"))
                               .string();
  std::ofstream(file) << text;
  const fm::RobotDescription robot = fm::load_quadruped(file);
  const fsc::RobotDefaults d = fsc::derive_robot_defaults(robot);
  const fsc::RobotDefaults sym = fsc::derive_robot_defaults(fm::load_quadruped(urdf("unitree_style_12kg.urdf")));
  EXPECT_NEAR(d.p_BCom.y(), 5.2 * 0.04 / robot.total_mass(), 1e-12);
  EXPECT_NEAR(d.p_BCom.x() - sym.p_BCom.x(), 5.2 * 0.02 / robot.total_mass(), 1e-12);
  EXPECT_NEAR(sym.p_BCom.y(), 0.0, 1e-15);
  for (int leg = 0; leg < 4; ++leg) {
    EXPECT_NEAR(d.p_BH[leg].y() - sym.p_BH[leg].y(), d.p_BCom.y(), 1e-12) << leg;
    EXPECT_NEAR(d.p_BH[leg].x(), sym.p_BH[leg].x(), 1e-12) << leg;  // c_x is not followed
  }
  fsc::SimulationConfig cfg =
      fsc::parse_scenario("name: t\nduration: 4\nsettle: 1\nrobot:\n  urdf: " + file +
                              "\ncommand:\n  v_forward: 0.5\n",
                          "mem.yaml")
          .config;
  const fsc::SimulationResult under_com = fsc::run_simulation(cfg);
  for (auto& p : cfg.controller.p_BH) p.y() -= d.p_BCom.y();
  const fsc::SimulationResult under_hips = fsc::run_simulation(cfg);
  std::filesystem::remove(file);
  ASSERT_TRUE(under_com.complete && under_hips.complete);
  EXPECT_LT(under_com.locomotion.max_roll_deg, 12.0) << under_com.locomotion.max_roll_deg;
  EXPECT_GT(under_hips.locomotion.max_roll_deg, 14.0) << under_hips.locomotion.max_roll_deg;
}

TEST(RobotDefaults, EveryTestRobotStands) {
  // Normal force within 1 % of m g at the end, trunk drift over the second half under 5 mm
  // (measured 0.2 % / 2 mm at most), and the stand's own pass/fail says so.
  for (const std::string& f : kRobots) {
    fsc::StandConfig cfg;
    cfg.urdf = urdf(f);
    cfg.duration = 3.0;
    const fsc::StandSummary s = fsc::run_stand(cfg, std::nullopt);
    EXPECT_TRUE(s.failure.empty()) << f << ": " << s.failure;
    EXPECT_LT(std::abs(s.force_error), 0.01) << f;
    EXPECT_LT(std::hypot(s.height_drift, s.horizontal_drift), 5e-3) << f;
    EXPECT_EQ(s.feet_in_contact, 4) << f;
  }
}

TEST(RobotDefaults, EveryTestRobotTrots) {
  // 4 s at 0.5 m/s, timed trot, derived controller: no fall, the mean speed within 20 % of
  // the command, contact detection accuracy above 90 % (measured 97-98 %).
  for (const std::string& f : kRobots) {
    const std::string text = "name: t\nduration: 4\nsettle: 1\nrobot:\n  urdf: " + urdf(f) +
                             "\ncommand:\n  v_forward: 0.5\n";
    const fsc::SimulationResult r = fsc::run_simulation(fsc::parse_scenario(text, "mem.yaml").config);
    EXPECT_TRUE(r.complete) << f << ": " << r.stop_reason;
    EXPECT_FALSE(r.locomotion.fell) << f;
    EXPECT_NEAR(r.locomotion.mean_vx, 0.5, 0.1) << f;
    EXPECT_GT(r.detection.accuracy, 0.9) << f;
    EXPECT_NE(r.robot_json.find("\"derived\""), std::string::npos);
    if (f == "arm_on_trunk_14kg.urdf") {
      EXPECT_NE(r.robot_json.find("\"extra_joints\": [{\"joint\": \"arm_joint1\", \"index\": 12,"),
                std::string::npos)
          << r.robot_json;
    }
  }
}

TEST(RobotDefaults, ArmHoldAgreesWithSimbody) {
  // The hold's derivation (robot_defaults.hpp) against Simbody's full model at the hold pose,
  // trunk level: I_j = kd^2 / (4 kp) (zeta = 1) is the joint's diagonal entry of M (the
  // subtree rigid about its axis), tau_ff its generalized gravity force.
  const fm::RobotDescription robot = fm::load_quadruped(urdf("arm_on_trunk_14kg.urdf"));
  const fsc::ExtraJointSettings nominal{{0.2, 0.6, -0.9, 0.1, 0.3, -0.2}, {}, {}};
  const footfall::control::JointHoldParams h = fsc::extra_joint_hold(robot, nominal);
  ASSERT_EQ(h.size(), 6);
  const fm::RobotModel model(robot);
  const fsc::RobotDefaults d = fsc::derive_robot_defaults(robot);
  Eigen::VectorXd all(18);
  all << Eigen::VectorXd(d.nominal_joints),
      Eigen::Map<const Eigen::VectorXd>(nominal.nominal.data(), 6);
  const Eigen::VectorXd q =
      model.make_q(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0, 0, 0.3), all);
  const Eigen::MatrixXd M = model.mass_matrix(q);
  const Eigen::VectorXd g = model.gravity_force(q);
  const Eigen::VectorXd I_eff = M.block(18, 18, 6, 6).inverse().diagonal().cwiseInverse();
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(h.q_nominal[k], nominal.nominal[static_cast<std::size_t>(k)]);
    EXPECT_NEAR(h.kd[k] * h.kd[k] / (4 * h.kp[k]), I_eff[k], 1e-9 * I_eff[k]) << k;
    EXPECT_LE(I_eff[k], M(18 + k, 18 + k)) << k;  // free neighbours: never more than locked
    EXPECT_LE(h.kp[k], std::pow(0.25 / 1e-3, 2) * I_eff[k] * (1 + 1e-12)) << k;  // omega h <= 0.25
    EXPECT_NEAR(h.tau_ff[k], g[18 + k], 1e-9) << k;
    EXPECT_EQ(h.effort[k], robot.bodies[static_cast<std::size_t>(13 + k)].effort);
  }
  // The shoulder pitch carries the arm: the sag rule (G / 0.02 rad) sets its kp, above the
  // bandwidth rule (omega^2 I).
  EXPECT_GT(h.kp[1], std::pow(2 * M_PI * 5, 2) * I_eff[1] * 1.5);
  // Scenario keys override: one value for all, or one per joint; a wrong count names the key.
  const fsc::SimulationConfig c =
      fsc::parse_scenario("name: t\nrobot:\n  urdf: " + urdf("arm_on_trunk_14kg.urdf") +
                             "\n  extra_joints:\n    kp: 50\n    kd: [1, 2, 3, 4, 5, 6]\n",
                         "mem.yaml")
          .config;
  const footfall::control::JointHoldParams o = fsc::extra_joint_hold(robot, c.extra_joints);
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(o.kp[k], 50.0);
    EXPECT_EQ(o.kd[k], k + 1.0);
  }
  try {
    (void)fsc::parse_scenario("name: t\nrobot:\n  urdf: " + urdf("arm_on_trunk_14kg.urdf") +
                                 "\n  extra_joints:\n    nominal: [0, 0]\n",
                             "mem.yaml");
    ADD_FAILURE() << "two angles for six joints were accepted";
  } catch (const fsc::ScenarioError& e) {
    EXPECT_EQ(e.key(), "robot.extra_joints.nominal");
    EXPECT_NE(std::string(e.what()).find(
                  "expected 1 value or 6 (one per extra joint, arm_joint1 first), got 2"),
              std::string::npos)
        << e.what();
  }
}

TEST(RobotDefaults, CliLegMapEqualsScenarioLegMap) {
  // footfall trot --urdf ... --legs ... and the scenario file with robot.legs: the same run,
  // bit for bit.
  const std::string file = std::string(FOOTFALL_SOURCE_DIR) + "/tests/scenarios/data/robot_anybotics_legs.yaml";
  const fsc::SimulationConfig from_file = fsc::load_scenario_file(file).config;
  const fsc::SimulationConfig from_cli =
      fsc::cli_scenario("trot", {{"--urdf", urdf("anybotics_style_80kg.urdf")},
                                {"--legs", "FR=RF_FOOT,FL=LF_FOOT,RR=RH_FOOT,RL=LH_FOOT"},
                                {"--duration", "1"},
                                {"--settle", "0.5"},
                                {"--v", "0.5"}})
          .config;
  const fsc::SimulationResult a = fsc::run_simulation(from_file);
  const fsc::SimulationResult b = fsc::run_simulation(from_cli);
  std::string where;
  EXPECT_TRUE(fsc::traces_identical(a, b, &where)) << where;
  EXPECT_EQ(a.robot_json, b.robot_json);
  EXPECT_NE(a.robot_json.find("\"naming\": \"explicit\""), std::string::npos);
  // The derived stance is within the limits and the trot keeps it so.
  EXPECT_NE(a.robot_json.find("\"joint_limits\": {\"samples\": 0,"), std::string::npos) << a.robot_json;
}

TEST(RobotDefaults, RunLegsOverrideEqualsScenarioLegMap) {
  // footfall run FILE --legs ...: the leg map set on a file that has none (an override,
  // ScenarioOverrides) gives the same run as the file that spells robot.legs out.
  const std::string dir = std::string(FOOTFALL_SOURCE_DIR) + "/tests/scenarios/data";
  const std::string file = dir + "/robot_anybotics_legs.yaml";
  const std::string no_legs = "name: trot\nduration: 1.0\nsettle: 0.5\n"
                              "robot:\n  urdf: ../../model/urdf/anybotics_style_80kg.urdf\n"
                              "command:\n  v_forward: 0.5\n";
  const fsc::ScenarioFile with = fsc::load_scenario_file(file);
  const fsc::ScenarioFile set = fsc::parse_scenario(
      no_legs, file, dir,
      {{"robot.legs", fsc::legs_option_yaml("--legs", "FR=RF_FOOT,FL=LF_FOOT,RR=RH_FOOT,RL=LH_FOOT")}});
  const fsc::SimulationResult a = fsc::run_simulation(with.config);
  const fsc::SimulationResult b = fsc::run_simulation(set.config);
  std::string where;
  EXPECT_TRUE(fsc::traces_identical(a, b, &where)) << where;
  EXPECT_EQ(a.robot_json, b.robot_json);
  // A bad override is refused naming its key.
  try {
    (void)fsc::parse_scenario(no_legs, file, dir, {{"estimator.cutoff_hz", "-3"}});
    ADD_FAILURE() << "a negative cutoff was accepted";
  } catch (const fsc::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("estimator.cutoff_hz"), std::string::npos) << e.what();
  }
}

// A nominal stance outside the URDF's joint limits is refused before the run, naming the joint
// (the limit spring would throw the robot): by the scenario file at load time (exit 2), and by
// run_simulation for a config built in C++; with the limits off (joint_limit_scale 0) it runs.
TEST(RobotDefaults, ANominalStanceOutsideTheJointLimitsIsRefused) {
  const std::string text = "name: x\nduration: 0.05\nsettle: 0\nrobot: {urdf: " +
                           urdf("anybotics_style_80kg.urdf") + ", nominal_joints: [0, -0.8, 1.6]";
  const std::string why = "leg joint 2 (RF_KFE) = 1.6 rad is outside its limits [-2.6, 0.1] rad";
  try {
    (void)fsc::parse_scenario(text + "}\n", "x.yaml");
    ADD_FAILURE() << "a stance outside the limits loaded";
  } catch (const fsc::ScenarioError& e) {
    EXPECT_EQ(e.key(), "robot.nominal_joints");
    EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
  }
  fsc::SimulationConfig cfg = fsc::parse_scenario(text + ", joint_limit_scale: 0}\n", "x.yaml").config;
  EXPECT_NO_THROW((void)fsc::run_simulation(cfg));
  cfg.plant.joint_limit_scale = 1.0;
  try {
    (void)fsc::run_simulation(cfg);
    ADD_FAILURE() << "a start outside the limits ran";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("robot.nominal_joints: " + why), std::string::npos) << e.what();
  }
}

TEST(RobotDefaults, LegsOptionIsChecked) {
  EXPECT_EQ(fsc::legs_option_yaml("--legs", "RL=b,FR=a:j1:j2:j3"),
            "{FR: {foot: a, joints: [j1, j2, j3]}, RL: {foot: b}}");
  for (const char* bad : {"", "XX=a", "FR", "FR=a,FR=b", "FR=a:b", "FR="}) {
    EXPECT_THROW(fsc::legs_option_yaml("--legs", bad), fsc::UsageError) << bad;
  }
  try {
    (void)fsc::cli_scenario("trot", {{"--legs", "FR=no_such_link"}});
    ADD_FAILURE();
  } catch (const fsc::UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("--legs (robot.legs)"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no_such_link"), std::string::npos) << e.what();
  }
  // A URDF refused with both --urdf and --legs given: the error is the robot section's, so
  // both options are named (it was blamed on --legs alone).
  try {
    (void)fsc::cli_scenario("trot", {{"--urdf", std::string(FOOTFALL_SOURCE_DIR) +
                                                    "/tests/model/data/zero_mass.urdf"},
                                     {"--legs", "FR=FR_foot,FL=FL_foot,RR=RR_foot,RL=RL_foot"}});
    ADD_FAILURE();
  } catch (const fsc::UsageError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("--legs, --urdf (robot): ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("mass must be > 0"), std::string::npos) << e.what();
  }
}

TEST(RobotDefaults, ARobotThatFallsFailsStandAndRun) {
  fsc::StandConfig cfg;
  cfg.urdf = urdf("weak_knees_falls.urdf");
  cfg.duration = 1.0;
  const fsc::StandSummary s = fsc::run_stand(cfg, std::nullopt);
  EXPECT_EQ(s.failure.rfind("the robot fell", 0), 0u) << s.failure;
  // The collapsing knees pass their limits (the PD stand; the trot below falls by height
  // first, its stance legs damped): reported, naming a knee.
  EXPECT_GT(s.limit_samples, 0);
  EXPECT_NE(s.first_limit_joint.find("_calf_joint"), std::string::npos) << s.first_limit_joint;
  const fsc::ScenarioFile sf = fsc::load_scenario_file(
      std::string(FOOTFALL_SOURCE_DIR) + "/tests/scenarios/data/robot_weak_knees_trot.yaml");
  const fsc::SimulationResult r = fsc::run_simulation(sf.config);
  EXPECT_TRUE(r.locomotion.fell);
  // The run's JSON reports its joint-limit excursions (none before this fall).
  EXPECT_NE(r.robot_json.find("\"joint_limits\": {\"samples\": "), std::string::npos);
  const auto checks = fsc::check_expectations(sf.expectations_for(sf.modes.front()), r);
  ASSERT_FALSE(checks.empty());
  EXPECT_EQ(checks.back().bound.metric, "falls");
  EXPECT_FALSE(checks.back().passed);
}

TEST(RobotDefaults, ScenarioKeysOverrideDerivedValues) {
  // Derived first, then the file's keys: each given key wins, the others keep the derivation.
  const std::string base = "name: t\nduration: 1\nsettle: 0.5\nrobot:\n  urdf: " + urdf("odri_style_3kg.urdf");
  const fsc::SimulationConfig derived = fsc::parse_scenario(base + "\n", "mem.yaml").config;
  const fsc::RobotDefaults d =
      fsc::derive_robot_defaults(fm::load_quadruped(urdf("odri_style_3kg.urdf")));
  EXPECT_EQ(derived.controller.balance.mass, d.total_mass);
  EXPECT_EQ(derived.plant.contact.stiffness, d.contact_stiffness);
  EXPECT_EQ(derived.command.body_height, d.body_height);
  EXPECT_EQ(derived.fall_height, d.fall_height);
  EXPECT_TRUE(derived.nominal_joints == d.nominal_joints);
  const fsc::SimulationConfig over = fsc::parse_scenario(
      base + "\n  nominal_joints: [0, -0.7, 1.4]\nfall_height: 0.1\ncontact:\n  stiffness: 12345\n"
             "command:\n  body_height: 0.2\ncontroller:\n  balance:\n    mass: 3.5\n",
      "mem.yaml").config;
  EXPECT_EQ(over.controller.balance.mass, 3.5);
  EXPECT_EQ(over.plant.contact.stiffness, 12345);
  EXPECT_EQ(over.command.body_height, 0.2);
  EXPECT_EQ(over.fall_height, 0.1);
  EXPECT_EQ(over.nominal_joints[4], -0.7);
  EXPECT_EQ(over.nominal_joints[11], 1.4);
  EXPECT_EQ(over.controller.balance.inertia_B, d.inertia_B);  // not given: derived
  // The embedded Cheetah 3 keeps its hand-set values (the paper scenario is unchanged).
  const fsc::SimulationConfig c3 = fsc::parse_scenario("name: t\n", "mem.yaml").config;
  EXPECT_EQ(c3.controller.balance.mass, 45.07);
  EXPECT_EQ(c3.plant.contact.stiffness, 1e5);
  EXPECT_EQ(c3.command.body_height, 0.479);
}

TEST(RobotDefaults, ArmInTheEstimatorsModelCostsNothing) {
  // The estimator's model includes the arm (its encoders and hold torques are estimator
  // inputs); the plant moves it under its PD. Against the same robot with the arm welded (its six
  // joints fixed in the URDF), 4 s of trot at 0.5 m/s, seed 1: the disturbance observers'
  // foot-force errors agree within the run-to-run spread of this chaotic loop. Measured
  // (seeds 1-3, `footfall trot --urdf FILE --duration 4 --v 0.5 --seed S`): stance RMS
  // -0.34 / -0.21 / -0.23 N (of 28.2 N), settled swing -0.01 .. -0.02 N (of 1.5 N).
  const std::string arm = urdf("arm_on_trunk_14kg.urdf");
  std::ifstream in(arm);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string welded_text = std::regex_replace(
      ss.str(), std::regex(R"re(type="revolute"(><origin [^>]*/><parent link="arm_))re"),
      R"(type="fixed"$1)");
  const std::string welded = (std::filesystem::temp_directory_path() /
                              ("footfall_arm_welded_" + std::to_string(::getpid()) + ".urdf"))
                                 .string();
  std::ofstream(welded) << welded_text;
  ASSERT_TRUE(fm::load_quadruped(welded).extra_joints.empty());
  auto trot = [](const std::string& file) {
    return fsc::run_simulation(
        fsc::parse_scenario("name: t\nduration: 4\nsettle: 1\nrobot:\n  urdf: " + file +
                               "\ncommand:\n  v_forward: 0.5\n",
                           "mem.yaml")
            .config);
  };
  const fsc::SimulationResult a = trot(arm), w = trot(welded);
  std::filesystem::remove(welded);
  ASSERT_TRUE(a.complete && w.complete);
  EXPECT_FALSE(a.locomotion.fell);
  const int c = static_cast<int>(footfall::estimator::ObserverKind::kContinuous);
  EXPECT_LT(std::abs(a.force.stance[c] - w.force.stance[c]), 0.6);
  EXPECT_LT(std::abs(a.force.swing_settled[c] - w.force.swing_settled[c]), 0.05);
  // The FMU's 12 joint inputs cannot carry the arm: refused, naming the reason.
  try {
    (void)fsc::parse_scenario("name: t\nrobot:\n  urdf: " + arm + "\nestimator:\n  backend: fmi2\n",
                             "mem.yaml");
    ADD_FAILURE() << "the FMU backend was accepted for a robot with an arm";
  } catch (const fsc::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("12 joint inputs"), std::string::npos) << e.what();
  }
}

TEST(RobotDefaults, EstimatorTermsWithAnArmEqualThePlantsModel) {
  // The in-process estimator of a robot with an arm (loop_estimator, as the loop builds it) on
  // one sample: its Eigen terms over all 24 velocities equal Simbody's for the plant's model
  // (M u, g; legs first, the arm's six joints after them), so the arm is in the estimator's
  // model with the plant's joint order. The test robot has no rotors: exact to round-off.
  const fm::RobotDescription robot = fm::load_quadruped(urdf("arm_on_trunk_14kg.urdf"));
  ASSERT_EQ(robot.extra_joints.size(), 6u);
  const fm::RobotModel plant_model(robot);
  const fsc::SimulationConfig cfg;
  footfall::fmu::InProcessEstimator est = fsc::loop_estimator(cfg, robot);
  footfall::fmu::SensorSample s;
  const Eigen::Quaterniond quat_WB = Eigen::Quaterniond(0.9, 0.1, -0.2, 0.3).normalized();
  s.quat_WB << quat_WB.w(), quat_WB.x(), quat_WB.y(), quat_WB.z();
  s.w_B = Eigen::Vector3d(0.3, -0.2, 0.1);
  s.p_WB = Eigen::Vector3d(0.1, 0.2, 0.35);
  s.v_WB = Eigen::Vector3d(0.5, -0.1, 0.05);
  for (int j = 0; j < 12; ++j) {
    s.q_joint[j] = 0.1 * std::sin(1.0 + j);
    s.qd_joint[j] = 0.5 * std::cos(2.0 + j);
    s.tau_joint[j] = 3.0 * std::sin(0.5 * j);
  }
  s.q_extra = Eigen::VectorXd::LinSpaced(6, -0.4, 0.6);
  s.qd_extra = Eigen::VectorXd::LinSpaced(6, 0.7, -0.8);
  s.tau_extra = Eigen::VectorXd::LinSpaced(6, 1.0, 2.0);
  (void)est.update(0.0, s);
  const footfall::estimator::DynamicsTerms& d = est.dynamics();
  ASSERT_EQ(d.p.size(), 24);
  Eigen::VectorXd q(25), u(24), joints(18), rates(18);
  joints << s.q_joint, s.q_extra;
  rates << s.qd_joint, s.qd_extra;
  q = plant_model.make_q(quat_WB, s.p_WB, joints);
  u = plant_model.make_u(quat_WB * s.w_B, s.v_WB, rates);
  const Eigen::VectorXd p_ref = plant_model.mass_matrix(q) * u;
  const Eigen::VectorXd g_ref = plant_model.gravity_force(q);
  EXPECT_LT((d.p - p_ref).norm(), 1e-10 * p_ref.norm());
  EXPECT_LT((d.g - g_ref).norm(), 1e-10 * g_ref.norm());
  EXPECT_EQ(d.Stau.tail(6), s.tau_extra);
  // A sample without the arm's signals is refused, naming the count.
  footfall::fmu::SensorSample legs_only = s;
  legs_only.q_extra.resize(0);
  legs_only.qd_extra.resize(0);
  legs_only.tau_extra.resize(0);
  try {
    (void)est.update(0.001, legs_only);
    ADD_FAILURE() << "a sample without the arm's signals was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("6 extra joints"), std::string::npos) << e.what();
  }
}

TEST(RobotDefaults, StandSetEqualsItsOptionAndKeys) {
  // footfall stand --set KEY=VALUE: the same StandConfig as the option for that key, and the
  // key acts as in a scenario file (the arm's kp reaches the hold).
  const fsc::StandConfig by_option =
      fsc::cli_stand_config({{"--contact-stiffness", "54321"}, {"--duration", "0.2"}});
  const fsc::StandConfig by_set =
      fsc::cli_stand_config({{"--duration", "0.2"}}, {{"contact.stiffness", "54321"}});
  EXPECT_EQ(by_set.plant.contact.stiffness, 54321);
  EXPECT_TRUE(by_set.contact_stiffness_given);
  const fsc::StandSummary a = fsc::run_stand(by_option, std::nullopt),
                         b = fsc::run_stand(by_set, std::nullopt);
  EXPECT_EQ(a.contact_stiffness, 54321);
  EXPECT_EQ(a.final_normal_force, b.final_normal_force);  // the same run, bit for bit
  EXPECT_EQ(a.stats.steps, b.stats.steps);
  const fsc::StandConfig arm = fsc::cli_stand_config(
      {{"--urdf", urdf("arm_on_trunk_14kg.urdf")}, {"--duration", "0.2"}},
      {{"robot.extra_joints.kp", "40"}, {"robot.extra_joints.nominal", "[0, 0.5, -1, 0, 0.5, 0]"}});
  const fsc::StandSummary s = fsc::run_stand(arm, std::nullopt);
  ASSERT_EQ(s.extra_hold.size(), 6);
  EXPECT_EQ(s.extra_hold.kp[3], 40.0);
  EXPECT_EQ(s.extra_hold.q_nominal[1], 0.5);
  // The plant's drive rows reach the stand's plant: lumped rotors are another model of the
  // same robot (the rotor bodies welded to their carriers), so the stand's forces differ.
  const fsc::StandConfig lumped =
      fsc::cli_stand_config({{"--duration", "0.2"}}, {{"robot.rotors", "lumped"}});
  EXPECT_EQ(lumped.plant.rotors, fm::RotorModel::kLumped);
  EXPECT_EQ(fsc::cli_stand_config({}, {{"robot.joint_limit_scale", "0.5"}}).plant.joint_limit_scale, 0.5);
  EXPECT_FALSE(fsc::cli_stand_config({}, {{"robot.actuator", "false"}}).plant.actuator);
  const fsc::StandSummary exact =
      fsc::run_stand(fsc::cli_stand_config({{"--duration", "0.2"}}), std::nullopt);
  EXPECT_NE(fsc::run_stand(lumped, std::nullopt).final_trunk_height, exact.final_trunk_height);
  // Bad key, bad value, a key the stand does not use: UsageError naming the key.
  for (const auto& [key, value, needle] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {"contact.stiffnes", "1", "--set contact.stiffnes: unknown key"},
           {"contact.stiffness", "-5", "--set contact.stiffness: must be in"},
           {"estimator.cutoff_hz", "30", "--set estimator.cutoff_hz: not a key the stand uses"}}) {
    try {
      (void)fsc::cli_stand_config({}, {{key, value}});
      ADD_FAILURE() << key << " accepted";
    } catch (const fsc::UsageError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  }
}

TEST(RobotDefaults, EncodersComeFromTheUrdfUnlessTheScenarioSetsThem) {
  // The ODRI-style robot states 20000 counts per motor revolution (its transmissions'
  // <footfall:encoder>), the Unitree-style one 16384, the ANYbotics-style one nothing (the
  // default 4096). A scenario's sensors.encoder_counts overrides the URDF; the run's JSON
  // names the value and its source; the count size is the closed form 2 pi / (N x gear).
  const auto scenario = [](const std::string& robot, const std::string& extra) {
    return fsc::parse_scenario(
               "name: e\nduration: 0.1\nsettle: 0\nrobot: {urdf: " + urdf(robot) + "}\n" + extra,
               "e.yaml")
        .config;
  };
  const fsc::SimulationConfig odri = scenario("odri_style_3kg.urdf", "");
  EXPECT_EQ(odri.plant.sensors.encoder_counts_per_motor_rev, 20000);
  EXPECT_FALSE(odri.plant.encoder_counts_given);
  // The leg joints' sensor gear ratios stay SensorParams' (Cheetah 3's) whatever the URDF's
  // <mechanicalReduction> (9 here); the plant FMU does the same (plant_fmu_test.cpp).
  EXPECT_EQ(odri.plant.sensors.gear_ratio, fm::SensorParams{}.gear_ratio);
  const fm::RobotDescription odri_robot = fm::load_quadruped(urdf("odri_style_3kg.urdf"));
  const std::string json = fsc::robot_json(odri_robot, odri);
  EXPECT_NE(
      json.find("\"encoder_counts_per_motor_rev\": 20000, \"encoder_counts_source\": \"urdf\""),
      std::string::npos)
      << json;
  const fm::Sensors sensors(odri.plant.sensors);
  for (int j = 0; j < fm::kNumJoints; ++j)
    EXPECT_DOUBLE_EQ(sensors.resolution()[j],
                     2 * std::acos(-1.0) / (20000.0 * odri.plant.sensors.gear_ratio[j]));

  const fsc::SimulationConfig set =
      scenario("odri_style_3kg.urdf", "sensors: {encoder_counts: 8192}\n");
  EXPECT_EQ(set.plant.sensors.encoder_counts_per_motor_rev, 8192);
  EXPECT_NE(
      fsc::robot_json(odri_robot, set)
          .find("\"encoder_counts_per_motor_rev\": 8192, \"encoder_counts_source\": \"scenario\""),
      std::string::npos);

  const fsc::SimulationConfig any = scenario("anybotics_style_80kg.urdf", "");
  EXPECT_EQ(any.plant.sensors.encoder_counts_per_motor_rev,
            fm::SensorParams{}.encoder_counts_per_motor_rev);
  EXPECT_NE(fsc::robot_json(fm::load_quadruped(urdf("anybotics_style_80kg.urdf")), any)
                .find("\"encoder_counts_source\": \"default\""),
            std::string::npos);
  // Cheetah 3 states none: its default is untouched.
  EXPECT_EQ(fm::stated_encoder_counts(fm::load_quadruped(fm::embedded_cheetah3_urdf())), 0);

  // The arm's joints (no transmission) use the robot's counts and the legs' abad ratio.
  const fsc::SimulationConfig arm = scenario("arm_on_trunk_14kg.urdf", "");
  EXPECT_EQ(arm.plant.sensors.encoder_counts_per_motor_rev, 16384);
  const fm::JointEncoders extra =
      fm::extra_joint_encoders(arm.plant.sensors, fm::load_quadruped(urdf("arm_on_trunk_14kg.urdf")));
  ASSERT_EQ(extra.resolution().size(), 6);
  EXPECT_DOUBLE_EQ(extra.resolution()[0],
                   2 * std::acos(-1.0) / (16384.0 * arm.plant.sensors.gear_ratio[0]));
}

TEST(RobotDefaults, StandTakesTheUrdfEncodersUnlessTheOptionIsGiven) {
  const fsc::StandSummary urdf_counts = fsc::run_stand(
      fsc::cli_stand_config({{"--urdf", urdf("unitree_style_12kg.urdf")}, {"--duration", "0.05"}}),
      std::nullopt);
  EXPECT_EQ(urdf_counts.encoder_counts, 16384);
  EXPECT_EQ(urdf_counts.encoder_counts_source, "urdf");
  const fsc::StandConfig given = fsc::cli_stand_config({{"--urdf", urdf("unitree_style_12kg.urdf")},
                                                        {"--duration", "0.05"},
                                                        {"--encoder-counts", "4096"}});
  EXPECT_TRUE(given.plant.encoder_counts_given);
  const fsc::StandSummary option = fsc::run_stand(given, std::nullopt);
  EXPECT_EQ(option.encoder_counts, 4096);
  EXPECT_EQ(option.encoder_counts_source, "scenario");
  const fsc::StandSummary c3 =
      fsc::run_stand(fsc::cli_stand_config({{"--duration", "0.05"}}), std::nullopt);
  EXPECT_EQ(c3.encoder_counts, 4096);
  EXPECT_EQ(c3.encoder_counts_source, "default");
}

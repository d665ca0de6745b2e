// The ROS-convention test robots (tests/model/urdf/, written by make_test_urdfs.py): they load
// as written, with fixed links merged before the inertia checks, the leg naming families
// recognised, and the loader's warnings naming the absorbed links.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

#include "footfall/model/plant.hpp"
#include "footfall/model/robot_description.hpp"

namespace fm = footfall::model;

namespace {

std::string urdf(const std::string& name) {
  return std::string(FOOTFALL_SOURCE_DIR) + "/tests/model/urdf/" + name;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Sum of every <mass value="..."/> in the text (regex: independent of urdfdom and the merge).
double regex_mass_sum(const std::string& text) {
  const std::regex re(R"re(<mass\s+value\s*=\s*"([^"]+)")re");
  double sum = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it)
    sum += std::stod((*it)[1].str());
  return sum;
}

std::string error_of(const std::string& text) {
  try {
    (void)fm::parse_quadruped(text, "mem.urdf");
  } catch (const fm::ModelError& e) {
    return e.what();
  }
  return "";
}

bool has_warning(const fm::RobotDescription& r, const std::string& needle) {
  for (const auto& w : r.warnings)
    if (w.find(needle) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST(RobotUrdf, EveryTestRobotLoadsWithItsMassAndNaming) {
  struct Case {
    std::string file, naming_front, naming_hind, warning;
  };
  const std::vector<Case> cases = {
      {"unitree_style_12kg.urdf", "FR/FL/RR/RL", "FR/FL/RR/RL",
       "link 'base': inertia is not physical"},
      {"anybotics_style_80kg.urdf", "RF/LF/RH/LH", "RF/LF/RH/LH",
       "link 'lidar': inertia is not physical"},
      {"odri_style_3kg.urdf", "FR/FL/RR/RL", "FR/FL/HR/HL", ""},
      {"weak_knees_falls.urdf", "FR/FL/RR/RL", "FR/FL/RR/RL", ""},
      {"arm_on_trunk_14kg.urdf", "FR/FL/RR/RL", "FR/FL/RR/RL", ""},
  };
  for (const Case& c : cases) {
    const fm::RobotDescription r = fm::load_quadruped(urdf(c.file));
    // Total mass: the merge keeps every <mass> (massless frames add nothing), to rounding.
    EXPECT_NEAR(r.total_mass(), regex_mass_sum(slurp(urdf(c.file))), 1e-9) << c.file;
    EXPECT_EQ(r.num_revolute(), 12 + static_cast<int>(r.extra_joints.size())) << c.file;
    EXPECT_EQ(r.extra_joints.size(), c.file == "arm_on_trunk_14kg.urdf" ? 6u : 0u) << c.file;
    EXPECT_EQ(r.leg_naming[0].rfind(c.naming_front, 0), 0u) << c.file << ": " << r.leg_naming[0];
    EXPECT_EQ(r.leg_naming[3].rfind(c.naming_hind, 0), 0u) << c.file << ": " << r.leg_naming[3];
    if (!c.warning.empty()) {
      EXPECT_TRUE(has_warning(r, c.warning)) << c.file;
    }
    // Simbody builds it and its mass matrix is positive definite (the merged bodies are
    // physical: an independent check of the loader's rule).
    const fm::RobotModel model(r);
    const Eigen::VectorXd q = model.make_q(Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero(),
                                           Eigen::VectorXd::Constant(r.num_revolute(), 0.3));
    const Eigen::MatrixXd M = model.mass_matrix(q);
    EXPECT_NEAR(M(3, 3), r.total_mass(), 1e-9) << c.file;
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(M);
    EXPECT_GT(es.eigenvalues().minCoeff(), 0) << c.file;
  }
}

TEST(RobotUrdf, AnyboticsLegsMapToTheirJoints) {
  const fm::RobotDescription r = fm::load_quadruped(urdf("anybotics_style_80kg.urdf"));
  const auto& legs = *r.legs;
  // FR = RF, FL = LF, RR = RH, RL = LH; joints HAA, HFE, KFE in that order.
  const std::array<std::string, 4> prefix = {"RF", "LF", "RH", "LH"};
  for (int leg = 0; leg < 4; ++leg) {
    EXPECT_EQ(legs[leg].foot_link, prefix[leg] + "_FOOT");
    EXPECT_EQ(r.bodies[legs[leg].body[0]].joint, prefix[leg] + "_HAA");
    EXPECT_EQ(r.bodies[legs[leg].body[1]].joint, prefix[leg] + "_HFE");
    EXPECT_EQ(r.bodies[legs[leg].body[2]].joint, prefix[leg] + "_KFE");
  }
  EXPECT_NEAR(legs[0].foot_radius, 0.03, 0);
}

TEST(RobotUrdf, MergeRules) {
  const std::string text = slurp(urdf("unitree_style_12kg.urdf"));
  // The dummy root alone (not fixed to the trunk) would be a moving body with an unphysical
  // inertia: an error naming it. Here: make the trunk massless too, so the merged root body is
  // the dummy tensor plus nothing.
  std::string t = std::regex_replace(text, std::regex(R"(<mass value="5.2"/>)"), R"(<mass value="0"/>)");
  // A mass-0 link with an inertia is a frame (warning); the merged body is then only 'base'.
  std::string msg = error_of(t);
  EXPECT_NE(msg.find("link 'base' (merged with the links fixed to it: 'trunk' 'imu_link')"),
            std::string::npos) << msg;
  EXPECT_NE(msg.find("inertia is not physical"), std::string::npos) << msg;
  // A point mass as a whole moving body (the calf with zero inertia): positive semi-definite
  // only, an error naming the calf.
  t = std::regex_replace(text, std::regex(R"re((<link name="FR_calf"><inertial><origin xyz="[^"]*"/><mass value="0.2"/>)<inertia [^/]*/>)re"),
                         R"($1<inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>)");
  ASSERT_NE(t, text);
  msg = error_of(t);
  EXPECT_NE(msg.find("link 'FR_calf'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("not positive definite"), std::string::npos) << msg;
  // Negative mass stays an error even on a fixed link.
  t = std::regex_replace(text, std::regex(R"(<mass value="0.001"/>)"), R"(<mass value="-0.001"/>)");
  EXPECT_NE(error_of(t).find("link 'base': mass must be > 0 kg (got -0.001)"), std::string::npos);
}

// A root link 'world' joined to the trunk by a `floating` joint is ROS's "free-floating base"
// (Unitree's as2.urdf ships it): it loads as the same free-floating robot, with a warning. A
// `fixed` joint to the world stays a fixed base, refused for a quadruped.
TEST(RobotUrdf, AWorldLinkWithAFloatingJointIsAFreeFloatingBase) {
  const std::string text = slurp(urdf("unitree_style_12kg.urdf"));
  const std::string world = R"(<link name="world"/><joint name="world_to_base" type="floating">)"
                            R"(<origin xyz="0 0 0.5"/><parent link="world"/><child link="base"/>)"
                            R"(</joint>)";
  const std::size_t at = text.find('>', text.find("<robot")) + 1;
  std::string t = text;
  t.insert(at, world);
  const fm::RobotDescription plain = fm::parse_quadruped(text, "plain.urdf");
  const fm::RobotDescription floating = fm::parse_quadruped(t, "floating.urdf");
  ASSERT_EQ(floating.bodies.size(), plain.bodies.size());
  for (std::size_t i = 0; i < plain.bodies.size(); ++i) {
    EXPECT_EQ(floating.bodies[i].name, plain.bodies[i].name);
    EXPECT_EQ(floating.bodies[i].type, plain.bodies[i].type);
    EXPECT_EQ(floating.bodies[i].mass, plain.bodies[i].mass);
  }
  EXPECT_EQ(floating.bodies[0].type, fm::JointType::kFloating);
  EXPECT_TRUE(has_warning(floating, "link 'world' and its floating joint 'world_to_base' dropped"));
  std::string fixed = t;
  fixed.replace(fixed.find(R"(type="floating")"), 15, R"(type="fixed")");
  EXPECT_NE(error_of(fixed).find("is the world (fixed base)"), std::string::npos) << error_of(fixed);
}

// A ROS <transmission> on a fixed joint (ANYmal + Kinova's locked fingers) drives nothing: it
// is ignored with a warning; one naming a joint the URDF does not have stays an error.
TEST(RobotUrdf, ATransmissionOnAFixedJointIsIgnored) {
  const std::string text = slurp(urdf("unitree_style_12kg.urdf"));
  const auto with_transmission = [&](const std::string& joint) {
    std::string t = text;
    t.insert(t.rfind("</robot>"),
             "<transmission name=\"t_fixed\"><type>transmission_interface/SimpleTransmission</type>"
             "<joint name=\"" + joint + "\"><hardwareInterface>EffortJointInterface</hardwareInterface>"
             "</joint><actuator name=\"m\"><mechanicalReduction>1</mechanicalReduction></actuator>"
             "</transmission>");
    return t;
  };
  const fm::RobotDescription r = fm::parse_quadruped(with_transmission("floating_base"), "t.urdf");
  EXPECT_TRUE(has_warning(r, "transmission 't_fixed' on the fixed joint 'floating_base' ignored"));
  EXPECT_NE(error_of(with_transmission("no_such_joint")).find("joint 'no_such_joint' is not a revolute"),
            std::string::npos);
}

TEST(RobotUrdf, NamingIsCaseInsensitive) {
  // HyQ-style lower-case names (lf_foot ...) are the same family as ANYmal's.
  std::string t = slurp(urdf("anybotics_style_80kg.urdf"));
  for (const char* p : {"LF", "RF", "LH", "RH"}) {
    std::string lower = p;
    for (char& ch : lower) ch = static_cast<char>(std::tolower(ch));
    t = std::regex_replace(t, std::regex(std::string(p) + "_FOOT"), lower + "_foot");
  }
  const fm::RobotDescription r = fm::parse_quadruped(t, "mem.urdf");
  EXPECT_EQ((*r.legs)[0].foot_link, "rf_foot");
  EXPECT_EQ((*r.legs)[3].foot_link, "lh_foot");
}

TEST(RobotUrdf, ArmJointsAreListedApartFromTheLegs) {
  // The 6-joint arm on the trunk: its joints follow the 12 leg joints in q/u, in chain order,
  // each on a body whose ancestors are arm bodies or the trunk (none a leg's).
  const fm::RobotDescription r = fm::load_quadruped(urdf("arm_on_trunk_14kg.urdf"));
  ASSERT_EQ(r.extra_joints.size(), 6u);
  for (int k = 0; k < 6; ++k) {
    const fm::ExtraJointDesc& e = r.extra_joints[static_cast<std::size_t>(k)];
    EXPECT_EQ(e.name, "arm_joint" + std::to_string(k + 1));
    EXPECT_EQ(e.joint, 12 + k);
    EXPECT_EQ(e.body, 13 + k);
    EXPECT_EQ(r.bodies[static_cast<std::size_t>(e.body)].joint, e.name);
    EXPECT_EQ(r.bodies[static_cast<std::size_t>(e.body)].parent, k == 0 ? 0 : 12 + k);
  }
  for (int leg = 0; leg < 4; ++leg)
    for (int j = 0; j < 3; ++j) EXPECT_EQ((*r.legs)[leg].body[j], 1 + 3 * leg + j);
  // The default hold pose: 0 clamped into the limits (all six include 0).
  for (const double q : fm::default_extra_joint_pose(r)) EXPECT_EQ(q, 0.0);
}

TEST(RobotUrdf, LegJointsBeyondThreeAreRefused) {
  const std::string text = slurp(urdf("unitree_style_12kg.urdf"));
  // A 4-joint leg: the FR foot on a revolute (ankle) joint instead of a fixed one.
  std::string t = std::regex_replace(
      text,
      std::regex(
          R"re(<joint name="FR_foot_fixed" type="fixed">(<origin [^>]*/>)(<parent link="FR_calf"/><child link="FR_foot"/>))re"),
      R"re(<joint name="FR_ankle" type="revolute">$1$2<axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="5" velocity="10"/>)re");
  ASSERT_NE(t, text);
  std::string msg = error_of(t);
  EXPECT_NE(msg.find("leg FR: foot 'FR_foot' has 4 movable joints between it and the root, "
                     "expected 3 (abad, hip, knee); legs of 2 or of 4 and more joints are not "
                     "supported"),
            std::string::npos)
      << msg;
  // A joint hanging off a leg link but not on the foot's path (a knee-mounted sensor arm).
  t = std::regex_replace(
      text, std::regex("</robot>"),
      R"(<joint name="FR_probe_joint" type="revolute"><origin xyz="0 0 -0.1"/><parent link="FR_thigh"/><child link="FR_probe"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="5" velocity="10"/></joint>
<link name="FR_probe"><inertial><origin xyz="0 0 0"/><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial></link></robot>)");
  msg = error_of(t);
  EXPECT_NE(msg.find("joint 'FR_probe_joint' hangs off leg FR (link 'FR_thigh'): a leg has "
                     "exactly 3 revolute joints"),
            std::string::npos)
      << msg;
}

TEST(RobotUrdf, LockedArmIsTheFullModelWithTheArmJointsFrozen) {
  // Locking joints removes their coordinates: the locked model's mass matrix and gravity force
  // are the full model's rows and columns of the remaining coordinates (trunk, legs) at the
  // same pose, and its COM is the full model's (Simbody on both: independent of the merge).
  const fm::RobotDescription full = fm::load_quadruped(urdf("arm_on_trunk_14kg.urdf"));
  const std::vector<double> q_arm = {0.3, 0.7, -1.1, 0.2, -0.4, 0.5};
  const fm::RobotDescription locked = fm::lock_extra_joints(full, q_arm);
  EXPECT_TRUE(locked.extra_joints.empty());
  EXPECT_EQ(locked.num_revolute(), 12);
  EXPECT_NEAR(locked.total_mass(), full.total_mass(), 1e-12);
  const fm::RobotModel mf(full), ml(locked);
  Eigen::VectorXd legs(12), all(18);
  for (int j = 0; j < 12; ++j) legs[j] = 0.1 * (j % 3) - 0.2 + 0.01 * j;
  all << legs, Eigen::Map<const Eigen::VectorXd>(q_arm.data(), 6);
  const Eigen::Quaterniond R(Eigen::AngleAxisd(0.2, Eigen::Vector3d(1, 2, 3).normalized()));
  const Eigen::Vector3d p(0.1, -0.2, 0.4);
  const Eigen::VectorXd qf = mf.make_q(R, p, all), ql = ml.make_q(R, p, legs);
  const Eigen::MatrixXd Mf = mf.mass_matrix(qf), Ml = ml.mass_matrix(ql);
  ASSERT_EQ(Ml.rows(), 18);
  EXPECT_LT((Mf.topLeftCorner(18, 18) - Ml).cwiseAbs().maxCoeff(), 1e-12 * Mf.norm());
  EXPECT_LT((mf.gravity_force(qf).head(18) - ml.gravity_force(ql)).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_LT((mf.com_position(qf) - ml.com_position(ql)).norm(), 1e-12);
  // Wrong size: refused, naming the count.
  EXPECT_THROW((void)fm::lock_extra_joints(full, {0.0}), std::invalid_argument);
}

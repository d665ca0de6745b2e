// URDF -> RobotDescription -> Simbody: mass properties, layout, leg map and every bad-file
// message.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <tuple>

#include "footfall/model/plant.hpp"
#include "footfall/model/robot_description.hpp"

namespace fm = footfall::model;

namespace {

std::string data(const std::string& name) {
  return std::string(FOOTFALL_SOURCE_DIR) + "/tests/model/data/" + name;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Sum of every <mass value="..."/> in the file, read with a regex: independent of urdfdom and
// of our fixed-link merging.
double regex_mass_sum(const std::string& path) {
  const std::string text = slurp(path);
  const std::regex re(R"re(<mass\s+value\s*=\s*"([^"]+)")re");
  double sum = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator();
       ++it)
    sum += std::stod((*it)[1].str());
  return sum;
}

std::string expect_model_error(const std::string& path) {
  try {
    fm::load_quadruped(path);
  } catch (const fm::ModelError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ModelError for " << path;
  return {};
}

}  // namespace

TEST(RobotDescription, Cheetah3MassAndLayout) {
  const std::string path = fm::embedded_cheetah3_urdf();
  const fm::RobotDescription robot = fm::load_quadruped(path);
  EXPECT_NEAR(robot.total_mass(), regex_mass_sum(path), 1e-12);
  EXPECT_GT(robot.total_mass(), 35.0);  // a Cheetah 3-like robot is about 45 kg
  EXPECT_LT(robot.total_mass(), 50.0);
  ASSERT_EQ(robot.bodies.size(), 13u);
  ASSERT_TRUE(robot.legs.has_value());
  for (int leg = 0; leg < fm::kNumLegs; ++leg) {
    for (int r = 0; r < fm::kJointsPerLeg; ++r) {
      const auto& b = robot.bodies[(*robot.legs)[leg].body[r]];
      // The u index of the joint is 6 + 3 leg + r (estimator::leg_dof_start).
      EXPECT_EQ((*robot.legs)[leg].body[r], 1 + 3 * leg + r);
      EXPECT_NE(b.joint.find(std::string(fm::kLegNames[leg])), std::string::npos) << b.joint;
    }
    EXPECT_NEAR((*robot.legs)[leg].foot_radius, 0.02, 1e-12);
  }
}

TEST(RobotDescription, SimbodyAgreesWithDescriptionSums) {
  const fm::RobotDescription robot = fm::load_quadruped(fm::embedded_cheetah3_urdf());
  const fm::RobotModel model(robot);
  EXPECT_EQ(model.nq(), 19);
  EXPECT_EQ(model.nu(), 18);
  const Eigen::VectorXd q =
      model.make_q(Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero(),
                   Eigen::VectorXd::Zero(12));
  // Simbody's whole-system COM at q = 0 with the trunk at the origin equals the mass-weighted
  // sum of the description's body COMs; total mass from M's translational block.
  EXPECT_LT((model.com_position(q) - robot.com_root()).norm(), 1e-12);
  const Eigen::MatrixXd M = model.mass_matrix(q);
  EXPECT_NEAR(M(3, 3), robot.total_mass(), 1e-10);
  EXPECT_NEAR(M(5, 5), robot.total_mass(), 1e-10);
}

TEST(RobotDescription, LayoutIndependentOfFileOrder) {
  // Reverse the order of the <joint> elements in the file: urdfdom's child ordering changes,
  // our layout and dynamics must not.
  const std::string path = fm::embedded_cheetah3_urdf();
  const std::string text = slurp(path);
  // Only the joint elements (with a type), not the <joint> references inside <transmission>.
  const std::regex re(R"re(<joint name="[^"]+" type=[\s\S]*?</joint>)re");
  std::vector<std::string> joints;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator();
       ++it)
    joints.push_back(it->str());
  ASSERT_EQ(joints.size(), 16u);
  std::string stripped = std::regex_replace(text, re, "");
  std::string rev;
  for (auto it = joints.rbegin(); it != joints.rend(); ++it) rev += *it + "\n";
  stripped.insert(stripped.rfind("</robot>"), rev);
  const auto tmp = std::filesystem::temp_directory_path() / "footfall_reversed.urdf";
  std::ofstream(tmp) << stripped;

  const fm::RobotDescription a = fm::load_quadruped(path);
  const fm::RobotDescription b = fm::load_quadruped(tmp.string());
  ASSERT_EQ(a.bodies.size(), b.bodies.size());
  for (size_t i = 0; i < a.bodies.size(); ++i) {
    EXPECT_EQ(a.bodies[i].name, b.bodies[i].name);
    EXPECT_EQ(a.bodies[i].joint, b.bodies[i].joint);
  }
  std::filesystem::remove(tmp);
}

TEST(RobotDescription, GenericPendulumHasFixedBase) {
  const fm::RobotDescription robot = fm::load_urdf(data("pendulum.urdf"));
  EXPECT_FALSE(robot.floating());
  const fm::RobotModel model(robot);
  EXPECT_EQ(model.nq(), 1);
  EXPECT_EQ(model.nu(), 1);
}

TEST(RobotDescription, MismatchScalesMassAndAddsFriction) {
  const fm::RobotDescription robot = fm::load_quadruped(fm::embedded_cheetah3_urdf());
  fm::ModelMismatch mm;
  mm.mass_scale = 1.1;
  mm.added_friction = 0.5;
  const fm::RobotDescription off = fm::apply_mismatch(robot, mm);
  EXPECT_NEAR(off.total_mass(), 1.1 * robot.total_mass(), 1e-12);
  EXPECT_NEAR(off.bodies[3].friction, robot.bodies[3].friction + 0.5, 1e-15);
  mm.mass_scale = 0;
  EXPECT_THROW(fm::apply_mismatch(robot, mm), std::invalid_argument);
}

TEST(RobotDescription, BadFilesNameFileAndCulprit) {
  struct Case {
    std::string file, needle;
  };
  const std::vector<Case> cases = {
      {"does_not_exist.urdf", "cannot open URDF file"},
      {"malformed.urdf", "malformed URDF"},
      {"fixed_root.urdf", "no floating root"},
      {"missing_leg.urdf", "leg RL: no foot link"},
      {"missing_foot.urdf", "no foot link"},
      {"zero_mass.urdf", "mass must be > 0"},
      {"bad_inertia.urdf", "inertia is not physical"},
  };
  for (const Case& c : cases) {
    const std::string msg = expect_model_error(data(c.file));
    EXPECT_NE(msg.find(c.file), std::string::npos) << c.file << ": " << msg;
    EXPECT_NE(msg.find(c.needle), std::string::npos) << c.file << ": " << msg;
  }
}

TEST(RobotDescription, HindLegPrefixesAndExplicitLegMap) {
  // HR/HL naming for the hind legs is found by the default leg map; an explicit foot-link map
  // works for any naming.
  std::string text = slurp(fm::embedded_cheetah3_urdf());
  text = std::regex_replace(text, std::regex("RR_"), "HR_");
  text = std::regex_replace(text, std::regex("RL_"), "HL_");
  const auto hr = std::filesystem::temp_directory_path() / "footfall_hr.urdf";
  std::ofstream(hr) << text;
  const fm::RobotDescription a = fm::load_quadruped(hr.string());
  EXPECT_EQ((*a.legs)[2].foot_link, "HR_foot");
  EXPECT_EQ((*a.legs)[3].foot_link, "HL_foot");

  // pybullet's feet: FR_toe (A1, Aliengo), toeFR (Laikago), toe_fr (Mini Cheetah) are found.
  for (const auto& [re, out, fr] :
       {std::tuple{"(\\w\\w)_foot\"", "$1_toe\"", "FR_toe"},
        std::tuple{"(\\w\\w)_foot\"", "toe$1\"", "toeFR"},
        std::tuple{"(\\w\\w)_foot\"", "toe_$1\"", "toe_FR"}}) {
    std::ofstream(hr) << std::regex_replace(text, std::regex(re), out);
    const fm::RobotDescription t = fm::load_quadruped(hr.string());
    EXPECT_EQ((*t.legs)[0].foot_link, fr);
    for (int leg = 0; leg < fm::kNumLegs; ++leg)
      EXPECT_EQ((*t.legs)[leg].body, (*a.legs)[leg].body) << fr;
  }

  // Numbered feet (Ghost Robotics' Spirit 40 and Vision 60: toe0 FL, toe1 RL, toe2 FR, toe3
  // RR) go to the leg on whose side of the trunk their chain starts (x forward, y left).
  {
    std::string numbered = text;
    for (const auto& [from, to] : {std::pair{"FR_foot\"", "toe2\""}, std::pair{"FL_foot\"", "toe0\""},
                                   std::pair{"HR_foot\"", "toe3\""}, std::pair{"HL_foot\"", "toe1\""}})
      numbered = std::regex_replace(numbered, std::regex(from), to);
    std::ofstream(hr) << numbered;
    const fm::RobotDescription t = fm::load_quadruped(hr.string());
    const std::array<std::string, fm::kNumLegs> feet = {"toe2", "toe0", "toe3", "toe1"};
    for (int leg = 0; leg < fm::kNumLegs; ++leg) {
      EXPECT_EQ((*t.legs)[leg].foot_link, feet[leg]);
      EXPECT_EQ((*t.legs)[leg].body, (*a.legs)[leg].body);
      EXPECT_EQ(t.leg_naming[leg], "numbered (toe<N>, foot<N>) by position");
    }
    // Three numbered feet (one renamed): no assignment, the named search's message.
    std::ofstream(hr) << std::regex_replace(numbered, std::regex("\"toe3\""), "\"toe_x\"");
    try {
      (void)fm::load_quadruped(hr.string());
      ADD_FAILURE() << "three numbered feet were assigned";
    } catch (const fm::ModelError& e) {
      EXPECT_NE(std::string(e.what()).find("no foot link"), std::string::npos) << e.what();
    }
  }

  text = std::regex_replace(text, std::regex("_foot\""), "_tip\"");
  std::ofstream(hr) << text;
  EXPECT_THROW(fm::load_quadruped(hr.string()), fm::ModelError);
  fm::LegMapConfig cfg;
  cfg.foot_links = {"FR_tip", "FL_tip", "HR_tip", "HL_tip"};
  const fm::RobotDescription b = fm::load_quadruped(hr.string(), cfg);
  for (int leg = 0; leg < fm::kNumLegs; ++leg) {
    EXPECT_EQ((*b.legs)[leg].body, (*a.legs)[leg].body);
    EXPECT_LT(((*b.legs)[leg].p_KF - (*a.legs)[leg].p_KF).norm(), 1e-15);
  }
  std::filesystem::remove(hr);
}

// ---------------------------------------------------------------------------------------------
// Hostile files (found by fuzzing tests/fuzz/urdf_fuzz.cpp; the inputs are kept in
// tests/fuzz/corpus/urdf/). Each must be a ModelError naming the source and the culprit.

namespace {

// The ModelError message of parse_quadruped(text), or "" (with a test failure) if none.
std::string quadruped_error(const std::string& text) {
  try {
    (void)fm::parse_quadruped(text, "mem.urdf");
  } catch (const fm::ModelError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ModelError";
  return {};
}

std::string generic_error(const std::string& text) {
  try {
    (void)fm::parse_urdf(text, "mem.urdf");
  } catch (const fm::ModelError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ModelError";
  return {};
}

// The embedded robot with the first match of `re` replaced.
std::string cheetah_with(const std::string& re, const std::string& replacement) {
  const std::string text = slurp(fm::embedded_cheetah3_urdf());
  const std::string out =
      std::regex_replace(text, std::regex(re), replacement, std::regex_constants::format_first_only);
  EXPECT_NE(out, text) << re;
  return out;
}

const char* kLink =
    R"(<inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>)";

}  // namespace

TEST(RobotDescription, FromStringMatchesFile) {
  const std::string path = fm::embedded_cheetah3_urdf();
  const fm::RobotDescription a = fm::load_quadruped(path);
  const fm::RobotDescription b = fm::parse_quadruped(slurp(path), "text.urdf");
  EXPECT_EQ(b.source, "text.urdf");
  ASSERT_EQ(a.bodies.size(), b.bodies.size());
  for (size_t i = 0; i < a.bodies.size(); ++i) {
    EXPECT_EQ(a.bodies[i].name, b.bodies[i].name);
    EXPECT_EQ(a.bodies[i].mass, b.bodies[i].mass);
  }
  EXPECT_EQ(fm::parse_urdf(slurp(data("pendulum.urdf")), "p.urdf").bodies.size(),
            fm::load_urdf(data("pendulum.urdf")).bodies.size());
  const std::string msg = generic_error("<robot name='x'>");
  EXPECT_NE(msg.find("mem.urdf: malformed URDF"), std::string::npos) << msg;
}

TEST(RobotDescription, CycleOfJointsIsAnErrorNotAHang) {
  // FR's abad joint hangs off FR_foot instead of the trunk: FR_abad -> ... -> FR_foot -> FR_abad
  // is a cycle with no parentless link, so urdfdom still finds `trunk` as the root. The leg
  // map used to walk up from FR_foot forever.
  const std::string text =
      cheetah_with(R"(<parent link="trunk"/>(\s*)<child link="FR_abad"/>)",
                   R"(<parent link="FR_foot"/>$1<child link="FR_abad"/>)");
  for (const std::string& msg : {quadruped_error(text), generic_error(text)}) {
    EXPECT_NE(msg.find("mem.urdf: link 'FR_abad' is not connected to the root link 'trunk'"),
              std::string::npos) << msg;
  }
}

TEST(RobotDescription, NonFiniteAndAbsurdNumbers) {
  struct Case {
    std::string re, replacement, needle;
  };
  const std::vector<Case> cases = {
      // urdfdom cannot read these numbers; it logs an error but used to hand back a model
      // with the element dropped or zeroed (the trunk silently massless, say).
      {R"(<mass value="24.60004"/>)", R"(<mass value="nan"/>)", "malformed URDF: Inertial: mass [nan]"},
      {R"(<mass value="24.60004"/>)", R"(<mass value="1e400"/>)", "malformed URDF"},
      {R"(<mass value="24.60004"/>)", R"(<mass value="24.60004kg"/>)", "malformed URDF"},
      {R"(<mass value="24.60004"/>)", R"(<mass/>)", "malformed URDF"},
      {R"re(ixx="([0-9.e-]+)")re", R"(ixx="nan")", "malformed URDF"},
      {R"(<axis xyz="1 0 0"/>)", R"(<axis xyz="nan 0 0"/>)", "malformed URDF"},
      {R"(xyz="0.3 -0.128 0")", R"(xyz="0.3 -0.128 x")", "malformed URDF"},
      // Finite but absurd.
      {R"(<mass value="24.60004"/>)", R"(<mass value="-3"/>)", "link 'trunk': mass must be > 0"},
      {R"(<mass value="24.60004"/>)", R"(<mass value="1e7"/>)",
       "link 'trunk': mass must be finite and <= 1000000 kg (got 10000000)"},
      {R"re(ixx="([0-9.e-]+)")re", R"(ixx="1e300")",
       "link 'trunk': inertia entries must be finite and within +-1000000 kg m^2"},
      {R"re(ixx="([0-9.e-]+)")re", R"(ixx="-1")", "link 'trunk': inertia is not physical"},
      {R"(<axis xyz="1 0 0"/>)", R"(<axis xyz="0 0 0"/>)", "joint 'FR_abad_joint': zero axis"},
      {R"(<axis xyz="1 0 0"/>)", R"(<axis xyz="1e-12 0 0"/>)", "joint 'FR_abad_joint': zero axis"},
      {R"(xyz="0.3 -0.128 0")", R"(xyz="1e9 -0.128 0")",
       "joint 'FR_abad_joint': <origin> xyz (1000000000, -0.128, 0) must be finite and within "
       "+-1000 m"},
      {R"(lower="-1.0" upper="1.0")", R"(lower="1.0" upper="-1.0")",
       "joint 'FR_abad_joint': <limit> lower (1) must be <= upper (-1)"},
      {R"((\n\s+)<dynamics damping="0.1")", R"($1<dynamics damping="-0.1")",
       "joint 'FR_abad_joint': <dynamics> damping (-0.1) and friction (1) must be finite and >= 0"},
      {R"(<sphere radius="0.02"/>)", R"(<sphere radius="0"/>)",
       "foot link 'FR_foot': <collision> sphere radius must be in (0, 1] m, got 0"},
      {R"(<sphere radius="0.02"/>)", R"(<sphere radius="5"/>)", "sphere radius must be in (0, 1]"},
  };
  for (const Case& c : cases) {
    const std::string msg = quadruped_error(cheetah_with(c.re, c.replacement));
    EXPECT_EQ(msg.rfind("mem.urdf: ", 0), 0u) << msg;
    EXPECT_NE(msg.find(c.needle), std::string::npos) << c.replacement << ": " << msg;
  }
  fm::LegMapConfig legs;
  legs.default_foot_radius = -1;
  const std::string msg = [&] {
    try {
      (void)fm::parse_quadruped(slurp(fm::embedded_cheetah3_urdf()), "mem.urdf", legs);
    } catch (const fm::ModelError& e) {
      return std::string(e.what());
    }
    return std::string();
  }();
  EXPECT_NE(msg.find("default foot radius must be in (0, 1] m, got -1"), std::string::npos) << msg;
}

TEST(RobotDescription, SizeLinkAndDepthLimits) {
  // Too many links: refused after urdfdom's parse, before the builder runs.
  std::string many = "<robot name='many'><link name='l0'>" + std::string(kLink) + "</link>";
  for (int i = 1; i <= fm::kMaxLinks; ++i) {
    many += "<link name='l" + std::to_string(i) + "'>" + kLink + "</link><joint name='j" +
            std::to_string(i) + "' type='continuous'><parent link='l0'/><child link='l" +
            std::to_string(i) + "'/><axis xyz='0 0 1'/></joint>";
  }
  many += "</robot>";
  std::string msg = generic_error(many);
  EXPECT_NE(msg.find("1025 links, more than the limit of 1024"), std::string::npos) << msg;

  // A chain deeper than the limit (the builder recurses per joint).
  std::string deep = "<robot name='deep'><link name='l0'>" + std::string(kLink) + "</link>";
  for (int i = 1; i <= fm::kMaxTreeDepth + 1; ++i) {
    deep += "<link name='l" + std::to_string(i) + "'>" + kLink + "</link><joint name='j" +
            std::to_string(i) + "' type='fixed'><parent link='l" + std::to_string(i - 1) +
            "'/><child link='l" + std::to_string(i) + "'/></joint>";
  }
  deep += "</robot>";
  msg = generic_error(deep);
  EXPECT_NE(msg.find("link 'l129' is more than 128 joints deep"), std::string::npos) << msg;

  // Text over the size limit is refused before parsing.
  msg = generic_error(std::string(fm::kMaxUrdfBytes + 1, ' '));
  EXPECT_NE(msg.find("more than the limit of 4194304"), std::string::npos) << msg;
}

TEST(RobotDescription, MasslessFixedRobotHasZeroCom) {
  const fm::RobotDescription robot = fm::parse_urdf(
      "<robot name='r'><link name='world'/><joint name='w' type='fixed'><parent link='world'/>"
      "<child link='base'/></joint><link name='base'/></robot>",
      "mem.urdf");
  EXPECT_EQ(robot.total_mass(), 0.0);
  EXPECT_TRUE(robot.com_root().isZero(0));
}

TEST(RobotDescription, UnphysicalInertiaOnAWorldWeldedBaseIsIgnored) {
  // Found by the URDF fuzzer: a fixed-base robot whose base link breaks the triangle
  // inequality (5.1 > 0.1 + 0.1) passed the loader (a body welded to the world is exempt from
  // the moving-body rule) and then made Simbody's Inertia constructor throw. The base never
  // moves, so, as in MuJoCo and Pinocchio, the robot loads; the inertia is dropped with a
  // warning and mass and COM are kept.
  const fm::RobotDescription robot = fm::parse_urdf(
      "<robot name='r'><link name='world'/><joint name='w' type='fixed'><parent link='world'/>"
      "<child link='base'/></joint><link name='base'><inertial><mass value='2'/>"
      "<origin xyz='0 0 0.1'/><inertia ixx='5.1' iyy='0.1' izz='0.1' ixy='0' ixz='0' "
      "iyz='0'/></inertial></link><joint name='j' type='revolute'><parent link='base'/>"
      "<child link='arm'/><axis xyz='0 0 1'/><limit lower='-1' upper='1' effort='10' "
      "velocity='10'/></joint><link name='arm'><inertial><mass value='1'/><inertia ixx='0.01' "
      "iyy='0.01' izz='0.01' ixy='0' ixz='0' iyz='0'/></inertial></link></robot>",
      "mem.urdf");
  EXPECT_EQ(robot.total_mass(), 3.0);
  EXPECT_TRUE(robot.bodies[0].I_Bcom.isZero(0));
  ASSERT_EQ(robot.warnings.size(), 2u);  // the link's own warning and the grounded one
  EXPECT_NE(robot.warnings[1].find("link 'base'"), std::string::npos) << robot.warnings[1];
  EXPECT_NE(robot.warnings[1].find("welded to the world"), std::string::npos);
  const fm::RobotModel model(robot, fm::ModelOptions{}, nullptr);
  EXPECT_EQ(model.num_joints(), 1);
}

TEST(RobotDescription, LegMapNamingAFixedJointIsAnError) {
  // RL's knee made fixed, and the leg map names it anyway: the robot has 12 bodies, so the
  // search for the knee's body ended one past the last body, which was then read.
  const std::string text = cheetah_with(R"(<joint name="RL_knee_joint" type="revolute">)",
                                        R"(<joint name="RL_knee_joint" type="fixed">)");
  fm::LegMapConfig cfg;
  cfg.joints[3] = {"RL_abad_joint", "RL_hip_joint", "RL_knee_joint"};
  try {
    (void)fm::parse_quadruped(text, "mem.urdf", cfg);
    ADD_FAILURE() << "no ModelError";
  } catch (const fm::ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("mem.urdf: leg RL: joint 'RL_knee_joint' is not a "
                                         "revolute joint of the robot"),
              std::string::npos) << e.what();
  }
}

std::string leg_map_error(const fm::LegMapConfig& cfg) {
  try {
    (void)fm::parse_quadruped(slurp(fm::embedded_cheetah3_urdf()), "mem.urdf", cfg);
  } catch (const fm::ModelError& e) {
    return e.what();
  }
  return "";
}

// A leg map that swaps legs, shares a foot or lists a leg's joints out of order is refused with
// what is wrong (it ran, or said "not a revolute joint in a 3-joint chain"). Which leg is which
// comes from where its first joint sits on the trunk, with the trunk frame x forward, y left
// (REP 103, the ROS convention every public quadruped URDF we tried follows).
TEST(RobotDescription, LegMapErrorsSayWhatIsWrong) {
  fm::LegMapConfig swapped;
  swapped.foot_links = {"FL_foot", "FR_foot", "RR_foot", "RL_foot"};
  std::string msg = leg_map_error(swapped);
  EXPECT_NE(msg.find("leg FR: its first joint 'FL_abad_joint' is at x = 0.3 m, y = 0.128 m in the "
                     "trunk frame, not front (x > 0) right (y < 0)"),
            std::string::npos) << msg;
  fm::LegMapConfig front_rear;
  front_rear.foot_links = {"RR_foot", "RL_foot", "FR_foot", "FL_foot"};
  EXPECT_NE(leg_map_error(front_rear).find("leg FR: its first joint 'RR_abad_joint'"),
            std::string::npos) << leg_map_error(front_rear);
  fm::LegMapConfig shared;
  shared.foot_links = {"FR_foot", "FR_foot", "RR_foot", "RL_foot"};
  msg = leg_map_error(shared);
  EXPECT_NE(msg.find("legs FR and FL have the same foot 'FR_foot': each leg needs its own"),
            std::string::npos) << msg;
  fm::LegMapConfig order;
  order.joints[0] = {"FR_hip_joint", "FR_abad_joint", "FR_knee_joint"};
  msg = leg_map_error(order);
  EXPECT_NE(msg.find("leg FR: joint 'FR_hip_joint' is not the first (ab/ad) joint of a 3-joint "
                     "chain from the trunk"),
            std::string::npos) << msg;
  EXPECT_EQ(leg_map_error(fm::LegMapConfig{}), "");  // the embedded map itself loads
}

// A moving body whose principal moments break the triangle inequality (here FR_thigh with
// moments 0.001, 0.002, 0.004 kg m^2, as pybullet's Mini Cheetah thighs break it by 4.2 %) is
// refused, saying how to get past it; with balance_inertia it gets the mean of its moments
// (trace kept, as MuJoCo's compiler balanceinertia does), with a warning, and nothing else
// changes.
TEST(RobotDescription, BalanceInertiaGivesABadMovingBodyTheMeanOfItsMoments) {
  const std::string text = cheetah_with(
      R"re(<inertia ixx="0.00902243416" ixy="0.000389191727" ixz="-0.00129126649" iyy="0.00832522233" iyz="0.00323960233" izz="0.00217054361"/>)re",
      R"(<inertia ixx="0.001" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.004"/>)");
  const std::string msg = quadruped_error(text);
  EXPECT_NE(msg.find("link 'FR_thigh'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("violates the triangle inequality (robot.balance_inertia: true gives such a "
                     "body the mean of its principal moments"),
            std::string::npos)
      << msg;
  fm::LegMapConfig balance;
  balance.balance_inertia = true;
  const fm::RobotDescription r = fm::parse_quadruped(text, "mem.urdf", balance);
  const fm::RobotDescription plain = fm::parse_quadruped(slurp(fm::embedded_cheetah3_urdf()), "x");
  ASSERT_EQ(r.bodies.size(), plain.bodies.size());
  for (std::size_t i = 0; i < r.bodies.size(); ++i) {
    const fm::BodyDesc& b = r.bodies[i];
    EXPECT_EQ(b.mass, plain.bodies[i].mass) << b.name;
    if (b.name == "FR_thigh") {
      EXPECT_LT((b.I_Bcom - (0.007 / 3.0) * Eigen::Matrix3d::Identity()).norm(), 1e-18);
    } else {
      EXPECT_EQ(b.I_Bcom, plain.bodies[i].I_Bcom) << b.name;
    }
  }
  int warned = 0;
  for (const auto& w : r.warnings) {
    warned += w.find("link 'FR_thigh': principal moments 0.001, 0.002, 0.004 kg m^2 break the "
                     "triangle inequality; balanced to their mean") != std::string::npos;
    EXPECT_EQ(w.find("'FR_thigh': inertia is not physical"), std::string::npos) << w;
  }
  EXPECT_EQ(warned, 1);
  // A tensor that is not positive definite is refused either way.
  const std::string negative = cheetah_with(R"re(izz="0.00217054361")re", R"(izz="-0.001")");
  try {
    (void)fm::parse_quadruped(negative, "mem.urdf", balance);
    ADD_FAILURE() << "a negative moment was balanced";
  } catch (const fm::ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("not positive definite"), std::string::npos) << e.what();
  }
}

// A foot link whose collision is not a sphere (a mesh) gets the default sphere, with a warning.
TEST(RobotDescription, AFootWithoutACollisionSphereIsWarnedAbout) {
  const std::string text = cheetah_with(R"(<sphere radius="0.02"/>)", R"(<box size="0.02 0.02 0.02"/>)");
  const fm::RobotDescription r = fm::parse_quadruped(text, "mem.urdf");
  bool warned = false;
  for (const auto& w : r.warnings)
    warned |= w.find("foot link 'FR_foot' has no <collision> sphere: the foot is a sphere of "
                     "radius 0.02 m") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(RobotDescription, PercentSignsAreRefusedNotPrinted) {
  // urdfdom 3.0.1 logs "Unable to parse component [%s%s...]" with the text as printf's format:
  // the loader (and `footfall stand --urdf`) crashed with SIGSEGV on this.
  std::string msg =
      quadruped_error(cheetah_with(R"(xyz="0.3 -0.128 0")", R"(xyz="0.3 -0.128 %s%s%s%s%s%s")"));
  // Line 95 of the embedded cheetah3.urdf (its header comment grew with the drives section).
  EXPECT_NE(msg.find("mem.urdf: line 95: '%' is not accepted outside comments"),
            std::string::npos) << msg;
  msg = generic_error("<robot name='r'>\n<link name='a&#x25;n'/></robot>");
  EXPECT_NE(msg.find("mem.urdf: line 2: '%'"), std::string::npos) << msg;
  msg = generic_error("<robot name='r&#0037;s'/>");
  EXPECT_NE(msg.find("mem.urdf: line 1: '%'"), std::string::npos) << msg;
  // In a comment it is harmless.
  const fm::RobotDescription robot = fm::parse_urdf(
      "<!-- 100% --><robot name='r'><!-- %s --><link name='a'>" + std::string(kLink) +
          "</link></robot>",
      "mem.urdf");
  EXPECT_EQ(robot.bodies.size(), 1u);
}

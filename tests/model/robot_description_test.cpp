// URDF -> RobotDescription -> Simbody: mass properties, layout, leg map and every bad-file
// message.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>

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
  const std::regex re(R"re(<joint[\s\S]*?</joint>)re");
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

  text = std::regex_replace(text, std::regex("_foot\""), "_toe\"");
  std::ofstream(hr) << text;
  EXPECT_THROW(fm::load_quadruped(hr.string()), fm::ModelError);
  fm::LegMapConfig cfg;
  cfg.foot_links = {"FR_toe", "FL_toe", "HR_toe", "HL_toe"};
  const fm::RobotDescription b = fm::load_quadruped(hr.string(), cfg);
  for (int leg = 0; leg < fm::kNumLegs; ++leg) {
    EXPECT_EQ((*b.legs)[leg].body, (*a.legs)[leg].body);
    EXPECT_LT(((*b.legs)[leg].p_KF - (*a.legs)[leg].p_KF).norm(), 1e-15);
  }
  std::filesystem::remove(hr);
}

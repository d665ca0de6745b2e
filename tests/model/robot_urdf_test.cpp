// The ROS-convention test robots (tests/model/urdf/, written by make_test_urdfs.py): they load
// as written, with fixed links merged before the inertia checks, the leg naming families
// recognised, and the loader's warnings naming the absorbed links.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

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
      {"unitree_style_12kg.urdf", "FR/FL/RR/RL", "FR/FL/RR/RL", "link 'base': inertia is not physical"},
      {"anybotics_style_80kg.urdf", "RF/LF/RH/LH", "RF/LF/RH/LH", "link 'lidar': inertia is not physical"},
      {"odri_style_3kg.urdf", "FR/FL/RR/RL", "FR/FL/HR/HL", ""},
      {"weak_knees_falls.urdf", "FR/FL/RR/RL", "FR/FL/RR/RL", ""},
  };
  for (const Case& c : cases) {
    const fm::RobotDescription r = fm::load_quadruped(urdf(c.file));
    // Total mass: the merge keeps every <mass> (massless frames add nothing), to rounding.
    EXPECT_NEAR(r.total_mass(), regex_mass_sum(slurp(urdf(c.file))), 1e-9) << c.file;
    EXPECT_EQ(r.num_revolute(), 12) << c.file;
    EXPECT_EQ(r.leg_naming[0].rfind(c.naming_front, 0), 0u) << c.file << ": " << r.leg_naming[0];
    EXPECT_EQ(r.leg_naming[3].rfind(c.naming_hind, 0), 0u) << c.file << ": " << r.leg_naming[3];
    if (!c.warning.empty()) {
      EXPECT_TRUE(has_warning(r, c.warning)) << c.file;
    }
    // Simbody builds it and its mass matrix is positive definite (the merged bodies are
    // physical: an independent check of the loader's rule).
    const fm::RobotModel model(r);
    const Eigen::VectorXd q = model.make_q(Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero(),
                                           Eigen::VectorXd::Constant(12, 0.3));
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

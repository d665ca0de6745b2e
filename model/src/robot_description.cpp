#include "footfall/model/robot_description.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cctype>
#include <console_bridge/console.h>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <sstream>
#include <urdf_parser/urdf_parser.h>

namespace footfall::model {
namespace {

// urdfdom reports parse errors through console_bridge's global handler; collect them so the
// ModelError can quote them instead of letting them go to stderr.
class CollectingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      if (!text_.empty()) text_ += "; ";
      text_ += text;
    }
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

std::mutex& console_mutex() {
  static std::mutex m;
  return m;
}

[[noreturn]] void fail(const std::string& file, const std::string& what) {
  throw ModelError(file + ": " + what);
}

Eigen::Isometry3d to_iso(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y,
                                  pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return X;
}

// Mass properties of one rigid piece in some frame: mass, COM, inertia about the COM.
struct MassProps {
  double m = 0;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
};

Eigen::Matrix3d skew_sq(const Eigen::Vector3d& r) {  // |r|^2 I - r r^T (parallel-axis term)
  return r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose();
}

// Combines two pieces already expressed in the same frame.
MassProps combine(const MassProps& a, const MassProps& b) {
  MassProps out;
  out.m = a.m + b.m;
  if (out.m <= 0) return out;
  out.c = (a.m * a.c + b.m * b.c) / out.m;
  out.I = a.I + a.m * skew_sq(a.c - out.c) + b.I + b.m * skew_sq(b.c - out.c);
  return out;
}

// Checks an inertia about the COM: symmetric positive definite and the triangle inequality
// on its principal moments (any physical body satisfies both).
void check_inertia(const std::string& file, const std::string& link, const Eigen::Matrix3d& I) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(I);
  const Eigen::Vector3d d = es.eigenvalues();
  std::ostringstream os;
  os << "link '" << link << "': inertia is not physical (principal moments " << d(0) << ", "
     << d(1) << ", " << d(2) << " kg m^2): ";
  if (!(d(0) > 0)) fail(file, os.str() + "not positive definite");
  const double tol = 1e-9 * d.sum();
  if (d(0) + d(1) < d(2) - tol) fail(file, os.str() + "violates the triangle inequality");
}

MassProps link_mass_props(const std::string& file, const urdf::Link& link) {
  MassProps mp;
  if (!link.inertial) return mp;
  const urdf::Inertial& in = *link.inertial;
  if (!(in.mass > 0)) {
    std::ostringstream os;
    os << "link '" << link.name << "': mass must be > 0 kg (got " << in.mass << ")";
    fail(file, os.str());
  }
  Eigen::Matrix3d I_C;
  I_C << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  check_inertia(file, link.name, I_C);
  const Eigen::Isometry3d X_LC = to_iso(in.origin);  // inertia frame C in link frame L
  mp.m = in.mass;
  mp.c = X_LC.translation();
  mp.I = X_LC.linear() * I_C * X_LC.linear().transpose();
  return mp;
}

std::string upper(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char ch) { return std::toupper(ch); });
  return s;
}

// Sort key for child joints: leg joints first in leg order, then the rest by name.
struct ChildOrder {
  const std::map<std::string, int>* leg_rank = nullptr;
  int rank(const std::string& joint) const {
    if (leg_rank) {
      auto it = leg_rank->find(joint);
      if (it != leg_rank->end()) return it->second;
    }
    return 1 << 20;
  }
};

class Builder {
 public:
  Builder(std::string file, const urdf::ModelInterface& urdf,
          const std::map<std::string, int>* leg_rank)
      : file_(std::move(file)), urdf_(urdf), order_{leg_rank} {}

  RobotDescription build() {
    RobotDescription robot;
    robot.source = file_;
    robot.name = urdf_.getName();
    auto root = urdf_.getRoot();
    if (!root) fail(file_, "no root link");
    if (root->name == "world" && !root->inertial) {
      // Fixed base: the world link is Ground; its child is welded to it.
      if (root->child_joints.size() != 1)
        fail(file_, "root link 'world' must have exactly one child joint");
      const auto& j = *root->child_joints[0];
      auto child = urdf_.getLink(j.child_link_name);
      if (j.type == urdf::Joint::FIXED) {
        add_body(robot, *child, -1, j.name, JointType::kWeld,
                 to_iso(j.parent_to_joint_origin_transform), Eigen::Vector3d::UnitZ(), &j);
      } else {
        // A movable first joint: a massless welded ground body carries it.
        BodyDesc ground;
        ground.name = "world";
        ground.type = JointType::kWeld;
        robot.bodies.push_back(ground);
        visit_joint(robot, 0, Eigen::Isometry3d::Identity(), j);
      }
    } else {
      add_body(robot, *root, -1, "", JointType::kFloating, Eigen::Isometry3d::Identity(),
               Eigen::Vector3d::UnitZ(), nullptr);
    }
    check_masses(robot);
    return robot;
  }

 private:
  // Adds body for `link`, merging fixed children, then recurses into movable children.
  void add_body(RobotDescription& robot, const urdf::Link& link, int parent,
                const std::string& joint, JointType type, const Eigen::Isometry3d& X_PJ,
                const Eigen::Vector3d& axis, const urdf::Joint* uj) {
    const int index = static_cast<int>(robot.bodies.size());
    BodyDesc body;
    body.name = link.name;
    body.parent = parent;
    body.joint = joint;
    body.type = type;
    body.X_PJ = X_PJ;
    body.axis_J = axis;
    if (uj && type == JointType::kRevolute) {
      if (uj->limits && uj->type == urdf::Joint::REVOLUTE) {
        body.lower = uj->limits->lower;
        body.upper = uj->limits->upper;
      }
      if (uj->limits && uj->limits->effort > 0) body.effort = uj->limits->effort;
      if (uj->limits && uj->limits->velocity > 0) body.velocity = uj->limits->velocity;
      if (uj->dynamics) {
        body.damping = uj->dynamics->damping;
        body.friction = uj->dynamics->friction;
      }
    }
    robot.bodies.push_back(body);

    // Gather this body's rigid pieces (the link and everything fixed to it) and the movable
    // joints hanging off them, each with its frame relative to this body.
    MassProps mp;
    std::vector<std::pair<Eigen::Isometry3d, const urdf::Joint*>> movable;
    std::function<void(const urdf::Link&, const Eigen::Isometry3d&)> gather =
        [&](const urdf::Link& l, const Eigen::Isometry3d& X_BL) {
          MassProps piece = link_mass_props(file_, l);
          piece.c = X_BL * piece.c;
          piece.I = X_BL.linear() * piece.I * X_BL.linear().transpose();
          mp = combine(mp, piece);
          merged_into_[l.name] = index;
          link_in_body_[l.name] = X_BL;
          for (const auto& cj : l.child_joints) {
            const Eigen::Isometry3d X_BJ = X_BL * to_iso(cj->parent_to_joint_origin_transform);
            if (cj->type == urdf::Joint::FIXED) {
              gather(*urdf_.getLink(cj->child_link_name), X_BJ);
            } else {
              movable.emplace_back(X_BJ, cj.get());
            }
          }
        };
    gather(link, Eigen::Isometry3d::Identity());
    robot.bodies[index].mass = mp.m;
    robot.bodies[index].p_BCom = mp.c;
    robot.bodies[index].I_Bcom = mp.I;

    std::stable_sort(movable.begin(), movable.end(), [&](const auto& a, const auto& b) {
      const int ra = order_.rank(a.second->name), rb = order_.rank(b.second->name);
      return ra != rb ? ra < rb : a.second->name < b.second->name;
    });
    for (const auto& [X_BJ, cj] : movable) visit_joint(robot, index, X_BJ, *cj);
  }

  void visit_joint(RobotDescription& robot, int parent, const Eigen::Isometry3d& X_PJ,
                   const urdf::Joint& j) {
    if (j.type != urdf::Joint::REVOLUTE && j.type != urdf::Joint::CONTINUOUS)
      fail(file_, "joint '" + j.name + "': only revolute, continuous and fixed joints are "
                  "supported below the root");
    Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
    if (!(axis.norm() > 1e-9)) fail(file_, "joint '" + j.name + "': zero axis");
    add_body(robot, *urdf_.getLink(j.child_link_name), parent, j.name, JointType::kRevolute,
             X_PJ, axis.normalized(), &j);
  }

  void check_masses(const RobotDescription& robot) const {
    for (const auto& b : robot.bodies) {
      if (b.type == JointType::kWeld && b.parent < 0) continue;  // welded to Ground
      if (!(b.mass > 0))
        fail(file_, "link '" + b.name + "': has no mass (no <inertial> on it or on links fixed "
                    "to it); a moving body needs mass > 0");
    }
  }

 public:
  std::map<std::string, int> merged_into_;                // URDF link -> body index
  std::map<std::string, Eigen::Isometry3d> link_in_body_;  // URDF link frame in its body

 private:
  std::string file_;
  const urdf::ModelInterface& urdf_;
  ChildOrder order_;
};

urdf::ModelInterfaceSharedPtr parse(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) fail(path, "cannot open URDF file (not found)");
  std::ifstream in(path);
  if (!in) fail(path, "cannot open URDF file (not readable)");
  std::stringstream ss;
  ss << in.rdbuf();
  CollectingHandler handler;
  urdf::ModelInterfaceSharedPtr model;
  {
    std::lock_guard<std::mutex> lock(console_mutex());
    console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
    console_bridge::useOutputHandler(&handler);
    model = urdf::parseURDF(ss.str());
    console_bridge::useOutputHandler(previous);
  }
  if (!model) {
    fail(path, "malformed URDF: " + (handler.text().empty() ? std::string("urdfdom rejected it")
                                                            : handler.text()));
  }
  return model;
}

const std::array<std::vector<std::string>, kNumLegs> kLegPrefixes = {
    std::vector<std::string>{"FR"}, {"FL"}, {"RR", "HR"}, {"RL", "HL"}};

// Finds each leg's foot link and its three revolute joints (root to foot).
std::array<std::pair<std::string, std::array<std::string, kJointsPerLeg>>, kNumLegs> map_legs(
    const std::string& file, const urdf::ModelInterface& urdf, const LegMapConfig& cfg) {
  std::array<std::pair<std::string, std::array<std::string, kJointsPerLeg>>, kNumLegs> out;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const std::string leg_name(kLegNames[leg]);
    std::string foot = cfg.foot_links[leg];
    if (foot.empty()) {
      for (const auto& prefix : kLegPrefixes[leg]) {
        for (const auto& [name, link] : urdf.links_) {
          const std::string u = upper(name);
          if (u == prefix + "_FOOT" || u == prefix + "_FOOT_LINK") foot = name;
        }
        if (!foot.empty()) break;
      }
      if (foot.empty())
        fail(file, "leg " + leg_name + ": no foot link (looked for " + kLegPrefixes[leg][0] +
                       "_foot" + (kLegPrefixes[leg].size() > 1 ? " or " + kLegPrefixes[leg][1] +
                                                                       "_foot"
                                                                 : std::string()) +
                       "; set the leg map's foot link)");
    }
    auto link = urdf.getLink(foot);
    if (!link) fail(file, "leg " + leg_name + ": foot link '" + foot + "' not found");
    // Walk up to the root collecting movable joints.
    std::vector<std::string> chain;
    for (auto l = link; l && l->parent_joint; l = l->getParent()) {
      if (l->parent_joint->type != urdf::Joint::FIXED) chain.push_back(l->parent_joint->name);
    }
    std::reverse(chain.begin(), chain.end());
    std::array<std::string, kJointsPerLeg> joints = cfg.joints[leg];
    if (joints[0].empty()) {
      if (chain.size() != kJointsPerLeg) {
        fail(file, "leg " + leg_name + ": foot '" + foot + "' has " +
                       std::to_string(chain.size()) +
                       " movable joints between it and the root, expected 3 (abad, hip, knee)");
      }
      std::copy(chain.begin(), chain.end(), joints.begin());
    }
    for (int r = 0; r < kJointsPerLeg; ++r) {
      if (!urdf.getJoint(joints[r]))
        fail(file, "leg " + leg_name + ": joint '" + joints[r] + "' not found");
    }
    out[leg] = {foot, joints};
  }
  return out;
}

}  // namespace

double RobotDescription::total_mass() const {
  double m = 0;
  for (const auto& b : bodies) m += b.mass;
  return m;
}

Eigen::Vector3d RobotDescription::com_root() const {
  // Body poses in the root frame at q = 0 (revolute joints at zero: B = J).
  std::vector<Eigen::Isometry3d> X_RB(bodies.size(), Eigen::Isometry3d::Identity());
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < bodies.size(); ++i) {
    if (bodies[i].parent >= 0) X_RB[i] = X_RB[bodies[i].parent] * bodies[i].X_PJ;
    sum += bodies[i].mass * (X_RB[i] * bodies[i].p_BCom);
  }
  return sum / total_mass();
}

int RobotDescription::num_revolute() const {
  return static_cast<int>(std::count_if(bodies.begin(), bodies.end(), [](const BodyDesc& b) {
    return b.type == JointType::kRevolute;
  }));
}

RobotDescription load_urdf(const std::string& path) {
  auto urdf = parse(path);
  Builder builder(path, *urdf, nullptr);
  return builder.build();
}

RobotDescription load_quadruped(const std::string& path, const LegMapConfig& cfg) {
  auto urdf = parse(path);
  const auto root = urdf->getRoot();
  if (!root || (root->name == "world" && !root->inertial))
    fail(path, "no floating root: the root link '" + (root ? root->name : std::string("?")) +
                   "' is the world (fixed base); a quadruped needs a free-floating trunk as "
                   "its root link");
  const auto legs = map_legs(path, *urdf, cfg);
  std::map<std::string, int> rank;
  for (int leg = 0; leg < kNumLegs; ++leg)
    for (int r = 0; r < kJointsPerLeg; ++r) rank[legs[leg].second[r]] = leg * kJointsPerLeg + r;
  Builder builder(path, *urdf, &rank);
  RobotDescription robot = builder.build();

  std::array<LegDesc, kNumLegs> legs_out;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    LegDesc& ld = legs_out[leg];
    for (int r = 0; r < kJointsPerLeg; ++r) {
      const std::string& jn = legs[leg].second[r];
      auto it = std::find_if(robot.bodies.begin(), robot.bodies.end(),
                             [&](const BodyDesc& b) { return b.joint == jn; });
      ld.body[r] = static_cast<int>(it - robot.bodies.begin());
      const int expected = 1 + leg * kJointsPerLeg + r;  // body 0 is the trunk
      if (ld.body[r] != expected || robot.bodies[ld.body[r]].type != JointType::kRevolute)
        fail(path, "leg " + std::string(kLegNames[leg]) + ": joint '" + jn +
                       "' is not a revolute joint in a 3-joint chain from the trunk");
    }
    ld.foot_link = legs[leg].first;
    if (builder.merged_into_.at(ld.foot_link) != ld.body[2])
      fail(path, "leg " + std::string(kLegNames[leg]) + ": foot link '" + ld.foot_link +
                     "' is not fixed to the knee link '" + robot.bodies[ld.body[2]].name + "'");
    ld.p_KF = builder.link_in_body_.at(ld.foot_link).translation();
    ld.foot_radius = cfg.default_foot_radius;
    auto foot_link = urdf->getLink(ld.foot_link);
    for (const auto& col : foot_link->collision_array) {
      if (col && col->geometry && col->geometry->type == urdf::Geometry::SPHERE) {
        ld.foot_radius = static_cast<const urdf::Sphere&>(*col->geometry).radius;
        ld.p_KF = builder.link_in_body_.at(ld.foot_link) *
                  to_iso(col->origin).translation();  // sphere centre is the foot point
        break;
      }
    }
  }
  if (robot.num_revolute() != kNumJoints)
    fail(path, "expected 12 revolute joints (4 legs x 3), found " +
                   std::to_string(robot.num_revolute()));
  robot.legs = legs_out;
  return robot;
}

bool ModelMismatch::is_identity() const {
  return mass_scale == 1.0 && inertia_scale == 1.0 && com_offset_B.isZero(0) &&
         added_damping == 0.0 && added_friction == 0.0;
}

RobotDescription apply_mismatch(RobotDescription robot, const ModelMismatch& mm) {
  if (!(mm.mass_scale > 0) || !(mm.inertia_scale > 0))
    throw std::invalid_argument("model mismatch: mass_scale and inertia_scale must be > 0");
  if (!(mm.added_damping >= 0) || !(mm.added_friction >= 0))
    throw std::invalid_argument("model mismatch: added_damping and added_friction must be >= 0");
  for (auto& b : robot.bodies) {
    if (b.mass <= 0) continue;
    b.mass *= mm.mass_scale;
    b.I_Bcom *= mm.mass_scale * mm.inertia_scale;
    b.p_BCom += mm.com_offset_B;
    if (b.type == JointType::kRevolute) {
      b.damping += mm.added_damping;
      b.friction += mm.added_friction;
    }
  }
  return robot;
}

std::string embedded_cheetah3_urdf() { return std::string(FOOTFALL_DATA_DIR) + "/urdf/cheetah3.urdf"; }

}  // namespace footfall::model

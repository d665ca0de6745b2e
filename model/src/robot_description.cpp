// URDF -> RobotDescription (robot_description.hpp): urdfdom's tree checked, fixed links merged
// into their bodies and then checked, the legs found by name or leg map, the feet's spheres.
// The <transmission> extension: urdf_transmission.cpp; descriptions derived from a
// description (locked extra joints, mismatch, rotor approximations): robot_variants.cpp.
#include "footfall/model/robot_description.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cctype>
#include <limits>
#include <optional>
#include <cmath>
#include <console_bridge/console.h>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <sstream>
#include <string_view>
#include <urdf_parser/urdf_parser.h>

#include "footfall/model/data_paths.hpp"
#include "urdf_detail.hpp"

namespace footfall::model {

namespace urdf_detail {

void check_inertia_of(const std::string& file, const std::string& what, const Eigen::Matrix3d& I,
                      const std::string& triangle_hint) {
  if (!I.allFinite() || I.cwiseAbs().maxCoeff() > kMaxInertia) {
    std::ostringstream os;
    os << what << ": inertia entries must be finite and within +-"
       << num(kMaxInertia) << " kg m^2 (ixx " << I(0, 0) << ", iyy " << I(1, 1) << ", izz "
       << I(2, 2) << ", ixy " << I(0, 1) << ", ixz " << I(0, 2) << ", iyz " << I(1, 2) << ")";
    fail(file, os.str());
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(I);
  const Eigen::Vector3d& d = es.eigenvalues();
  std::ostringstream os;
  os << what << ": inertia is not physical (principal moments " << d(0) << ", "
     << d(1) << ", " << d(2) << " kg m^2): ";
  if (!(d(0) > 0)) fail(file, os.str() + "not positive definite");
  const double tol = 1e-9 * d.sum();
  if (d(0) + d(1) < d(2) - tol)
    fail(file, os.str() + "violates the triangle inequality" + triangle_hint);
}

}  // namespace urdf_detail

namespace {

using urdf_detail::cat;
using urdf_detail::check_inertia_of;
using urdf_detail::check_pose;
using urdf_detail::combine;
using urdf_detail::fail;
using urdf_detail::MassProps;
using urdf_detail::num;
using urdf_detail::read_transmissions;
using urdf_detail::to_iso;


// urdfdom reports parse errors through console_bridge's global handler; collect them so the
// ModelError can quote them instead of letting them go to stderr.
class CollectingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      if (!text_.empty()) text_ += "; ";
      text_ += text;
    }
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors_ = true;
  }
  const std::string& text() const { return text_; }
  bool errors() const { return errors_; }

 private:
  std::string text_;
  bool errors_ = false;
};

std::mutex& console_mutex() {
  static std::mutex m;
  return m;
}

void check_inertia(const std::string& file, const std::string& link, const Eigen::Matrix3d& I,
                   const std::string& triangle_hint = "") {
  check_inertia_of(file, "link '" + link + "'", I, triangle_hint);
}

// A moving body's inertia is refused with this way past it.
constexpr const char* kBalanceHint =
    " (robot.balance_inertia: true gives such a body the mean of its principal moments, as "
    "MuJoCo's balanceinertia does)";

// True when I (about the COM) is symmetric positive definite and its principal moments obey
// the triangle inequality (to 1e-9 of their sum): the moving-body rule of check_inertia_of.
bool physical_inertia(const Eigen::Matrix3d& I) {
  if (!I.allFinite()) return false;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(I);
  const Eigen::Vector3d& d = es.eigenvalues();
  return d(0) > 0 && d(0) + d(1) >= d(2) - 1e-9 * d.sum();
}

// The warning for a link with mass whose own inertia is not physical (kept as given; the merged
// body decides: Builder::check_masses). Builder::balance drops it again by this text.
std::string absorbed_warning(const std::string& link) {
  return "link '" + link + "': inertia is not physical (not positive definite or violates the "
         "triangle inequality); absorbed into the body it is fixed to";
}

// One link's own <inertial> in its link frame. The per-link rules (the ROS conventions
// Pinocchio's and MuJoCo's URDF readers accept): a negative or absurd mass, or absurd or
// non-finite numbers, are errors; a link with mass 0 (or no <inertial>) is a frame and
// contributes nothing (an inertia given with it is ignored, with a warning); a positive mass
// whose inertia is not physical (a dummy 1e-6 tensor, a sensor link breaking the triangle
// inequality) is kept as given and only warned about here: whether that matters is decided
// on the merged body (Builder::check_masses), where a small unphysical piece is absorbed by
// the physical link it is fixed to.
MassProps link_mass_props(const std::string& file, const urdf::Link& link,
                          std::vector<std::string>& warnings) {
  MassProps mp;
  if (!link.inertial) return mp;
  const urdf::Inertial& in = *link.inertial;
  if (!(in.mass >= 0)) {
    std::ostringstream os;
    os << "link '" << link.name << "': mass must be > 0 kg (got " << in.mass << ")";
    fail(file, os.str());
  }
  if (!(in.mass <= kMaxMass))
    fail(file, "link '" + link.name + "': mass must be finite and <= " + num(kMaxMass) +
                   " kg (got " + num(in.mass) + ")");
  check_pose(file, "link '" + link.name + "': <inertial><origin>", in.origin);
  Eigen::Matrix3d I_C;
  I_C << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  if (!I_C.allFinite() || I_C.cwiseAbs().maxCoeff() > kMaxInertia)
    check_inertia(file, link.name, I_C);  // throws with the entries
  if (in.mass == 0) {
    if (!I_C.isZero(0))
      warnings.push_back("link '" + link.name + "': mass 0 with a nonzero inertia: treated as a "
                         "massless frame (inertia ignored)");
    return mp;
  }
  if (!physical_inertia(I_C) && !I_C.isZero(0)) warnings.push_back(absorbed_warning(link.name));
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
          const std::map<std::string, int>* leg_rank, bool balance_inertia = false)
      : file_(std::move(file)), urdf_(urdf), order_{leg_rank}, balance_inertia_(balance_inertia) {}

  // `warnings`: what reading the text already said (ParsedUrdf::warnings), listed first.
  RobotDescription build(const std::vector<std::string>& warnings) {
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
    ignore_grounded_inertia(robot);
    check_masses(robot);
    robot.warnings = warnings;
    robot.warnings.insert(robot.warnings.end(), warnings_.begin(), warnings_.end());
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
      check_joint_numbers(*uj);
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
          MassProps piece = link_mass_props(file_, l, warnings_);
          if (&l != &link) body_links_[index].push_back(l.name);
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

  // <limit> and <dynamics> of a movable joint: finite, lower <= upper, damping and friction
  // >= 0 (an effort or velocity <= 0 means "not given" and keeps the default).
  void check_joint_numbers(const urdf::Joint& j) const {
    const std::string what = "joint '" + j.name + "': ";
    if (j.limits) {
      const urdf::JointLimits& l = *j.limits;
      if (!std::isfinite(l.lower) || !std::isfinite(l.upper) || !std::isfinite(l.effort) ||
          !std::isfinite(l.velocity))
        fail(file_, what + "<limit> values must be finite (lower " + num(l.lower) + ", upper " +
                        num(l.upper) + ", effort " + num(l.effort) + ", velocity " +
                        num(l.velocity) + ")");
      if (j.type == urdf::Joint::REVOLUTE && !(l.lower <= l.upper))
        fail(file_, what + "<limit> lower (" + num(l.lower) + ") must be <= upper (" +
                        num(l.upper) + ")");
    }
    if (j.dynamics) {
      const urdf::JointDynamics& d = *j.dynamics;
      if (!std::isfinite(d.damping) || !(d.damping >= 0) || !std::isfinite(d.friction) ||
          !(d.friction >= 0))
        fail(file_, what + "<dynamics> damping (" + num(d.damping) + ") and friction (" +
                        num(d.friction) + ") must be finite and >= 0");
    }
  }

  void visit_joint(RobotDescription& robot, int parent, const Eigen::Isometry3d& X_PJ,
                   const urdf::Joint& j) {
    if (j.type != urdf::Joint::REVOLUTE && j.type != urdf::Joint::CONTINUOUS)
      fail(file_, "joint '" + j.name + "': only revolute, continuous and fixed joints are "
                  "supported below the root");
    Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
    if (!axis.allFinite())
      fail(file_, "joint '" + j.name + "': axis (" + num(axis.x()) + ", " + num(axis.y()) + ", " +
                      num(axis.z()) + ") must be finite");
    if (!(axis.norm() > 1e-9)) fail(file_, "joint '" + j.name + "': zero axis");
    add_body(robot, *urdf_.getLink(j.child_link_name), parent, j.name, JointType::kRevolute,
             X_PJ, axis.normalized(), &j);
  }

  // A root welded to the world (fixed base) never moves, so its mass properties do not enter
  // the dynamics (MuJoCo and Pinocchio load such a base whatever its inertia). An unphysical
  // inertia there is dropped with a warning (mass and COM kept, so total_mass() is unchanged):
  // Simbody refuses to build a body with it.
  void ignore_grounded_inertia(RobotDescription& robot) {
    if (robot.bodies.empty()) return;
    BodyDesc& b = robot.bodies[0];
    if (b.type != JointType::kWeld || b.parent >= 0 || !(b.mass > 0)) return;
    if (physical_inertia(b.I_Bcom)) return;
    warnings_.push_back("link '" + b.name + "': inertia is not physical (not positive definite "
                        "or violates the triangle inequality); ignored, the link is welded to "
                        "the world");
    b.I_Bcom.setZero();
  }

  // The merged bodies (a link and everything fixed to it): a moving body needs mass > 0 and a
  // physical inertia about its COM (balanced first if asked); a welded root (fixed base) may
  // be massless.
  void check_masses(RobotDescription& robot) {
    for (std::size_t i = 0; i < robot.bodies.size(); ++i) {
      BodyDesc& b = robot.bodies[i];
      if (b.type == JointType::kWeld && b.parent < 0) continue;  // welded to Ground
      const auto merged = body_links_.find(static_cast<int>(i));
      std::string with;
      if (merged != body_links_.end()) {
        with = " (merged with the links fixed to it:";
        for (const auto& n : merged->second) with += " '" + n + "'";
        with += ")";
      }
      if (!(b.mass > 0))
        fail(file_, "link '" + b.name + "': mass must be > 0 kg for a moving body (no <inertial> "
                    "with mass > 0 on it or on the links fixed to it)");
      if (balance_inertia_) balance(b, merged == body_links_.end() ? nullptr : &merged->second);
      if (merged == body_links_.end()) {
        check_inertia(file_, b.name, b.I_Bcom, kBalanceHint);
      } else {
        check_inertia_of(file_, "link '" + b.name + "'" + with, b.I_Bcom, kBalanceHint);
      }
    }
  }

 public:
  std::vector<std::string> warnings_;                     // absorbed or ignored inertias
  std::map<int, std::vector<std::string>> body_links_;    // body -> links merged into it
  std::map<std::string, int> merged_into_;                // URDF link -> body index
  std::map<std::string, Eigen::Isometry3d> link_in_body_;  // URDF link frame in its body

 private:
  // LegMapConfig::balance_inertia: a positive-definite I_Bcom whose principal moments break
  // the triangle inequality becomes their mean times the identity (trace kept). Its links'
  // own "absorbed" warnings are replaced by this one (nothing absorbed them).
  void balance(BodyDesc& b, const std::vector<std::string>* merged_links) {
    if (!b.I_Bcom.allFinite() || physical_inertia(b.I_Bcom)) return;  // else check_inertia_of
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(b.I_Bcom);
    const Eigen::Vector3d& d = es.eigenvalues();  // ascending
    if (!(d(0) > 0)) return;  // not positive definite: refused by check_inertia_of
    const double mean = d.sum() / 3.0;
    b.I_Bcom = mean * Eigen::Matrix3d::Identity();
    std::ostringstream os;
    os << "link '" << b.name << "': principal moments " << d(0) << ", " << d(1) << ", " << d(2)
       << " kg m^2 break the triangle inequality; balanced to their mean " << mean
       << " kg m^2 each (robot.balance_inertia)";
    std::vector<std::string> links{b.name};
    if (merged_links != nullptr) links.insert(links.end(), merged_links->begin(), merged_links->end());
    for (const std::string& n : links) std::erase(warnings_, absorbed_warning(n));
    warnings_.push_back(os.str());
  }

  std::string file_;
  const urdf::ModelInterface& urdf_;
  ChildOrder order_;
  bool balance_inertia_ = false;
};

// The tree urdfdom built: at most kMaxLinks links and joints, every link reachable from the
// root exactly once (urdfdom finds the root as the one link without a parent, but a cycle of
// joints elsewhere has no parentless link and is left hanging), no deeper than kMaxTreeDepth,
// and every joint origin finite. Iterative, so a deep file cannot overflow the stack here.
void check_tree(const std::string& file, const urdf::ModelInterface& urdf) {
  if (urdf.links_.size() > static_cast<std::size_t>(kMaxLinks))
    fail(file, std::to_string(urdf.links_.size()) + " links, more than the limit of " +
                   std::to_string(kMaxLinks));
  if (urdf.joints_.size() > static_cast<std::size_t>(kMaxLinks))
    fail(file, std::to_string(urdf.joints_.size()) + " joints, more than the limit of " +
                   std::to_string(kMaxLinks));
  const auto root = urdf.getRoot();
  if (!root) fail(file, "no root link");
  std::map<std::string, int> depth{{root->name, 0}};
  std::vector<const urdf::Link*> todo{root.get()};
  while (!todo.empty()) {
    const urdf::Link* l = todo.back();
    todo.pop_back();
    const int d = depth.at(l->name) + 1;
    for (const auto& cj : l->child_joints) {
      if (!cj) continue;
      check_pose(file, "joint '" + cj->name + "': <origin>", cj->parent_to_joint_origin_transform);
      const auto child = urdf.getLink(cj->child_link_name);
      if (!child) fail(file, "joint '" + cj->name + "': child link '" + cj->child_link_name +
                                 "' not found");
      if (!depth.emplace(child->name, d).second)
        fail(file, "link '" + child->name + "' is reached twice from the root (the joints do "
                   "not form a tree)");
      if (d > kMaxTreeDepth)
        fail(file, "link '" + child->name + "' is more than " + std::to_string(kMaxTreeDepth) +
                       " joints deep below the root (limit)");
      todo.push_back(child.get());
    }
  }
  for (const auto& [name, link] : urdf.links_) {
    if (!depth.count(name))
      fail(file, "link '" + name + "' is not connected to the root link '" + root->name +
                     "' (a second tree, or a cycle of joints)");
  }
}

// urdfdom 3.0.1 hands some messages built from the file's text to console_bridge as the printf
// format (e.g. "Unable to parse component [<text>] to a double"), so a '%' in an attribute is a
// format-string bug: "%s%s%s" as a coordinate crashed the loader. '%' is therefore refused
// anywhere but in comments, also as a character reference (&#37;, &#x25;).
void check_no_percent(const std::string& file, const std::string& text) {
  int line = 1;
  const std::size_t n = text.size();
  for (std::size_t i = 0; i < n; ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      continue;
    }
    if (c == '<' && text.compare(i, 4, "<!--") == 0) {
      const std::size_t end = text.find("-->", i + 4);
      if (end == std::string::npos) return;  // unterminated: the XML parser reports it
      line += static_cast<int>(std::count(text.begin() + static_cast<std::ptrdiff_t>(i),
                                          text.begin() + static_cast<std::ptrdiff_t>(end), '\n'));
      i = end + 2;
      continue;
    }
    bool percent = c == '%';
    if (c == '&' && i + 1 < n && text[i + 1] == '#') {
      std::size_t j = i + 2;
      const bool hex = j < n && (text[j] == 'x' || text[j] == 'X');
      if (hex) ++j;
      while (j < n && text[j] == '0') ++j;
      unsigned value = 0;
      int digits = 0;
      for (; j < n && digits < 8; ++j, ++digits) {
        const unsigned char d = static_cast<unsigned char>(text[j]);
        if (std::isdigit(d)) {
          value = value * (hex ? 16 : 10) + (d - '0');
        } else if (hex && std::isxdigit(d)) {
          value = value * 16 + (std::tolower(d) - 'a' + 10);
        } else {
          break;
        }
      }
      percent = value == '%' && j < n && text[j] == ';';
    }
    if (percent)
      fail(file, "line " + std::to_string(line) + ": '%' is not accepted outside comments "
                 "(urdfdom would pass it to printf as a format)");
  }
}

// urdfdom's links own their children (shared_ptr), so a cycle of joints in a file would leak
// the model; this drops those references when the parsed model goes away.
struct ParsedUrdf {
  urdf::ModelInterfaceSharedPtr model;
  std::vector<std::string> warnings;  // what parse_text changed (detach_floating_world)
  ParsedUrdf() = default;
  ParsedUrdf(const ParsedUrdf&) = delete;
  ParsedUrdf& operator=(const ParsedUrdf&) = delete;
  ~ParsedUrdf() {
    if (!model) return;
    for (auto& [name, link] : model->links_) {
      if (!link) continue;
      link->child_links.clear();
      link->child_joints.clear();
    }
  }
  const urdf::ModelInterface& operator*() const { return *model; }
  const urdf::ModelInterface* operator->() const { return model.get(); }
};

// A root link 'world' (no inertia) whose one child joint is `floating`: the ROS way to say "a
// free-floating base" (Unitree ships such files). The world link and the floating joint are
// dropped and the child becomes the root, which footfall gives a free (6-DOF) mobilizer: what
// Pinocchio (JointModelFreeFlyer) and MuJoCo (a free joint) make of a floating joint. The
// joint's origin, an initial pose, is not used (footfall places the robot itself).
void detach_floating_world(ParsedUrdf& u) {
  urdf::ModelInterface& m = *u.model;
  const urdf::LinkSharedPtr root = m.root_link_;
  if (!root || root->name != "world" || root->inertial || root->child_joints.size() != 1) return;
  const urdf::JointSharedPtr joint = root->child_joints[0];
  if (!joint || joint->type != urdf::Joint::FLOATING) return;
  const auto child = m.links_.find(joint->child_link_name);
  if (child == m.links_.end() || !child->second) return;
  child->second->parent_joint.reset();
  child->second->setParent(urdf::LinkSharedPtr());
  root->child_links.clear();
  root->child_joints.clear();
  m.joints_.erase(joint->name);
  m.links_.erase(root->name);
  m.root_link_ = child->second;
  u.warnings.push_back("link 'world' and its floating joint '" + joint->name + "' dropped: '" +
                       child->second->name + "' is the free-floating root");
}

void parse_text(const std::string& text, const std::string& source, ParsedUrdf& out) {
  if (text.size() > kMaxUrdfBytes)
    fail(source, "URDF text of " + std::to_string(text.size()) + " bytes, more than the limit of " +
                     std::to_string(kMaxUrdfBytes));
  check_no_percent(source, text);
  CollectingHandler handler;
  urdf::ModelInterfaceSharedPtr& model = out.model;
  std::string thrown;
  {
    std::lock_guard<std::mutex> lock(console_mutex());
    console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
    console_bridge::useOutputHandler(&handler);
    try {
      // Debian's TinyXML 2.6.2 (under urdfdom) steps over a multi-byte UTF-8 lead byte without
      // looking for the terminating NUL, so a name ending in one at the end of the text is read
      // past it (the URDF fuzzer found it: heap-buffer-overflow in TiXmlBase::ReadName). NUL
      // padding keeps that read inside the buffer, where it stops at the next NUL.
      std::string padded = text;
      padded.append(16, '\0');
      model = urdf::parseURDF(padded);
    } catch (const std::exception& e) {  // urdfdom lets some number-parsing errors through
      model.reset();
      thrown = e.what();
    }
    console_bridge::useOutputHandler(previous);
  }
  // urdfdom logs some errors and still returns a model (a <mass> without value, a number it
  // cannot read: the element is dropped or left zero); such a file is refused too.
  if (!model || handler.errors()) {
    model.reset();
    std::string why = handler.text();
    if (!thrown.empty()) why += (why.empty() ? "" : "; ") + thrown;
    fail(source, "malformed URDF: " + (why.empty() ? std::string("urdfdom rejected it") : why));
  }
  check_tree(source, *model);
  detach_floating_world(out);
}

std::string read_file(const std::string& path) {
  std::error_code ec;
  if (path.empty()) fail("(empty path)", "cannot open URDF file: no path given");
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) fail(path, "cannot open URDF file (not found)");
  if (!std::filesystem::is_regular_file(status))
    fail(path, std::string("cannot open URDF file: it is ") +
                   (std::filesystem::is_directory(status) ? "a directory"
                                                          : "a device, FIFO or socket, not a file"));
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxUrdfBytes)
    fail(path, "URDF file of " + std::to_string(size) + " bytes, more than the limit of " +
                   std::to_string(kMaxUrdfBytes));
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open URDF file (not readable)");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Leg naming families (prefix of the foot link, case-insensitive), per leg FR, FL, RR, RL:
// the first family in this order whose foot link exists names that leg.
struct LegFamily {
  const char* name;
  std::array<const char*, kNumLegs> prefix;
};
const std::array<LegFamily, 3> kLegFamilies = {{
    {"FR/FL/RR/RL (MIT, Unitree)", {"FR", "FL", "RR", "RL"}},
    {"RF/LF/RH/LH (ANYbotics, IIT)", {"RF", "LF", "RH", "LH"}},
    {"FR/FL/HR/HL (ODRI)", {"FR", "FL", "HR", "HL"}},
}};

// The link named <prefix>_foot or <prefix>_foot_link, else <prefix>_toe, toe_<prefix> or
// toe<prefix> (pybullet's A1, Aliengo, Laikago and Mini Cheetah), case-insensitive ("" if
// none).
std::string find_foot(const urdf::ModelInterface& urdf, const std::string& prefix) {
  for (const bool toe : {false, true}) {
    for (const auto& [name, link] : urdf.links_) {
      const std::string u = upper(name);
      if (!toe && (u == prefix + "_FOOT" || u == prefix + "_FOOT_LINK")) return name;
      if (toe && (u == prefix + "_TOE" || u == "TOE_" + prefix || u == "TOE" + prefix))
        return name;
    }
  }
  return "";
}

// The origin of the first movable joint between the root and `link`, in the root link's frame
// at the zero configuration (NaN if the chain has none): the side of the trunk a leg hangs from.
Eigen::Vector3d first_joint_in_root(const urdf::ModelInterface& urdf, const std::string& link) {
  std::vector<const urdf::Joint*> up;  // from the link up to the root
  for (auto l = urdf.getLink(link); l && l->parent_joint; l = l->getParent())
    up.push_back(l->parent_joint.get());
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (auto it = up.rbegin(); it != up.rend(); ++it) {
    X = X * to_iso((*it)->parent_to_joint_origin_transform);
    if ((*it)->type != urdf::Joint::FIXED) return X.translation();
  }
  return Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
}

// Feet numbered instead of named (Ghost Robotics' Spirit 40 and Vision 60: toe0 .. toe3): when
// exactly four links are named toe<N> or foot<N> (case-insensitive, one digit), each goes to the
// leg on whose side of the trunk its chain's first joint sits (x forward, y left, REP 103), if
// that gives every leg one foot; else none (the caller reports the named search).
std::optional<std::array<std::string, kNumLegs>> numbered_feet(const urdf::ModelInterface& urdf) {
  std::vector<std::string> feet;
  for (const auto& [name, link] : urdf.links_) {
    const std::string u = upper(name);
    for (const std::string_view stem : {"TOE", "FOOT"})
      if (u.size() == stem.size() + 1 && u.compare(0, stem.size(), stem) == 0 &&
          std::isdigit(static_cast<unsigned char>(u.back())))
        feet.push_back(name);
  }
  if (feet.size() != kNumLegs) return std::nullopt;
  std::array<std::string, kNumLegs> out;
  for (const std::string& f : feet) {
    const Eigen::Vector3d p = first_joint_in_root(urdf, f);
    if (!(p.x() != 0.0 && p.y() != 0.0)) return std::nullopt;  // NaN or on an axis
    const int leg = (p.x() > 0 ? 0 : 2) + (p.y() > 0 ? 1 : 0);  // FR, FL, RR, RL
    if (!out[leg].empty()) return std::nullopt;
    out[leg] = f;
  }
  return out;
}

// Finds each leg's foot link and its three revolute joints (root to foot); `naming` gets the
// naming family used per leg ("explicit" for a leg-map override).
std::array<std::pair<std::string, std::array<std::string, kJointsPerLeg>>, kNumLegs> map_legs(
    const std::string& file, const urdf::ModelInterface& urdf, const LegMapConfig& cfg,
    std::array<std::string, kNumLegs>& naming) {
  std::array<std::pair<std::string, std::array<std::string, kJointsPerLeg>>, kNumLegs> out;
  const auto numbered = numbered_feet(urdf);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const std::string leg_name(kLegNames[leg]);
    std::string foot = cfg.foot_links[leg];
    naming[leg] = "explicit";
    if (foot.empty()) {
      std::string looked;
      for (const LegFamily& fam : kLegFamilies) {
        const std::string prefix = fam.prefix[leg];
        if (looked.find(prefix + "_foot") == std::string::npos)
          looked += (looked.empty() ? "" : ", ") + prefix + "_foot";
        foot = find_foot(urdf, prefix);
        if (!foot.empty()) {
          naming[leg] = fam.name;
          break;
        }
      }
      if (foot.empty() && numbered) {
        foot = (*numbered)[leg];
        naming[leg] = "numbered (toe<N>, foot<N>) by position";
      }
      if (foot.empty())
        fail(file, cat({"leg ", leg_name, ": no foot link (looked for ", looked,
                        ", case-insensitive, also *_foot_link, *_toe, toe_*, toe*, and four ",
                        "numbered toe<N> or foot<N>; set the leg map's foot link, ",
                        "e.g. --legs)"}));
    }
    auto link = urdf.getLink(foot);
    if (!link) fail(file, cat({"leg ", leg_name, ": foot link '", foot, "' not found"}));
    // Walk up to the root collecting movable joints.
    std::vector<std::string> chain;
    for (auto l = link; l && l->parent_joint; l = l->getParent()) {
      if (l->parent_joint->type != urdf::Joint::FIXED) chain.push_back(l->parent_joint->name);
    }
    std::reverse(chain.begin(), chain.end());
    std::array<std::string, kJointsPerLeg> joints = cfg.joints[leg];
    if (joints[0].empty()) {
      if (chain.size() != kJointsPerLeg) {
        const std::string_view why =
            " movable joints between it and the root, expected 3 (abad, hip, knee); legs of 2 or "
            "of 4 and more joints are not supported";
        fail(file, cat({"leg ", leg_name, ": foot '", foot, "' has ", std::to_string(chain.size()),
                        why}));
      }
      std::copy(chain.begin(), chain.end(), joints.begin());
    }
    for (int r = 0; r < kJointsPerLeg; ++r) {
      if (!urdf.getJoint(joints[r]))
        fail(file, cat({"leg ", leg_name, ": joint '", joints[r], "' not found"}));
    }
    out[leg] = {foot, joints};
  }
  return out;
}

// The revolute joints outside the legs (bodies after the 12 leg bodies, in body order); a
// ModelError when one hangs off a leg link (a joint inside a leg beyond abad, hip, knee).
std::vector<ExtraJointDesc> extra_joints_of(
    const std::string& file, const RobotDescription& robot,
    const std::array<std::array<std::string, kJointsPerLeg>, kNumLegs>& leg_joints) {
  std::vector<int> leg_of(robot.bodies.size(), -1);
  for (std::size_t i = 0; i < robot.bodies.size(); ++i)
    for (int leg = 0; leg < kNumLegs; ++leg)
      for (const std::string& jn : leg_joints[leg])
        if (robot.bodies[i].joint == jn) leg_of[i] = leg;
  std::vector<ExtraJointDesc> out;
  int joint = 0;
  for (std::size_t i = 0; i < robot.bodies.size(); ++i) {
    const BodyDesc& b = robot.bodies[i];
    if (b.type != JointType::kRevolute) continue;
    if (leg_of[i] < 0) {
      for (int a = b.parent; a > 0; a = robot.bodies[static_cast<std::size_t>(a)].parent) {
        const int leg = leg_of[static_cast<std::size_t>(a)];
        if (leg < 0) continue;
        const std::string_view why =
            "'): a leg has exactly 3 revolute joints (abad, hip, knee); other joints are accepted "
            "only off the trunk (e.g. an arm)";
        fail(file, cat({"joint '", b.joint, "' hangs off leg ", std::string(kLegNames[leg]),
                        " (link '", robot.bodies[static_cast<std::size_t>(a)].name, why}));
      }
      out.push_back({b.joint, static_cast<int>(i), joint});
    }
    ++joint;
  }
  return out;
}

}  // namespace

RobotDescription parse_urdf(const std::string& text, const std::string& path) {
  ParsedUrdf urdf;
  parse_text(text, path, urdf);
  Builder builder(path, *urdf, nullptr);
  RobotDescription robot = builder.build(urdf.warnings);
  read_transmissions(path, text, builder.merged_into_, builder.link_in_body_, robot);
  return robot;
}

int stated_encoder_counts(const RobotDescription& robot) {
  for (const BodyDesc& b : robot.bodies)
    if (b.transmission && b.transmission->encoder_counts > 0) return b.transmission->encoder_counts;
  return 0;
}

std::optional<std::string> leg_joint_outside_limits(
    const RobotDescription& robot, const Eigen::Matrix<double, kNumJoints, 1>& leg_joints,
    double joint_limit_scale) {
  if (!robot.legs) throw ModelError(robot.source + ": leg joints need a quadruped description");
  if (!(joint_limit_scale > 0.0)) return std::nullopt;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    for (int k = 0; k < kJointsPerLeg; ++k) {
      const int j = kJointsPerLeg * leg + k;
      const BodyDesc& b = robot.bodies[static_cast<std::size_t>((*robot.legs)[leg].body[k])];
      const double q = leg_joints[j];
      if (!(b.lower < b.upper) || (q >= b.lower && q <= b.upper)) continue;
      std::string s = "leg joint ";
      s += std::to_string(j);
      s += " (";
      s += b.joint;
      s += ") = ";
      s += num(q);
      s += " rad is outside its limits [";
      s += num(b.lower);
      s += ", ";
      s += num(b.upper);
      s += "] rad: the limit's spring (robot.joint_limit_scale > 0) would throw the robot; "
           "start inside the URDF's limits";
      return s;
    }
  }
  return std::nullopt;
}

namespace {

const char* const kLegJointRoles[kJointsPerLeg] = {"first (ab/ad)", "second (hip)", "third (knee)"};

// Each leg its own foot and joints: a map that gives two legs the same foot (or joint) would
// otherwise be reported as a broken chain.
void check_legs_distinct(
    const std::string& path,
    const std::array<std::pair<std::string, std::array<std::string, kJointsPerLeg>>, kNumLegs>& legs) {
  std::map<std::string, int> owner;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const auto claim = [&](const std::string& name, const char* kind) {
      const auto [it, fresh] = owner.emplace(std::string(kind) + name, leg);
      if (!fresh)
        fail(path, "legs " + std::string(kLegNames[it->second]) + " and " +
                       std::string(kLegNames[leg]) + " have the same " + kind + " '" + name +
                       "': each leg needs its own");
    };
    claim(legs[leg].first, "foot");
    for (const std::string& j : legs[leg].second) claim(j, "joint");
  }
}

// Which leg is which, from where its first joint sits on the trunk, in the trunk's frame
// (REP 103: x forward, y left): FR x > 0, y < 0; FL x > 0, y > 0; RR x < 0, y < 0; RL x < 0,
// y > 0. A leg map that swaps legs is refused rather than run with every per-leg result under
// the wrong name.
void check_leg_sides(const std::string& path, const RobotDescription& robot) {
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const BodyDesc& hip = robot.bodies[static_cast<std::size_t>((*robot.legs)[leg].body[0])];
    const Eigen::Vector3d p = hip.X_PJ.translation();
    const bool front = leg == 0 || leg == 1, right = leg == 0 || leg == 2;
    if ((front ? p.x() > 0 : p.x() < 0) && (right ? p.y() < 0 : p.y() > 0)) continue;
    fail(path, "leg " + std::string(kLegNames[leg]) + ": its first joint '" + hip.joint +
                   "' is at x = " + num(p.x()) + " m, y = " + num(p.y()) +
                   " m in the trunk frame, not " + (front ? "front" : "rear") + " (x " +
                   (front ? "> 0" : "< 0") + ") " + (right ? "right" : "left") + " (y " +
                   (right ? "< 0" : "> 0") +
                   "), with the trunk frame x forward, y left (REP 103); check the leg map "
                   "(--legs, robot.legs)");
  }
}

}  // namespace

RobotDescription load_urdf(const std::string& path) { return parse_urdf(read_file(path), path); }

RobotDescription load_quadruped(const std::string& path, const LegMapConfig& cfg) {
  return parse_quadruped(read_file(path), path, cfg);
}

RobotDescription parse_quadruped(const std::string& text, const std::string& path,
                                 const LegMapConfig& cfg) {
  if (!(cfg.default_foot_radius > 0 && cfg.default_foot_radius <= kMaxFootRadius))
    fail(path, "leg map: default foot radius must be in (0, " + num(kMaxFootRadius) + "] m, got " +
                   num(cfg.default_foot_radius));
  ParsedUrdf urdf;
  parse_text(text, path, urdf);
  const auto root = urdf->getRoot();
  if (!root || (root->name == "world" && !root->inertial))
    fail(path, "no floating root: the root link '" + (root ? root->name : std::string("?")) +
                   "' is the world (fixed base); a quadruped needs a free-floating trunk as "
                   "its root link");
  std::array<std::string, kNumLegs> naming;
  const auto legs = map_legs(path, *urdf, cfg, naming);
  std::map<std::string, int> rank;
  for (int leg = 0; leg < kNumLegs; ++leg)
    for (int r = 0; r < kJointsPerLeg; ++r) rank[legs[leg].second[r]] = leg * kJointsPerLeg + r;
  Builder builder(path, *urdf, &rank, cfg.balance_inertia);
  RobotDescription robot = builder.build(urdf.warnings);
  // First: a joint hanging off a leg would also shift the leg bodies' indices below.
  std::array<std::array<std::string, kJointsPerLeg>, kNumLegs> leg_joints;
  for (int leg = 0; leg < kNumLegs; ++leg) leg_joints[leg] = legs[leg].second;
  robot.extra_joints = extra_joints_of(path, robot, leg_joints);

  check_legs_distinct(path, legs);
  std::array<LegDesc, kNumLegs> legs_out;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    LegDesc& ld = legs_out[leg];
    for (int r = 0; r < kJointsPerLeg; ++r) {
      const std::string& jn = legs[leg].second[r];
      auto it = std::find_if(robot.bodies.begin(), robot.bodies.end(),
                             [&](const BodyDesc& b) { return b.joint == jn; });
      ld.body[r] = static_cast<int>(it - robot.bodies.begin());
      const int expected = 1 + leg * kJointsPerLeg + r;  // body 0 is the trunk
      const std::string what = "leg " + std::string(kLegNames[leg]) + ": joint '" + jn + "'";
      if (it == robot.bodies.end() || it->type != JointType::kRevolute)
        fail(path, what + " is not a revolute joint of the robot");
      if (ld.body[r] != expected)
        fail(path, what + " is not the " + kLegJointRoles[r] + " joint of a 3-joint chain from "
                       "the trunk (the joints go from the trunk to the foot, in that order)");
    }
    ld.foot_link = legs[leg].first;
    const auto merged = builder.merged_into_.find(ld.foot_link);
    if (merged == builder.merged_into_.end() || merged->second != ld.body[2])
      fail(path, "leg " + std::string(kLegNames[leg]) + ": foot link '" + ld.foot_link +
                     "' is not fixed to the knee link '" + robot.bodies[ld.body[2]].name + "'");
    const Eigen::Isometry3d& X_KL = builder.link_in_body_.at(ld.foot_link);
    ld.p_KF = X_KL.translation();
    ld.foot_radius = cfg.default_foot_radius;
    auto foot_link = urdf->getLink(ld.foot_link);
    bool sphere = false;
    for (const auto& col : foot_link->collision_array) {
      if (col && col->geometry && col->geometry->type == urdf::Geometry::SPHERE) {
        const double radius = static_cast<const urdf::Sphere&>(*col->geometry).radius;
        const std::string what = "leg " + std::string(kLegNames[leg]) + ": foot link '" +
                                 ld.foot_link + "': <collision>";
        if (!(radius > 0 && radius <= kMaxFootRadius))
          fail(path, what + " sphere radius must be in (0, " + num(kMaxFootRadius) + "] m, got " +
                         num(radius));
        check_pose(path, what + "<origin>", col->origin);
        ld.foot_radius = radius;
        ld.p_KF = X_KL * to_iso(col->origin).translation();  // sphere centre is the foot point
        sphere = true;
        break;
      }
    }
    // Collision shapes but no sphere (a mesh, say): the default sphere at the link's origin.
    if (!sphere && !foot_link->collision_array.empty())
      robot.warnings.push_back("leg " + std::string(kLegNames[leg]) + ": foot link '" +
                               ld.foot_link + "' has no <collision> sphere: the foot is a sphere "
                               "of radius " + num(cfg.default_foot_radius) +
                               " m (robot.default_foot_radius) at the link's origin");
  }
  robot.legs = legs_out;
  robot.leg_naming = naming;
  check_leg_sides(path, robot);
  // After the leg checks, whose messages are the more basic ones.
  read_transmissions(path, text, builder.merged_into_, builder.link_in_body_, robot);
  return robot;
}

std::string embedded_cheetah3_urdf() {
  return data_path("urdf/cheetah3.urdf", std::string(FOOTFALL_DATA_DIR) + "/urdf/cheetah3.urdf");
}

}  // namespace footfall::model

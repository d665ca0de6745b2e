// A robot read from URDF into plain data: bodies with mass properties, joints with frames and
// axes, and (for a quadruped) the leg map. No Simbody here; multibody.hpp builds from this.
//
// Body order (= Simbody mobilized-body order = the q/u layout) is fixed and independent of
// urdfdom's child ordering: root first, then a depth-first walk whose children are visited
// with leg joints first (leg FR, FL, RR, RL; within a leg abad, hip, knee), then any other
// movable joint by name. For the quadruped that gives
//   q = [qw qx qy qz, px py pz (trunk, World), 12 joint angles]              nq = 19
//   u = [w_WB (3, World), v_WB (3, World), 12 joint rates]                   nu = 18
// with the joints leg-major (FR abad, FR hip, FR knee, FL abad, ...).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "footfall/model/legs.hpp"

namespace footfall::model {

// Thrown for anything wrong with a robot file or its leg map; what() names the file and the
// link or joint.
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class JointType { kFloating, kWeld, kRevolute };

struct BodyDesc {
  std::string name;            // URDF link name (fixed-joint children merged into it)
  int parent = -1;             // index into RobotDescription::bodies; -1 for the root
  std::string joint;           // URDF joint connecting to the parent ("" for the root)
  JointType type = JointType::kRevolute;  // root: kFloating or kWeld (URDF root "world")
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();  // joint frame J in parent body P
  Eigen::Vector3d axis_J = Eigen::Vector3d::UnitZ();        // unit rotation axis, in J (= B)
  // Mass properties in the body frame B (B coincides with J, as in URDF).
  double mass = 0;                                           // [kg]
  Eigen::Vector3d p_BCom = Eigen::Vector3d::Zero();          // [m]
  Eigen::Matrix3d I_Bcom = Eigen::Matrix3d::Zero();          // about the COM, B axes [kg m^2]
  // Joint data from URDF <limit> and <dynamics> (revolute only).
  double lower = -1e10, upper = 1e10;  // [rad]
  double effort = 1e10;                // [N m]; URDF effort limit
  double velocity = 1e10;              // [rad/s]
  double damping = 0;                  // [N m s/rad]
  double friction = 0;                 // [N m] (dry)
};

// Which URDF names make up each leg. Empty strings are filled from defaults: the foot is the
// link named "<prefix>_foot" (prefixes FR, FL, RR|HR, RL|HL, case-insensitive, also
// "<prefix>_foot_link"); the three joints are the revolute joints on the path from the root
// to the foot, in order (abad, hip, knee).
struct LegMapConfig {
  std::array<std::string, kNumLegs> foot_links;                           // optional overrides
  std::array<std::array<std::string, kJointsPerLeg>, kNumLegs> joints;    // optional overrides
  double default_foot_radius = 0.02;  // [m] when the foot link has no <collision><sphere>
};

struct LegDesc {
  std::array<int, kJointsPerLeg> body;  // body index of each joint's child (abad, hip, knee)
  std::string foot_link;                // URDF foot link (merged into body[2])
  Eigen::Vector3d p_KF = Eigen::Vector3d::Zero();  // foot point F in the knee body K [m]
  double foot_radius = 0.02;                        // [m]
};

struct RobotDescription {
  std::string source;            // file the robot came from (for messages)
  std::string name;              // URDF robot name
  std::vector<BodyDesc> bodies;  // in q/u order, root first
  std::optional<std::array<LegDesc, kNumLegs>> legs;  // set by load_quadruped

  double total_mass() const;
  // Whole-robot COM in the root frame at q = 0 [m]; zero for a robot without mass.
  Eigen::Vector3d com_root() const;
  int num_revolute() const;
  bool floating() const { return !bodies.empty() && bodies[0].type == JointType::kFloating; }
};

// Limits on a robot file. Anything outside them is a ModelError naming the file, the link or
// joint, the value and the limit (they bound the loader's time, memory and recursion depth
// and keep every number it hands on finite and physical):
inline constexpr std::size_t kMaxUrdfBytes = 4u << 20;  // URDF text: 4 MiB (cheetah3: 17 KB)
inline constexpr int kMaxLinks = 1024;      // <link> elements (a tree has one joint fewer)
inline constexpr int kMaxTreeDepth = 128;   // joints (fixed or movable) from the root to a link
inline constexpr double kMaxMass = 1e6;     // [kg] per <mass>: finite, in (0, kMaxMass]
inline constexpr double kMaxInertia = 1e6;  // [kg m^2] |each <inertia> entry|, finite
inline constexpr double kMaxLength = 1e3;   // [m] |each <origin xyz> component|, finite
inline constexpr double kMaxFootRadius = 1;  // [m] foot sphere / default foot radius: (0, 1]
// Also: every number is finite (origins' rpy, axes, <limit>, <dynamics>); an axis has norm
// > 1e-9; a revolute joint's limit lower <= upper; damping and friction >= 0; every link is
// connected to the root (no second tree, no cycle of joints); no '%' outside comments (also
// not as &#37;): urdfdom 3.0.1 passes some file text to printf as the format.

// Reads any tree-shaped URDF. Root "world" without inertia welds its single child to Ground.
// Throws ModelError naming the file and the link/joint for: missing file, malformed XML,
// unsupported joint types, zero/negative mass, non-positive-definite inertia, massless
// terminal bodies, and anything outside the limits above.
RobotDescription load_urdf(const std::string& path);
// The same from URDF text in memory; `source` names it in messages (like a file name).
RobotDescription parse_urdf(const std::string& text, const std::string& source);

// load_urdf plus the quadruped checks: a floating root and four legs of three revolute joints
// ending in a foot. Throws ModelError ("no floating root", "leg RL: no foot link ...").
RobotDescription load_quadruped(const std::string& path, const LegMapConfig& legs = {});
// The same from URDF text in memory; `source` names it in messages.
RobotDescription parse_quadruped(const std::string& text, const std::string& source,
                                 const LegMapConfig& legs = {});

// A deliberate plant/estimator model mismatch, applied to a description.
struct ModelMismatch {
  double mass_scale = 1.0;     // every body's mass [-]
  double inertia_scale = 1.0;  // every rotational inertia about the COM [-]
  Eigen::Vector3d com_offset_B = Eigen::Vector3d::Zero();  // added to every body's COM [m]
  double added_damping = 0.0;   // added to every revolute joint [N m s/rad]
  double added_friction = 0.0;  // added to every revolute joint [N m]
  bool is_identity() const;
};
RobotDescription apply_mismatch(RobotDescription robot, const ModelMismatch& mismatch);

// The embedded Cheetah 3-like robot shipped in model/urdf/.
std::string embedded_cheetah3_urdf();

}  // namespace footfall::model

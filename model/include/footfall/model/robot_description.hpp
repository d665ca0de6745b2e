// A robot read from URDF into plain data: bodies with mass properties, joints with frames and
// axes, and (for a quadruped) the leg map. No Simbody here; model/src/sim_multibody.hpp builds from this.
//
// Body order (= Simbody mobilized-body order = the q/u layout) is fixed and independent of
// urdfdom's child ordering: root first, then a depth-first walk whose children are visited
// with leg joints first (leg FR, FL, RR, RL; within a leg abad, hip, knee), then any other
// movable joint by name. For the quadruped that gives
//   q = [qw qx qy qz, px py pz (trunk, World), 12 joint angles]              nq = 19
//   u = [w_WB (3, World), v_WB (3, World), 12 joint rates]                   nu = 18
// with the joints leg-major (FR abad, FR hip, FR knee, FL abad, ...). Revolute joints outside the
// legs (an arm on the trunk: RobotDescription::extra_joints) follow the 12 leg joints in q and u.
//
// Rotors and motors: a URDF extension (read by this loader; urdfdom ignores it)
// ---------------------------------------------------------------------------------------------
// Each joint's drive is a standard ROS <transmission> (transmission_interface/
// SimpleTransmission) whose <actuator> holds the standard <mechanicalReduction> (gear ratio N:
// motor angle = N x joint angle) and two footfall elements in the XML namespace
// xmlns:footfall="https://footfall.invalid/urdf" (declared on <robot>; the prefix is what is
// matched):
//
//   <transmission name="FR_hip_transmission">
//     <type>transmission_interface/SimpleTransmission</type>
//     <joint
//     name="FR_hip_joint"><hardwareInterface>EffortJointInterface</hardwareInterface></joint>
//     <actuator name="FR_hip_motor">
//       <mechanicalReduction>7.667</mechanicalReduction>
//       <footfall:rotor link="FR_abad">                 carrier link: the joint's parent link
//         <origin xyz="0 -0.045 0" rpy="0 0 0"/>       rotor frame R in the carrier at angle 0
//         <axis xyz="0 1 0"/>                           spin axis in R
//         <inertial>                                    as a URDF link's <inertial>, in R
//           <origin xyz="..." rpy="..."/> <mass value="..."/> <inertia ixx=... izz=.../>
//         </inertial>
//       </footfall:rotor>
//       <footfall:motor torque_constant="0.266" resistance="0.45" max_torque="27.2"
//                       max_voltage="65"/>             [N m/A], [ohm], [N m] motor side, [V]
//       <footfall:encoder counts_per_motor_rev="20000"/>  the motor encoder's resolution
//     </actuator>
//   </transmission>
//
// <footfall:encoder counts_per_motor_rev="N"/> (optional, an integer in [1, 2^30]): the
// counts per motor revolution of the joint's encoder, which the sensors use instead of their
// default (SensorParams::encoder_counts_per_motor_rev, an assumed 4096). The sensors have one
// resolution for every joint, so every transmission that states one must state the same N (a
// ModelError names both joints otherwise); joints without the element use it too. The joint
// count is 2 pi / (N x the sensors' gear ratio of that joint): SensorParams::gear_ratio for the
// leg joints (Cheetah 3's unless the scenario key sensors.gear_ratio sets it), the
// transmission's <mechanicalReduction> for the extra joints (sensors.hpp, JointEncoders).
// A scenario's sensors.encoder_counts (footfall stand/trot --encoder-counts) overrides it.
//
// Why this form: <transmission>/<mechanicalReduction> is the standard place for a gear ratio
// (ros_control and other URDF readers understand it), and a rotor needs more than the
// single reflected-inertia number other extensions carry (e.g. a rotor_inertia scalar): its
// full mass properties and location, so the plant can model the spinning body (gyroscopic
// coupling, the carrier's share of the rotor mass). The rotor's angle relative to its carrier
// is N q (q the joint angle), turning about +axis; its carrier must be the joint's parent body
// (the link itself or a link fixed to it), as in MIT's Cheetah 3 model. Both footfall elements
// are optional; a joint without a transmission has no rotor and no motor, and a URDF without
// any behaves exactly as before the extension existed.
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

// A motor rotor (URDF <footfall:rotor>): a rigid body carried by the joint's parent body P,
// spinning about axis_R relative to P at gear_ratio x the joint rate (angle N q).
struct RotorDesc {
  Eigen::Isometry3d X_PR = Eigen::Isometry3d::Identity();  // rotor frame R in P, at angle 0
  Eigen::Vector3d axis_R = Eigen::Vector3d::UnitZ();        // unit spin axis, in R
  double mass = 0;                                           // [kg]
  Eigen::Vector3d p_RCom = Eigen::Vector3d::Zero();          // [m], in R
  Eigen::Matrix3d I_Rcom = Eigen::Matrix3d::Zero();          // about the COM, R axes [kg m^2]
  // Moment of inertia about the spin axis line (through R's origin along axis_R) [kg m^2];
  // the reflected ("armature") inertia the joint feels is gear_ratio^2 times this.
  double spin_inertia() const;
};

// A DC motor behind the gear (URDF <footfall:motor>), MIT's simulator model (plant.hpp).
struct MotorDesc {
  double torque_constant = 0;  // K_t [N m/A]
  double resistance = 0;       // R [ohm]
  double max_torque = 0;       // motor-side torque limit [N m]
  double max_voltage = 0;      // supply voltage limit [V]
};

// A joint's <transmission>: gear ratio N (motor angle / joint angle) and optional rotor and
// motor.
struct TransmissionDesc {
  std::string name;         // URDF transmission name
  double gear_ratio = 1.0;  // N [-], > 0
  std::optional<RotorDesc> rotor;
  std::optional<MotorDesc> motor;
  int encoder_counts = 0;  // <footfall:encoder counts_per_motor_rev>; 0 = not stated
};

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
  // Drive (revolute only): from the URDF <transmission> extension (see the top of this file).
  std::optional<TransmissionDesc> transmission;
  // Reflected rotor inertia added to this joint's diagonal of M [kg m^2]: set only by
  // approximate_rotors(RotorModel::kArmature), 0 otherwise.
  double armature = 0;
  const RotorDesc* rotor() const {
    return transmission && transmission->rotor ? &*transmission->rotor : nullptr;
  }
};

// Which URDF names make up each leg. Empty strings are filled from defaults: the foot is the
// link named "<prefix>_foot" or "<prefix>_foot_link" (case-insensitive), the prefix from the
// first naming family that has it, per leg FR, FL, RR, RL:
//   MIT / Unitree         FR  FL  RR  RL   (joints *_hip/_thigh/_calf or *_abad/_hip/_knee)
//   ANYbotics / IIT       RF  LF  RH  LH   (joints *_HAA, *_HFE, *_KFE; feet *_FOOT / *_foot)
//   ODRI (Solo)           FR  FL  HR  HL   (joints *_HAA, *_HFE, *_KFE; feet *_FOOT)
// The three joints are the revolute joints on the path from the root to the foot, in order
// (abad = HAA, hip = HFE, knee = KFE); joint names are not matched.
struct LegMapConfig {
  std::array<std::string, kNumLegs> foot_links;                           // optional overrides
  std::array<std::array<std::string, kJointsPerLeg>, kNumLegs> joints;    // optional overrides
  double default_foot_radius = 0.02;  // [m] when the foot link has no <collision><sphere>
  // A moving body whose principal moments of inertia break the triangle inequality (Mini
  // Cheetah's published thighs): false refuses the file naming the link; true gives the body
  // the mean of its three principal moments about its COM (the same trace; a sphere-like
  // tensor), with a warning naming the link and both tensors' moments, as MuJoCo's compiler
  // option balanceinertia does. A tensor that is not positive definite is refused either way.
  bool balance_inertia = false;
  // Member-wise (written out: the Simbody side of model/ compiles this header as C++17).
  friend bool operator==(const LegMapConfig& a, const LegMapConfig& b) {
    return a.foot_links == b.foot_links && a.joints == b.joints &&
           a.default_foot_radius == b.default_foot_radius &&
           a.balance_inertia == b.balance_inertia;
  }
  friend bool operator!=(const LegMapConfig& a, const LegMapConfig& b) { return !(a == b); }
};

struct LegDesc {
  std::array<int, kJointsPerLeg> body;  // body index of each joint's child (abad, hip, knee)
  std::string foot_link;                // URDF foot link (merged into body[2])
  Eigen::Vector3d p_KF = Eigen::Vector3d::Zero();  // foot point F in the knee body K [m]
  double foot_radius = 0.02;                        // [m]
};

// A revolute joint outside the four legs (e.g. an arm on the trunk), accepted by
// load_quadruped: its body, and its place in the plant's joint vector (after the 12 leg joints).
struct ExtraJointDesc {
  std::string name;  // URDF joint name
  int body = -1;     // index into RobotDescription::bodies (the joint's child)
  int joint = -1;    // index among the revolute joints (12, 13, ...): the plant's joint order
};

struct RobotDescription {
  std::string source;            // file the robot came from (for messages)
  std::string name;              // URDF robot name
  std::vector<BodyDesc> bodies;  // in q/u order, root first
  std::optional<std::array<LegDesc, kNumLegs>> legs;  // set by load_quadruped
  // Set by load_quadruped: the revolute joints that belong to no leg, in body order (they
  // follow the leg joints in q and u). None of them lies inside a leg's subtree.
  std::vector<ExtraJointDesc> extra_joints;
  // Per leg FR, FL, RR, RL: the naming family that found its foot ("FR/FL/RR/RL (MIT,
  // Unitree)", "RF/LF/RH/LH (ANYbotics, IIT)", "FR/FL/HR/HL (ODRI)") or "explicit" (leg map).
  std::array<std::string, kNumLegs> leg_naming;
  // Loader warnings: inertias absorbed into a merged body or ignored on a massless frame,
  // each naming the link (the run's JSON and the CLI show them).
  std::vector<std::string> warnings;

  // Including the rotors' masses.
  double total_mass() const;
  // Whole-robot COM (rotors included) in the root frame at q = 0 [m]; zero without mass.
  Eigen::Vector3d com_root() const;
  int num_revolute() const;
  bool floating() const { return !bodies.empty() && bodies[0].type == JointType::kFloating; }
  int num_rotors() const;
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
inline constexpr double kMaxGearRatio = 1e4;  // [-] <mechanicalReduction>
// Also: every number is finite (origins' rpy, axes, <limit>, <dynamics>, the transmission
// extension's numbers); a gear ratio is in (0, kMaxGearRatio]; rotor mass and inertia obey the
// link rules; motor constants are > 0; at most one transmission per joint, naming a movable
// joint; a rotor's link is the joint's parent link (or fixed to it); an axis has norm
// > 1e-9; a revolute joint's limit lower <= upper; damping and friction >= 0; every link is
// connected to the root (no second tree, no cycle of joints); no '%' outside comments (also
// not as &#37;): urdfdom 3.0.1 passes some file text to printf as the format.

// Reads any tree-shaped URDF. Root "world" without inertia welds its single child to Ground.
// Fixed links are merged first, then the merged bodies are checked (the ROS conventions that
// Pinocchio's and MuJoCo's URDF readers accept):
//  - a link with mass 0 or no <inertial> is a frame (a nonzero inertia on it is ignored, with
//    a warning);
//  - a link with mass > 0 and an unphysical inertia (a dummy 1e-6 tensor, a sensor link
//    breaking the triangle inequality, a point mass with zero inertia) merged into a body
//    whose total inertia is physical is absorbed, with a warning naming the link
//    (RobotDescription::warnings);
//  - a moving body whose merged mass is 0 or whose merged inertia about its COM is not
//    positive definite or breaks the triangle inequality is an error naming the body's link
//    (and the links merged into it).
// Throws ModelError naming the file and the link/joint for: missing file, malformed XML,
// unsupported joint types, negative mass, such a moving body, and anything outside the limits
// above.
// The encoder resolution the robot's transmissions state (<footfall:encoder>, counts per motor
// revolution; the loader checked they agree), 0 when none states one.
int stated_encoder_counts(const RobotDescription& robot);

// A start the plant cannot take: with the joint-limit spring on (joint_limit_scale > 0), the
// first leg joint whose angle in `leg_joints` (leg-major FR, FL, RR, RL x abad, hip, knee) is
// outside its URDF <limit lower upper> (joints with lower < upper only), as "leg joint 5
// (RF_KFE) = 1.6 rad is outside its limits [-2.6, 0.1] rad: the limit's spring ... would throw
// the robot; start inside the URDF's limits" (the caller prefixes the key or parameter);
// nullopt: none is, or the spring is off. A start outside a limit meets the spring at full
// stiffness (ModelOptions joint_limit_*) and throws the robot. Quadruped descriptions only.
std::optional<std::string> leg_joint_outside_limits(
    const RobotDescription& robot, const Eigen::Matrix<double, kNumJoints, 1>& leg_joints,
    double joint_limit_scale);

RobotDescription load_urdf(const std::string& path);
// The same from URDF text in memory; `source` names it in messages (like a file name).
RobotDescription parse_urdf(const std::string& text, const std::string& source);

// load_urdf plus the quadruped checks: a floating root and four legs of three revolute joints
// ending in a foot. Other revolute joints are accepted when they hang off the trunk, not off a
// leg (an arm chain; RobotDescription::extra_joints); a leg with other than 3 revolute joints
// (a 2-DOF or 4-DOF leg) or a joint hanging off a leg link is refused. Throws ModelError ("no
// floating root", "leg RL: no foot link ...", "joint 'x' hangs off leg FR ...").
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
// Rotor masses and inertias are scaled like the bodies' (mass_scale, inertia_scale).
RobotDescription apply_mismatch(RobotDescription robot, const ModelMismatch& mismatch);

// How a model treats the rotors of a description.
enum class RotorModel {
  kExact,     // each rotor a body spinning at N qdot on its carrier (plant default)
  kArmature,  // rotor mass properties welded to the carrier (averaged over the rotor angle)
              // plus N^2 I_spin on the joint's diagonal of M (the estimator's default)
  kLumped,    // rotor mass properties (angle-averaged) welded to the carrier, no spin:
              // "rotors off"
};
// "exact", "armature", "lumped" (for messages and scenario files).
const char* rotor_model_name(RotorModel model);
// For kArmature / kLumped: every rotor's mass properties merged into its carrier body (averaged
// over the rotor angle: COM projected on the spin axis, inertia averaged over a turn; exact for
// a balanced axisymmetric rotor) and the rotor removed (gear ratio and motor stay); kArmature also sets each
// such joint's `armature` = N^2 spin_inertia(). kExact returns the description unchanged.
RobotDescription approximate_rotors(RobotDescription robot, RotorModel model);

// The extra joints' nominal pose: 0 clamped into each joint's URDF limits (extra_joints order).
std::vector<double> default_extra_joint_pose(const RobotDescription& robot);
// The robot with every extra joint locked at `q_extra` (extra_joints order): each extra body's
// mass properties (and the rotor of its joint, averaged over the rotor angle) merged into the
// nearest leg-free ancestor kept (the trunk for an arm on the trunk), at the pose
// X_AB = prod X_PJ Rot(a, q) along the chain. The result has the 12 leg joints only (bodies
// 0..12 unchanged but for the trunk's mass properties); extra_joints is empty. Used as the
// estimator's and the controller's model: an arm held rigid at its nominal pose.
// Throws std::invalid_argument when q_extra does not have one finite angle per extra joint.
RobotDescription lock_extra_joints(const RobotDescription& robot,
                                   const std::vector<double>& q_extra);

// The embedded Cheetah 3-like robot shipped in model/urdf/.
std::string embedded_cheetah3_urdf();

}  // namespace footfall::model

// Controller, stand and plant defaults derived from the robot (any quadruped URDF), so a
// robot other than Cheetah 3 stands and trots without hand-set constants.
//
// Math and conventions (trunk frame B = the root link frame; all at q = the nominal pose):
//  - Forward kinematics from the description alone: X_B,i = X_B,parent(i) X_PJ,i Rot(a_i, q_i)
//    (URDF: the child frame is the joint frame rotated about its axis).
//  - Leg length L = |p_hip->knee| + |p_knee->foot| (the knee joint origin in the hip body, the
//    foot point in the knee body).
//  - Nominal stance, per leg: abad = 0 (clamped into its limits); hip and knee such that the
//    foot point F is straight below the hip joint H, at a depth of stance_fraction x L:
//      x_F = x_H,  z_F = z_H - stance_fraction L        (2 equations, 2 unknowns; Newton
//    with a central-difference Jacobian from the start (-0.8 s, 1.6 s)). The knee's sign s is
//    the side of 0 with the larger range in the URDF's limits (the knee bends the way the
//    limits allow; s = +1 when both sides are equal). stance_fraction = 0.7 puts Cheetah 3's
//    foot 0.481 m below the hip at (0, -0.795, 1.59), next to its hand-set (0, -0.8, 1.6).
//    The solution must lie within the joint limits (else a ModelError naming the joint).
//  - body_height = -z_F averaged over the legs (trunk origin above the foot points);
//    fall_height = 0.5 (body_height + mean foot radius) (trunk origin above the ground: half the
//    standing height; Cheetah 3: 0.25 m).
//  - p_BH (foothold centre per leg) = (x_F, y_F + c_y, 0) at the nominal stance, c_y the
//    composite COM's lateral offset (below): the feet under the hips, moved sideways with the
//    COM. A trot stands on one diagonal pair, then the other. The weight's moment about the
//    support diagonal from an offset (c_x, c_y) has c_y's part with the same sign on both
//    diagonals (a steady lean that the stance forces fight at every step) and c_x's part
//    alternating (a rocking that averages out over the cycle), so only c_y is followed.
//    Measured (`footfall trot --urdf F --duration 4`, largest |roll| after settle): the
//    Unitree-style robot with its trunk COM moved 40 mm left (c_y = 16 mm) rolled 17.9 deg at
//    0.5 m/s and 14.7 deg in place with the feet under the hips, 8.6 / 5.6 deg now (the
//    symmetric robot 7.6 deg at 0.5 m/s); pybullet's Mini Cheetah (c_y = 13 mm) 18.2-18.5 ->
//    2.9-3.3 deg in place, seeds 1-3. Following c_x as well made the forward-COM robots roll
//    more (the arm robot 1.8 -> 3.6 deg, the ODRI-style 9.1 -> 13.5 deg at 0.5 m/s). On public
//    URDFs, whose COMs sit a few mm off the middle (3 s trots in place): Unitree A1 2.76 ->
//    0.99 deg, HyQ 2.24 -> 0.76 deg, none more than 0.12 deg higher. Symmetric robots (Cheetah
//    3, the test robots) are unchanged.
//  - Balance: mass = total mass m (rotors included); p_BCom and the principal inertia =
//    the whole robot's composite COM and inertia about it at the nominal stance (the
//    diagonal of the composite tensor in B; off-diagonal terms of a symmetric robot vanish).
//  - Scale laws anchored on Cheetah 3's hand-tuned values (kCheetah3 below), so Cheetah 3
//    derives its own constants:
//      stand kp  = 300 N m/rad x (m L) / (m L)_ref            (the same static sag in rad
//                                                              under the weight's torque)
//      stand kd  = 8 N m s/rad x sqrt(kp I_hip / (kp I_hip)_ref)   (the same damping ratio;
//                  I_hip = the leg's inertia about its hip axis incl. reflected rotor inertia)
//    Foot (operational-space) inertia, per leg at the nominal stance with the trunk held:
//      Lambda = (J M_leg^-1 J^T)^-1   (3 x 3) [kg]
//    M_leg the leg's 3 x 3 joint block of the mass matrix (armature approximation of the
//    rotors), J the foot point's Jacobian over the leg's joints (trunk frame = World, trunk
//    level). lambda_min, lambda_max = its smallest and largest eigenvalue, averaged over
//    the legs. A Cartesian foot PD f = -Kp e - Kd e_dot with Kp = kp I, Kd = kd I moves the
//    foot as Lambda e_ddot + kd e_dot + kp e = 0 (linearized, trunk held): its modes along
//    Lambda's eigenvectors have frequencies sqrt(kp / lambda_i) and damping rates kd / lambda_i. In joint space the
//    damping is M_leg^-1 J^T Kd J, whose eigenvalues are those kd / lambda_i: the fastest,
//    kd / lambda_min, is how fast a torque jump from a quantized, differenced encoder velocity
//    (tau = -J^T Kd J dqd at each sample) moves the lightest direction, and what makes CVODE
//    cut its step there. Hence
//      swing kp, hold kp         x lambda_max / lambda_max,ref  (the slowest foot mode keeps
//                                 Cheetah 3's bandwidth: tracking and touchdown timing)
//      swing kd, stance_damping, hold kd  x lambda_min / lambda_min,ref  (the fastest damping
//                                 rate kd / lambda_min stays Cheetah 3's)
//      swing ff_mass              x m_leg / m_leg,ref
//    Cheetah 3's legs carry their rotors (the knee's alone reflects 0.068 kg m^2 against a
//    0.027 kg m^2 link), so its Lambda is 0.55-2.39 kg; a rotorless 12 kg Unitree-style leg has
//    0.067-0.54 kg: lambda_min 0.12 x Cheetah 3's, while its leg mass is 0.40 x. Scaled by the
//    leg mass (before), its fastest damping rate was 3.3x Cheetah 3's (360 vs 110 1/s) and the
//    4 s trot took 11016 CVODE steps (1625 error-test failures) against Cheetah 3's 5771 (39).
//    Now 7736 steps (193), detection accuracy 97.24 -> 97.66 %. Measured alternatives (that
//    trot, `footfall run` with --set): kp x lambda_min / ref too (367 N/m) cost accuracy
//    (96.08 %); ff_mass x tr Lambda / tr Lambda_ref (0.36 kg, kd 7.33, kp 1200) 95.86 %.
//      balance fz_min, fz_max             x m / m_ref          (the same fraction of m g)
//      stance_fz_min, event.hold_press    x m / m_ref          (the same fraction of m g)
//      swing apex, touchdown depth        x L / L_ref          (the same fraction of the leg)
//      contact stiffness = m g / (4 delta), delta = Cheetah 3's static penetration
//                  (1.1 mm: 1e5 N/m under 45 kg): a light robot gets a proportionally
//                  softer ground, so its foot-ground frequency sqrt(k / m_foot) (the plant's
//                  stiffest mode) does not grow as the robot shrinks.
//    The integrator's tolerances are NOT scaled: scaling atol_q / atol_u by L / L_ref (tighter
//    for small robots) cost the 3 kg test robot 1.7x the CVODE steps (11484 vs 6740 in a 5 s
//    stand) for the same force error (0.15 % vs 0.08 %); Cheetah 3's atol_u = 1e-2 m/s is
//    what keeps BDF from cutting its step at every torque jump, whatever the robot's size.
//      contact estimator's force model mu_fc x m / m_ref, var_fc x (m / m_ref)^2 (Table I's
//                  40 N, 25 N^2 as the same fraction of the weight).
//      measured joint torque noise  x (m L) / (m L)_ref   (the same fraction of the weight's
//                  torque about the hip, as for a motor's current sensing scaled with its
//                  size: Cheetah 3's assumed 0.5 N m is 23 % of the ODRI-style 3 kg robot's
//                  stand torques and made its event-mode trot fall, 7-9 false contacts;
//                  at 0.1 N m or less it trots, 0 false, seeds 1-2; scaled: 0.016 N m).
//    m_leg = the mass below the abad joint of a leg (abad body included).
//  Every derived value is overridable in a scenario file (the key sets it after the
//  derivation) and shown in the run's JSON ("robot").
//
// Extra joints (RobotDescription::extra_joints: revolute joints outside the legs, e.g. an arm
// on the trunk). The derivation above sees the robot with them locked at their nominal pose
// q_nom (model::lock_extra_joints: the arm a rigid part of the trunk, at the default pose); the
// estimator's model includes them (simulation.hpp, estimator_description); the plant simulates
// them, held by a joint PD with gravity feed-forward (control/joint_hold.hpp). Per extra
// joint j, with the trunk level, the legs at their nominal stance and the chain at q_nom (trunk frame), S_j the
// bodies beyond j (its subtree), a_j, o_j its axis and origin, h the sample period:
//   I_j    = 1 / (M_x^-1)_jj, M_x the extra joints' block of the mass matrix (rotors exact):
//            the inertia joint j feels when the other extra joints move freely (smaller than
//            the locked-chain M_jj; with M_jj the pitch joints of a serial arm, differenced
//            and delayed by the 1 kHz sampling, oscillated in a limit cycle)
//   tau_ff = -a . ((c_S - o) x m_S g)       (the gravity load at q_nom, supplied by the joint)
//   G_j    = m_S |(c_S - o)_perp| |g_perp|   (the largest gravity moment over the joint's turn;
//            perp: the part normal to a_j; 0 for a vertical axis)
//   kp_j   = min(max(omega^2 I_j, G_j / delta), (0.25 / h)^2 I_j)
//            (omega = 2 pi x 5 Hz: a bandwidth well above the gait's 2-3 Hz; delta = 0.02 rad:
//            the sag if the whole load were not fed forward; the cap keeps omega_j h <= 0.25,
//            inside the sampled loop's stable range)
//   kd_j   = 2 zeta sqrt(kp_j I_j), zeta = 1 (critically damped)
// Scenario keys robot.extra_joints.{nominal, kp, kd} override q_nom, kp, kd (tau_ff is
// recomputed at the given nominal); the run's JSON shows the values used.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "footfall/control/joint_hold.hpp"
#include "footfall/control/locomotion.hpp"
#include "footfall/model/contact.hpp"
#include "footfall/model/plant.hpp"
#include "footfall/model/robot_description.hpp"
#include "footfall/model/terrain.hpp"

namespace footfall::scenarios {

// Cheetah 3's reference numbers for the scale laws: its hand-set gains, and its mass, leg
// length, leg mass and hip inertia as the derivation measures them on the embedded
// model/urdf/cheetah3.urdf (computed once, so Cheetah 3 derives exactly its own gains).
struct ScaleReference {
  double mass = 0;              // total mass [kg]
  double leg_length = 0;        // L [m]
  double leg_mass = 0;          // mass of the abad, hip and knee bodies [kg]
  double hip_inertia = 0;       // leg inertia about the hip axis at the nominal stance [kg m^2]
  double foot_inertia_min = 0;  // lambda_min [kg]
  double foot_inertia_max = 0;  // lambda_max [kg]
  double stand_kp = 300.0;      // [N m/rad]
  double stand_kd = 8.0;        // [N m s/rad]
  double contact_stiffness = 1.0e5;  // [N/m]
};
const ScaleReference& cheetah3_reference();

struct RobotDefaults {
  double stance_fraction = 0.7;                       // foot depth / leg length [-]
  control::JointVector nominal_joints = control::JointVector::Zero();  // leg-major [rad]
  std::array<int, 4> knee_sign{};                    // +1 / -1 per leg
  double leg_length = 0;                              // mean over the legs [m]
  double leg_mass = 0;                                // mean [kg]
  double hip_inertia = 0;                             // mean [kg m^2]
  double foot_inertia_min = 0, foot_inertia_max = 0;  // lambda_min, lambda_max, mean [kg]
  double body_height = 0;                             // [m]
  double fall_height = 0;                             // [m]
  double total_mass = 0;                              // [kg]
  Eigen::Vector3d p_BCom = Eigen::Vector3d::Zero();   // [m]
  Eigen::Vector3d inertia_B = Eigen::Vector3d::Zero();  // [kg m^2]
  std::array<Eigen::Vector3d, 4> p_BH{};              // [m]
  double stand_kp = 0, stand_kd = 0;                  // [N m/rad], [N m s/rad]
  double contact_stiffness = 0;                       // [N/m]
  double scale_mass = 1, scale_leg_mass = 1, scale_length = 1;  // vs Cheetah 3 [-]
  double scale_foot_min = 1, scale_foot_max = 1;  // lambda_min, lambda_max vs Cheetah 3 [-]
  // Encoder counts per motor revolution the URDF states (<footfall:encoder>,
  // robot_description.hpp); 0: none, the sensors keep their default.
  int encoder_counts = 0;
};

// Scenario overrides for the extra joints; each vector empty (derived), one value (every extra
// joint) or one per extra joint (RobotDescription::extra_joints order).
struct ExtraJointSettings {
  std::vector<double> nominal;  // [rad]; default 0 clamped into the URDF limits
  std::vector<double> kp;       // [N m/rad]
  std::vector<double> kd;       // [N m s/rad]
};
// The hold of the extra joints (the formula above) with `settings` applied; throws
// std::invalid_argument naming the key when a vector's size fits neither rule.
control::JointHoldParams extra_joint_hold(const model::RobotDescription& robot,
                                          const ExtraJointSettings& settings = {},
                                          double dt = 1e-3);
// The extra joints' nominal pose with `settings` applied (extra_joints order).
std::vector<double> extra_joint_nominal(const model::RobotDescription& robot,
                                        const ExtraJointSettings& settings);

// Lambda (the formula above) of every leg at leg joints `joints` (leg-major), the trunk level and
// held, rotors as armature, extra joints locked at their default pose [kg].
std::array<Eigen::Matrix3d, 4> foot_inertias(const model::RobotDescription& robot,
                                              const control::JointVector& joints);

// Throws model::ModelError when the nominal stance cannot be reached within the limits.
RobotDefaults derive_robot_defaults(const model::RobotDescription& robot,
                                    double stance_fraction = 0.7);

// The derived values written into a simulation's parameters (controller, command, contact,
// the estimator's force model, fall height, nominal joints). Keys a scenario file gives are read
// after this and override it.
struct SimulationConfig;
void apply_robot_defaults(const RobotDefaults& d, SimulationConfig& cfg);

// Where the encoder resolution of a run came from: "scenario" (sensors.encoder_counts given:
// a scenario file, --set, --encoder-counts), else "urdf" (the robot's <footfall:encoder>), else
// "default" (SensorParams' 4096, an assumption).
std::string encoder_counts_source(bool given, const model::RobotDescription& robot);

// q of a level trunk with the legs at `joints` (leg-major) and the extra joints at
// `extra_joints` (empty: 0), raised so that the lowest foot sphere is `clearance` above the
// terrain (RobotModel::standing_q over all joints).
Eigen::VectorXd standing_q(const model::RobotModel& model, const control::JointVector& joints,
                           const model::Terrain& terrain, double clearance,
                           const std::vector<double>& extra_joints = {});

// Joint-limit excursions over a run (past the URDF <limit>s, where the plant's limit spring acts).
struct JointLimitHits {
  int samples = 0;          // samples with any leg joint outside its limits
  std::string first_joint;  // the first joint outside ("" if none)
  double first_time = -1;   // its time [s]
  double max_excess = 0;    // largest distance outside a limit [rad]
};
// Adds the sample at time t with leg joints `joints` (leg-major) to `hits`.
void count_limit_hits(const model::RobotDescription& robot, const Eigen::VectorXd& joints,
                      double t, JointLimitHits& hits);

// The robot part of a run's JSON: name, mass, leg naming per leg and the joints used, the
// loader's warnings, the derived values ("derived"; "derivation_error" instead when the
// derivation fails) and the values the run used ("used", from cfg).
// With `hits`: also "joint_limits" {samples, first_joint, first_time_s, max_excess_rad}.
std::string robot_json(const model::RobotDescription& robot, const SimulationConfig& cfg,
                       const JointLimitHits* hits = nullptr);

}  // namespace footfall::scenarios

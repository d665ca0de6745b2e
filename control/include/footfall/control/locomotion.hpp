// LocomotionController: one tick = gait scheduler -> per-leg action -> swing impedance /
// hold / extend / QP balance -> 12 joint torques (clipped to the effort limits).
//
// Modes (ControllerParams::mode, a config switch so a scenario can run both ways):
//   kTimed       each leg obeys s_phi only (the paper's baseline, Section II): s_phi = 1 ->
//                balance set; s_phi = 0 -> swing trajectory.
//   kEventBased  each leg obeys the estimator's event FSM (Section VI, event_fsm.hpp):
//                  Swing           -> swing trajectory (LegAction::kSwing)
//                  Stance          -> balance set (kStance)
//                  EarlyContact    -> hold the foot where contact was detected (kHold); the FSM
//                                     moves it to Stance (balance) after t_delay
//                  ContactTimeout  -> hold (kHold)
//                  LateContact     -> keep stepping down from the planned foothold (kExtend)
//                  ContactLost     -> step down from where the foot is (kExtend); out of balance
//                The balance QP uses only the legs in Stance.
//
// Frames and layout: World W (z up), trunk B. Leg order FR, FL, RR, RL; joints per leg abad,
// hip, knee; torques and joint vectors leg-major (12). J_leg = d p_WF / d q_leg (World), as in
// estimator::DynamicsTerms. Swing/hold/extend legs: tau = J^T f_foot (+ the leg's gravity
// torques when given); stance legs: tau = -J^T f_grf (f_grf = ground reaction force on the
// robot, see balance.hpp).
//
// Trunk targets: the COM tracks the commanded velocity (body-yaw frame, acceleration-limited,
// zero while the gait stands) integrated from its
// first-tick position (re-anchored so it never leads the robot by more than
// balance.max_position_error), yaw integrates the yaw rate, roll = pitch = 0, and the trunk
// origin height is command.body_height above the ground estimate (mean of each leg's last
// stance foot height, foot point = sphere centre).
//
// Per-tick API: the scheduler is a pure function of time, so a master loop can call
// schedule(t) for the estimator's s_phi and subphase, run the estimator and FSM, then update().
// update() does not allocate; state is per instance; results are deterministic.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string_view>

#include "footfall/control/balance.hpp"
#include "footfall/control/gait.hpp"
#include "footfall/control/swing.hpp"
#include "footfall/estimator/dynamics_terms.hpp"
#include "footfall/estimator/event_fsm.hpp"

namespace footfall::control {

inline constexpr int kNumJoints = 3 * kNumLegs;
using JointVector = Eigen::Matrix<double, kNumJoints, 1>;

enum class ControlMode { kTimed, kEventBased };
std::string_view control_mode_name(ControlMode mode);

enum class LegAction : int { kStance = 0, kSwing = 1, kHold = 2, kExtend = 3 };
std::string_view leg_action_name(LegAction action);

struct SwingParams {
  double apex_height = 0.08;  // above the higher of lift-off and foothold [m], [0, 0.4]
  ImpedanceGains gains{Eigen::Vector3d(3000, 3000, 3000), Eigen::Vector3d(60, 60, 60)};
  // Feed-forward f_ff = ff_mass a_des: the foot's apparent mass, so the trajectory's
  // acceleration does not have to come from tracking error [kg], [0, 20].
  double ff_mass = 1.5;
  // The trajectory ends this far below the ground guess, so a foot that lags its target (joint
  // friction, tracking error) still reaches the ground by the scheduled touchdown [m], [0, 0.1].
  double touchdown_depth = 0.01;
  FootholdParams foothold;
  void validate() const;
};

struct EventParams {
  ImpedanceGains hold_gains;    // kHold: impedance to the held point
  double extend_speed = 1.0;    // kExtend: descent speed [m/s], > 0 (a 10 cm drop in 0.1 s)
  double max_extend = 0.2;      // kExtend: deepest target below the anchor [m], > 0
  void validate() const;
};

struct ControllerParams {
  ControlMode mode = ControlMode::kTimed;
  GaitParams gait;              // default: trot, 0.5 s, duty 0.5
  SwingParams swing;
  EventParams event;
  BalanceParams balance;
  // Hip ground-projection reference per leg in the trunk frame (foothold centre) [m].
  std::array<Eigen::Vector3d, kNumLegs> p_BH{
      Eigen::Vector3d(0.3, -0.173, 0), Eigen::Vector3d(0.3, 0.173, 0),
      Eigen::Vector3d(-0.3, -0.173, 0), Eigen::Vector3d(-0.3, 0.173, 0)};
  // The commanded velocity reaches the trunk targets through this acceleration limit; while
  // the gait stands (before gait.t0_s, or duty 1) the velocity command is held at zero.
  double max_accel = 1.0;      // [m/s^2], > 0
  double max_yaw_accel = 2.0;  // [rad/s^2], > 0
  // Per-joint |tau| limit (abad, hip, knee), the URDF effort limits [N m], > 0.
  Eigen::Vector3d effort_limit = Eigen::Vector3d(208.542, 208.542, 240.6);
  void validate() const;  // throws std::invalid_argument naming the parameter
};

struct Command {
  double v_forward = 0.0;     // body-yaw frame x [m/s]
  double v_lateral = 0.0;     // body-yaw frame y [m/s]
  double yaw_rate = 0.0;      // [rad/s]
  double body_height = 0.479; // trunk origin above the foot points [m]
};

struct ControllerInput {
  double t_s = 0.0;                      // time [s]
  TrunkState trunk;                      // estimated trunk state (World)
  JointVector q = JointVector::Zero();   // measured joint angles [rad]
  JointVector qd = JointVector::Zero();  // measured joint rates [rad/s]
  std::array<Eigen::Vector3d, kNumLegs> p_WF{};  // foot points, World [m]
  std::array<Eigen::Matrix3d, kNumLegs> J_leg{}; // d p_WF / d q_leg, World
  // Leg rows of DynamicsTerms::g (the legs' generalized gravity, left-hand side), added to
  // swing/hold/extend legs as gravity compensation. Zero = no compensation.
  JointVector tau_gravity = JointVector::Zero();
  std::array<estimator::LegMode, kNumLegs> leg_mode{
      estimator::LegMode::kStance, estimator::LegMode::kStance, estimator::LegMode::kStance,
      estimator::LegMode::kStance};      // event mode only (ignored when timed)
  Command command;
};

// Copies p_WF, J_leg and the leg rows of g from the estimator's dynamics terms.
void set_from_dynamics_terms(const estimator::DynamicsTerms& terms, ControllerInput& in);

struct ControllerOutput {
  JointVector tau = JointVector::Zero();  // joint torques [N m], clipped
  GaitState gait;                         // s_phi, subphase per leg (feed the estimator)
  std::array<LegAction, kNumLegs> action{};
  std::array<Eigen::Vector3d, kNumLegs> p_des_WF{};  // swing/hold/extend target [m]
  std::array<Eigen::Vector3d, kNumLegs> v_des_WF{};  // [m/s]
  std::array<Eigen::Vector3d, kNumLegs> foothold_W{};  // current planned foothold [m]
  // Stance: commanded GRF on the robot; other legs: commanded force on the foot [N].
  std::array<Eigen::Vector3d, kNumLegs> f_W{};
  QpStatus qp_status = QpStatus::kOptimal;
  bool qp_fallback = false;
  int num_balance_legs = 0;
  int clipped_joints = 0;                 // joints at the effort limit this tick
  bool input_valid = true;                // false: non-finite input, zero torques
};

class LocomotionController {
 public:
  explicit LocomotionController(const ControllerParams& params = {});  // validates
  GaitState schedule(double t_s) const { return scheduler_.evaluate(t_s); }
  const ControllerOutput& update(const ControllerInput& in);
  void reset();
  const ControllerParams& params() const { return params_; }
  const ControllerOutput& output() const { return out_; }
  const BalanceController& balance() const { return balance_; }

 private:
  struct LegState {
    LegAction action = LegAction::kStance;
    bool started = false;
    bool prev_s_phi = true;
    Eigen::Vector3d p0_W = Eigen::Vector3d::Zero();      // lift-off point
    Eigen::Vector3d anchor_W = Eigen::Vector3d::Zero();  // hold point / extend start
    double t_anchor_s = 0.0;
    Eigen::Vector3d foothold_W = Eigen::Vector3d::Zero();
    double ground_z = 0.0;  // last stance foot height
  };

  ControllerParams params_;
  GaitScheduler scheduler_;
  BalanceController balance_;
  std::array<LegState, kNumLegs> legs_{};
  bool started_ = false;
  double t_prev_s_ = 0.0;
  Eigen::Vector3d p_des_W_ = Eigen::Vector3d::Zero();  // COM target (x, y integrated)
  double yaw_des_ = 0.0;
  Eigen::Vector2d v_ref_ = Eigen::Vector2d::Zero();  // ramped (v_forward, v_lateral)
  double yaw_rate_ref_ = 0.0;
  ControllerOutput out_;
};

}  // namespace footfall::control

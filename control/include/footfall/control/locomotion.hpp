// LocomotionController: one tick = gait scheduler -> per-leg action -> swing impedance /
// hold / extend / QP balance -> 12 joint torques (clipped to the effort limits).
//
// Modes (ControllerParams::mode, a config switch so a scenario can run both ways):
//   kTimed       each leg obeys s_phi only (the paper's baseline, Section II): s_phi = 1 ->
//                balance set; s_phi = 0 -> swing trajectory.
//   kEventBased  each leg obeys the estimator's event FSM (Section VI, event_fsm.hpp):
//                  Swing           -> swing trajectory (LegAction::kSwing)
//                  Stance          -> balance set (kStance)
//                  EarlyContact    -> hold the foot where contact was detected (kHold), pressed
//                                     down with event.hold_press; the FSM moves it to Stance
//                                     (balance) after t_delay
//                  ContactTimeout  -> hold (kHold)
//                  Touchdown       -> hold (kHold), pressed like EarlyContact: scheduled
//                                     contact waiting t_delay (the paper's rule,
//                                     FsmParams::hold_every_contact)
//                  LateContact     -> keep stepping down from the planned foothold (kExtend)
//                  ContactLost     -> step down from where the foot is (kExtend); out of balance
//                The balance QP uses only the legs in Stance.
//              Collision reflex (our extension, EventParams::collision_reflex; the paper's FSM
//              has no notion of obstacles): an EarlyContact that begins while the swing
//              trajectory is still moving the foot up or forward (desired velocity less than
//              atan(collision_slope) below the horizontal on the tick before) and the foot is
//              at least collision_min_travel from its lift-off point (not the lift-off scuff
//              the detector sees just after a scheduled lift-off) is taken as a
//              collision with an obstacle (a riser), not as the ground arriving early. The foot
//              is not held there and never joins the balance set there: it backs off by
//              `retreat` along the swing direction and then either retries the step over the
//              obstacle (kClimbShape, apex obstacle_clearance above the contact point) when at
//              least retry_min_time of the swing is left, or puts the foot down behind it (the
//              lift-off height). Until the FSM reports the foot free (Swing) the leg ignores the
//              FSM's EarlyContact/Stance; afterwards the FSM's semantics apply again (a touchdown
//              is held and balanced after t_delay; a new collision re-plans higher). When
//              the scheduled swing ends the reflex ends (LateContact extends down from the
//              reflex's target). Every collision point is kept in a small obstacle memory
//              (kMaxObstacles, shared by the legs): any later swing whose path from lift-off to
//              foothold passes within obstacle_radius of a remembered point uses kClimbShape
//              with its apex at least the point's clearance height, and footholds are pushed
//              foothold_margin past a remembered point (never onto the riser). Contact that
//              begins while the foot is moving down (a touchdown) follows the paper: hold,
//              balance after t_delay. Timed mode has no contact information: no reflex, no
//              memory (the paper's baseline).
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
  // Landing depth d: the swing's fall aims d below the ground guess and is cut where it
  // crosses it, so the target reaches the ground exactly at the scheduled touchdown, moving
  // down (swing.hpp, SwingShape::land_depth; 0.37 m/s for d = 10 mm, apex 80 mm, 0.4 s swing)
  // [m], [0, 0.1].
  // Measured on paper_flat_trot (0.8 s trot in place; no unloading, no hold rule; accuracy
  // timed / event, mean touchdown detection delay, mean true touchdown - schedule, timed):
  //   uncut curve ending d below (before):  d = 10 mm  94.22 / 93.37 %  27.0 ms  -35.9 ms
  //                                          d =  3 mm  95.88 / 95.52 %  17.3 ms  -13.4 ms
  //                                          d =  0     97.04 / 96.68 %  10.2 ms   -5.7 ms
  //   landing cut (now):                     d =  0     97.04 / 96.68 %  10.2 ms   -5.7 ms
  //                                          d =  3 mm  97.70 / 97.41 %   4.8 ms   -0.5 ms
  //                                          d =  5 mm  97.77 / 97.53 %   5.0 ms   -1.0 ms
  //                                          d = 10 mm  97.94 / 97.60 %   3.5 ms   -0.7 ms
  //                                          d = 20 mm  98.05 / 97.87 %   2.7 ms   -0.9 ms
  // The uncut curve reaches the ground 0.88 of the way through the swing and then presses only
  // 20-50 N (detection waits for the schedule); the cut lands on the schedule with a
  // downward velocity, so the ground force rises at once. 10 mm: within 0.2 points of 20 mm at
  // three quarters of its touchdown speed (0.37 vs 0.49 m/s; 3 mm: 0.20 m/s).
  double touchdown_depth = 0.01;
  FootholdParams foothold;
  void validate() const;
};

struct EventParams {
  ImpedanceGains hold_gains;    // kHold: impedance to the held point
  // kHold on a detected contact (EarlyContact, Touchdown): the foot is also pressed down with
  // this force [N], >= 0 (ContactTimeout, nothing found: no press). The paper (Section VI)
  // only says the leg "will attempt to hold the current foot position"; an impedance to the
  // foot point alone drops the swing's push on the contact to zero at the switch, and the
  // foot, stopped by the surface after a 240-870 N impact, rebounded 2-6 mm and lost the
  // contact within 10-16 ms. 30 N = ControllerParams::stance_fz_min, so the load is continuous
  // when the leg joins the balance set after t_delay. Measured (`footfall suite`, event
  // touchdown bounces foot_bounce / step_up / step_down): 0 N 4 / 3 / 8, 30 N 2 / 3 / 7
  // (timed mode 1 / 2 / 2); holding with the swing's gains (3000 N/m, 60 N s/m) instead:
  // 4 / 3 / 7.
  double hold_press = 30.0;
  double extend_speed = 1.0;    // kExtend: descent speed [m/s], > 0 (a 10 cm drop in 0.1 s)
  double max_extend = 0.2;      // kExtend: deepest target below the anchor [m], > 0
  // Collision reflex and obstacle memory (see the header comment).
  bool collision_reflex = true;
  double collision_slope = 1.0;      // tan of the angle below horizontal [-], >= 0
  double collision_min_travel = 0.03;  // foot this far from lift-off (not a lift-off scuff) [m]
  double obstacle_clearance = 0.12;  // apex above a collision point [m], [0, 0.4]
  double retreat = 0.03;             // back-off from the collision point [m], [0, 0.2]
  double retry_min_time = 0.2;       // swing time left to retry the step [s], >= 0
  double obstacle_radius = 0.1;      // lateral reach of a remembered point [m], > 0
  double foothold_margin = 0.04;     // footholds at least this past a point [m], [0, 0.2]
  double max_apex = 0.3;             // climb apex at most this above lift-off [m], (0, 0.5]
  void validate() const;
};

struct ControllerParams {
  ControlMode mode = ControlMode::kTimed;
  GaitParams gait;              // default: trot, 0.5 s, duty 0.5
  SwingParams swing;
  EventParams event;
  BalanceParams balance;
  // Foothold centre per leg in the trunk frame [m]: Cheetah 3's hip ground projections; for
  // another robot the hip's moved sideways by its COM's lateral offset (robot_defaults.hpp).
  std::array<Eigen::Vector3d, kNumLegs> p_BH{
      Eigen::Vector3d(0.3, -0.173, 0), Eigen::Vector3d(0.3, 0.173, 0),
      Eigen::Vector3d(-0.3, -0.173, 0), Eigen::Vector3d(-0.3, 0.173, 0)};
  // The commanded velocity reaches the trunk targets through this acceleration limit; while
  // the gait stands (before gait.t0_s, or duty 1) the velocity command is held at zero.
  double max_accel = 1.0;      // [m/s^2], > 0
  double max_yaw_accel = 2.0;  // [rad/s^2], > 0
  // Stance unloading before a scheduled lift-off: over the last `unload_fraction` of each
  // scheduled stance (subphase u in [1 - r, 1)) a balance leg's normal-force upper bound ramps
  // linearly from the normal force the QP gave it on the tick before the ramp, f_0, to
  // balance.fz_min at the scheduled lift-off:
  //   fz_max_i(u) = f_0 + (fz_min - f_0) (u - (1 - r)) / r
  // so the foot carries (almost) nothing when the schedule lifts it and the ground reaction
  // (and the force estimate) falls during stance rather than after the lift-off. 0 disables.
  // [-], [0, 0.5]. Measured on paper_flat_trot (touchdown_depth 10 mm, no hold rule; accuracy
  // timed / event, mean lift-off detection delay timed, true lift-off - schedule timed):
  //   r = 0      97.94 / 97.60 %  10.8 ms  7.7 ms   (the leg carried ~210 N at the lift-off)
  //   r = 0.05   98.59 / 98.23 %   5.0 ms  4.6 ms
  //   r = 0.1    98.90 / 98.63 %  -2.1 ms  8.0 ms
  //   r = 0.15   98.93 / 98.60 %  -4.4 ms  8.8 ms
  //   r = 0.2    98.76 / 98.44 %  -6.9 ms  9.2 ms
  // 0.1 (40 ms of a 0.4 s stance): the best event-mode accuracy, within 0.03 points of the best
  // timed one; beyond it the detector reports the lift-off before it happens.
  double unload_fraction = 0.1;
  // Minimum normal force of a balance leg outside its unloading ramp [N], [0, fz_max): the
  // QP's lower bound is min(stance_fz_min, the leg's upper bound), so the ramp still takes the
  // leg down to balance.fz_min at the scheduled lift-off. Values below balance.fz_min change
  // nothing. With the QP's floor at fz_min = 5 N a stance foot the QP hardly needed (the rear
  // foot while the trunk pitches after a step down, 0-150 N) bounced off the ground while the
  // detector still reported contact. Measured (`footfall suite`, event mode, accuracy and
  // touchdown bounces): 5 N (before) step_down 96.05 % / 13, step_up 96.85 % / 7; 30 N
  // 97.26 % / 8, 97.66 % / 3; paper_flat_trot unchanged (99.28 %). Raising balance.fz_min to
  // 30 N instead (no ramp to the floor) gave step_down 97.11 % but lengthened the paper
  // scenario's lift-off delay 2.5 -> 4.3 ms (99.28 -> 99.02 %).
  double stance_fz_min = 30.0;
  // Foot damping of a stance leg [N s/m] per World axis, >= 0: the leg applies
  // f = -stance_damping v_WF on top of the balance force, tau = -J^T (f_bal + D v_WF), as
  // MIT's Cheetah locomotion code does (stance legs get the swing's Cartesian Kd with zero
  // Kp, the desired foot velocity zero in World). A planted foot hardly moves, so the ground
  // force is the QP's; a stance foot in the air (a late touchdown on lower ground, a bounce)
  // no longer accelerates freely under -J^T f_bal.
  Eigen::Vector3d stance_damping = Eigen::Vector3d(60, 60, 60);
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
  std::array<bool, kNumLegs> reflex{};    // event mode: collision reflex active
  std::array<bool, kNumLegs> climb{};     // this swing uses the climb shape
  int obstacles = 0;                      // points in the obstacle memory
  int collisions = 0;                     // collisions detected since reset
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

  static constexpr int kMaxObstacles = 8;

 private:
  enum class Reflex : int { kNone, kTouching, kFree };
  struct Obstacle {
    Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // foot point at the collision [m]
    double z_clear = 0.0;                           // apex needed to pass it [m]
    double z_land = 0.0;  // touchdown height guess past it: the collision height until a
                          // climbing foot has landed past it, then that landing height [m]
  };
  struct LegState {
    LegAction action = LegAction::kStance;
    bool started = false;
    bool prev_s_phi = true;
    Eigen::Vector3d p0_W = Eigen::Vector3d::Zero();      // lift-off point
    Eigen::Vector3d anchor_W = Eigen::Vector3d::Zero();  // hold point / extend start
    double t_anchor_s = 0.0;
    Eigen::Vector3d foothold_W = Eigen::Vector3d::Zero();
    double ground_z = 0.0;  // last stance foot height
    Eigen::Vector3d v_des_prev = Eigen::Vector3d::Zero();  // last tick's swing velocity
    bool climb = false;      // this swing: climb shape (latched)
    double climb_z = 0.0;    // its apex height (World) [m]
    double climb_land_z = 0.0;  // its touchdown height guess (World) [m]
    int climb_obstacle = -1;    // the obstacle it climbs
    bool unloading = false;  // in the unloading ramp of this stance
    double unload_f0 = 0.0;  // its starting normal force [N]
    Reflex reflex = Reflex::kNone;
    Eigen::Vector3d r0_W = Eigen::Vector3d::Zero(), r1_W = Eigen::Vector3d::Zero();
    double r_t0_s = 0.0, r_T_s = 0.1, r_apex = 0.0;
    bool r_climb = false;
  };
  void start_reflex(int leg, const ControllerInput& in, const LegPhase& ph);
  void remember_obstacle(const Eigen::Vector3d& p_W, double z_clear);
  // The remembered point near the path p0 -> pf with the highest clearance (-1: none).
  int obstacle_on(const Eigen::Vector3d& p0_W, const Eigen::Vector3d& pf_W) const;
  // pf pushed foothold_margin past any remembered point it would land on.
  Eigen::Vector3d push_foothold(const Eigen::Vector3d& from_W, Eigen::Vector3d pf_W) const;
  static bool is_collision(const Eigen::Vector3d& v_des, double slope);
  // Leg i's normal-force upper bound this tick (unloading ramp, see unload_fraction) [N].
  double unload_bound(int i, const LegPhase& ph, bool balancing);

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
  std::array<Obstacle, kMaxObstacles> obstacles_{};
  int num_obstacles_ = 0, next_obstacle_ = 0, collisions_ = 0;
  ControllerOutput out_;
};

}  // namespace footfall::control

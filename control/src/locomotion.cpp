#include "footfall/control/locomotion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace footfall::control {

using estimator::LegMode;

std::string_view control_mode_name(ControlMode mode) {
  return mode == ControlMode::kTimed ? "timed" : "event";
}

std::string_view leg_action_name(LegAction action) {
  switch (action) {
    case LegAction::kStance: return "stance";
    case LegAction::kSwing: return "swing";
    case LegAction::kHold: return "hold";
    case LegAction::kExtend: return "extend";
  }
  return "?";
}

namespace {
void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("controller: " + what);
}
void validate_gains(const ImpedanceGains& g, const std::string& name) {
  require(g.kp.allFinite() && (g.kp.array() >= 0).all(), name + ".kp must be >= 0");
  require(g.kd.allFinite() && (g.kd.array() >= 0).all(), name + ".kd must be >= 0");
}
double yaw_of(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }
}  // namespace

void SwingParams::validate() const {
  require(std::isfinite(apex_height) && apex_height >= 0 && apex_height <= 0.4,
          "swing.apex_height must be in [0, 0.4] m");
  validate_gains(gains, "swing.gains");
  require(std::isfinite(ff_mass) && ff_mass >= 0 && ff_mass <= 20,
          "swing.ff_mass must be in [0, 20] kg");
  require(std::isfinite(touchdown_depth) && touchdown_depth >= 0 && touchdown_depth <= 0.1,
          "swing.touchdown_depth must be in [0, 0.1] m");
  require(std::isfinite(foothold.k_v) && foothold.k_v >= 0, "swing.foothold.k_v must be >= 0");
  require(std::isfinite(foothold.max_reach) && foothold.max_reach > 0,
          "swing.foothold.max_reach must be > 0 m");
}

void EventParams::validate() const {
  validate_gains(hold_gains, "event.hold_gains");
  require(std::isfinite(hold_press) && hold_press >= 0, "event.hold_press must be >= 0 N");
  require(std::isfinite(extend_speed) && extend_speed > 0, "event.extend_speed must be > 0 m/s");
  require(std::isfinite(max_extend) && max_extend > 0, "event.max_extend must be > 0 m");
  require(std::isfinite(collision_slope) && collision_slope >= 0,
          "event.collision_slope must be >= 0");
  require(std::isfinite(collision_min_travel) && collision_min_travel >= 0,
          "event.collision_min_travel must be >= 0 m");
  require(std::isfinite(obstacle_clearance) && obstacle_clearance >= 0 &&
              obstacle_clearance <= 0.4,
          "event.obstacle_clearance must be in [0, 0.4] m");
  require(std::isfinite(retreat) && retreat >= 0 && retreat <= 0.2,
          "event.retreat must be in [0, 0.2] m");
  require(std::isfinite(retry_min_time) && retry_min_time >= 0,
          "event.retry_min_time must be >= 0 s");
  require(std::isfinite(obstacle_radius) && obstacle_radius > 0,
          "event.obstacle_radius must be > 0 m");
  require(std::isfinite(foothold_margin) && foothold_margin >= 0 && foothold_margin <= 0.2,
          "event.foothold_margin must be in [0, 0.2] m");
  require(std::isfinite(max_apex) && max_apex > 0 && max_apex <= 0.5,
          "event.max_apex must be in (0, 0.5] m");
}

void ControllerParams::validate() const {
  gait.validate();
  swing.validate();
  event.validate();
  balance.validate();
  for (int i = 0; i < kNumLegs; ++i)
    require(p_BH[i].allFinite(), "p_BH[" + std::to_string(i) + "] must be finite");
  require(std::isfinite(max_accel) && max_accel > 0, "max_accel must be > 0 m/s^2");
  require(std::isfinite(unload_fraction) && unload_fraction >= 0 && unload_fraction <= 0.5,
          "unload_fraction must be in [0, 0.5]");
  require(stance_damping.allFinite() && (stance_damping.array() >= 0).all(),
          "stance_damping must be finite and >= 0 N s/m");
  require(std::isfinite(stance_fz_min) && stance_fz_min >= 0 && stance_fz_min < balance.fz_max,
          "stance_fz_min must be in [0, balance.fz_max) N");
  require(std::isfinite(max_yaw_accel) && max_yaw_accel > 0, "max_yaw_accel must be > 0 rad/s^2");
  require(effort_limit.allFinite() && (effort_limit.array() > 0).all(),
          "effort_limit must be > 0 N m");
}

void set_from_dynamics_terms(const estimator::DynamicsTerms& terms, ControllerInput& in) {
  for (int i = 0; i < kNumLegs; ++i) {
    in.p_WF[i] = terms.p_WF[i];
    in.J_leg[i] = terms.J_leg[i];
    if (terms.g.size() >= estimator::leg_dof_start(kNumLegs - 1) + 3)
      in.tau_gravity.segment<3>(3 * i) = terms.g.segment<3>(estimator::leg_dof_start(i));
  }
}

LocomotionController::LocomotionController(const ControllerParams& params)
    : params_(params), scheduler_(params.gait), balance_(params.balance) {
  params_.validate();
  reset();
}

void LocomotionController::reset() {
  legs_ = {};
  started_ = false;
  t_prev_s_ = 0.0;
  p_des_W_.setZero();
  yaw_des_ = 0.0;
  v_ref_.setZero();
  yaw_rate_ref_ = 0.0;
  obstacles_ = {};
  num_obstacles_ = next_obstacle_ = collisions_ = 0;
  balance_.reset();
  out_ = ControllerOutput{};
}

bool LocomotionController::is_collision(const Eigen::Vector3d& v_des, double slope) {
  // The plan was moving the foot up, or forward more than down: it ran into something.
  return v_des.z() > -slope * v_des.head<2>().norm();
}

void LocomotionController::remember_obstacle(const Eigen::Vector3d& p_W, double z_clear) {
  for (int k = 0; k < num_obstacles_; ++k) {
    Obstacle& o = obstacles_[k];
    if ((o.p_W - p_W).head<2>().norm() < 0.05) {  // the same obstacle: keep the higher point
      if (z_clear > o.z_clear) {
        o.p_W = p_W;
        o.z_clear = z_clear;
      }
      return;
    }
  }
  obstacles_[next_obstacle_] = Obstacle{p_W, z_clear, p_W.z()};
  next_obstacle_ = (next_obstacle_ + 1) % kMaxObstacles;
  num_obstacles_ = std::min(num_obstacles_ + 1, kMaxObstacles);
}

int LocomotionController::obstacle_on(const Eigen::Vector3d& p0_W,
                                      const Eigen::Vector3d& pf_W) const {
  int best = -1;
  double z = -std::numeric_limits<double>::infinity();
  const Eigen::Vector2d d = (pf_W - p0_W).head<2>();
  const double len = d.norm();
  if (len < 1e-6) return best;
  const Eigen::Vector2d u = d / len;
  const auto& E = params_.event;
  for (int k = 0; k < num_obstacles_; ++k) {
    const Eigen::Vector2d r = (obstacles_[k].p_W - p0_W).head<2>();
    const double along = r.dot(u);
    const double lateral = std::abs(r.x() * u.y() - r.y() * u.x());
    if (lateral < E.obstacle_radius && along > -0.02 &&
        along < len + E.foothold_margin + 0.02 && obstacles_[k].z_clear > z) {
      z = obstacles_[k].z_clear;
      best = k;
    }
  }
  return best;
}

Eigen::Vector3d LocomotionController::push_foothold(const Eigen::Vector3d& from_W,
                                                    Eigen::Vector3d pf_W) const {
  const Eigen::Vector2d d = (pf_W - from_W).head<2>();
  const double len = d.norm();
  if (len < 1e-6) return pf_W;
  const Eigen::Vector2d u = d / len;
  const auto& E = params_.event;
  for (int k = 0; k < num_obstacles_; ++k) {
    const Eigen::Vector2d r = (pf_W - obstacles_[k].p_W).head<2>();
    const double along = r.dot(u);
    const double lateral = std::abs(r.x() * u.y() - r.y() * u.x());
    if (lateral < E.obstacle_radius && along > -0.01 && along < E.foothold_margin)
      pf_W.head<2>() += u * (E.foothold_margin - along);
  }
  return pf_W;
}

void LocomotionController::start_reflex(int i, const ControllerInput& in, const LegPhase& ph) {
  const auto& P = params_;
  LegState& L = legs_[i];
  const Eigen::Vector3d& p_c = in.p_WF[i];
  const double z_clear = p_c.z() + P.event.obstacle_clearance;
  remember_obstacle(p_c, z_clear);
  ++collisions_;
  // Swing direction (lift-off -> foothold; else the planned velocity).
  Eigen::Vector2d d = (L.foothold_W - L.p0_W).head<2>();
  if (d.norm() < 1e-3) d = L.v_des_prev.head<2>();
  const Eigen::Vector2d u = d.norm() > 1e-6 ? Eigen::Vector2d(d.normalized()) : Eigen::Vector2d::Zero();
  L.r0_W = p_c;
  L.r0_W.head<2>() -= u * P.event.retreat;
  L.r_t0_s = in.t_s;
  const double time_left = ph.s_phi ? 0.0 : (1.0 - ph.subphase) * ph.swing_duration_s;
  L.r_T_s = std::max(time_left, 0.05);
  L.r_climb = time_left >= P.event.retry_min_time;
  if (L.r_climb) {
    // Retry: over the obstacle to the foothold, pushed past the collision point.
    L.foothold_W = push_foothold(L.r0_W, L.foothold_W);
    L.r1_W = L.foothold_W - Eigen::Vector3d(0, 0, P.swing.touchdown_depth);
    const double apex_z = std::min(z_clear, L.p0_W.z() + P.event.max_apex);
    L.r_apex = std::max(0.0, apex_z - std::max(L.r0_W.z(), L.r1_W.z()));
  } else {
    // Abort: put the foot down behind the obstacle, at the lift-off height.
    L.foothold_W = Eigen::Vector3d(L.r0_W.x(), L.r0_W.y(), L.ground_z);
    L.r1_W = L.foothold_W - Eigen::Vector3d(0, 0, P.swing.touchdown_depth);
    L.r_apex = 0.0;
  }
  L.reflex = Reflex::kTouching;
}

double LocomotionController::unload_bound(int i, const LegPhase& ph, bool balancing) {
  const auto& P = params_;
  LegState& L = legs_[i];
  const double r = P.unload_fraction;
  const double u0 = 1.0 - r;
  if (!(r > 0) || !balancing || !ph.s_phi || ph.subphase < u0 || P.gait.duty >= 1.0) {
    L.unloading = false;
    return P.balance.fz_max;
  }
  if (!L.unloading) {
    // f_0: this leg's normal force on the last tick (0 if it was not balancing then).
    L.unload_f0 = balance_.result().f_W[i].z();
    L.unloading = true;
  }
  const double progress = std::clamp((ph.subphase - u0) / r, 0.0, 1.0);
  return L.unload_f0 + (P.balance.fz_min - L.unload_f0) * progress;
}

const ControllerOutput& LocomotionController::update(const ControllerInput& in) {
  const auto& P = params_;
  ControllerOutput& out = out_;
  out.gait = scheduler_.evaluate(in.t_s);
  out.tau.setZero();
  out.clipped_joints = 0;

  bool finite = std::isfinite(in.t_s) && in.trunk.quat_WB.coeffs().allFinite() &&
                in.trunk.p_WB.allFinite() && in.trunk.v_WB.allFinite() &&
                in.trunk.w_WB.allFinite() && in.qd.allFinite() && in.tau_gravity.allFinite() &&
                std::isfinite(in.command.v_forward) && std::isfinite(in.command.v_lateral) &&
                std::isfinite(in.command.yaw_rate) && std::isfinite(in.command.body_height);
  for (int i = 0; i < kNumLegs; ++i)
    finite = finite && in.p_WF[i].allFinite() && in.J_leg[i].allFinite();
  out.input_valid = finite && in.trunk.quat_WB.norm() > 1e-9;
  if (!out.input_valid) return out;  // zero torques: nothing sensible can be commanded

  const Eigen::Matrix3d R_WB = in.trunk.quat_WB.normalized().toRotationMatrix();
  const double yaw = yaw_of(R_WB);
  const Eigen::Matrix3d R_yaw = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d p_WCom = in.trunk.p_WB + R_WB * P.balance.p_BCom;
  const Command& cmd = in.command;
  const double dt = started_ ? std::clamp(in.t_s - t_prev_s_, 0.0, 0.1) : 0.0;
  // Ramp the velocity command (zero while the gait stands: a standing robot cannot walk).
  const bool standing = in.t_s < P.gait.t0_s || P.gait.duty >= 1.0;
  const Eigen::Vector2d v_goal = standing ? Eigen::Vector2d::Zero()
                                          : Eigen::Vector2d(cmd.v_forward, cmd.v_lateral);
  const double dv_max = P.max_accel * dt;
  v_ref_ += (v_goal - v_ref_).cwiseMax(-dv_max).cwiseMin(dv_max);
  const double dw_max = P.max_yaw_accel * dt;
  yaw_rate_ref_ += std::clamp((standing ? 0.0 : cmd.yaw_rate) - yaw_rate_ref_, -dw_max, dw_max);
  const Eigen::Vector3d v_cmd_W = R_yaw * Eigen::Vector3d(v_ref_.x(), v_ref_.y(), 0.0);

  if (!started_) {
    p_des_W_ = p_WCom;
    yaw_des_ = yaw;
    for (int i = 0; i < kNumLegs; ++i) {
      legs_[i].ground_z = in.p_WF[i].z();
      legs_[i].p0_W = in.p_WF[i];
      legs_[i].foothold_W = in.p_WF[i];
    }
  }

  // 1. What each leg does this tick.
  std::array<bool, kNumLegs> use{};
  for (int i = 0; i < kNumLegs; ++i) {
    const LegPhase& ph = out.gait.legs[i];
    LegAction a = LegAction::kStance;
    if (P.mode == ControlMode::kTimed) {
      a = ph.s_phi ? LegAction::kStance : LegAction::kSwing;
    } else {
      switch (in.leg_mode[i]) {
        case LegMode::kSwing: a = LegAction::kSwing; break;
        case LegMode::kStance: a = LegAction::kStance; break;
        case LegMode::kEarlyContact:
        case LegMode::kContactTimeout:
        case LegMode::kTouchdown: a = LegAction::kHold; break;
        case LegMode::kLateContact:
        case LegMode::kContactLost: a = LegAction::kExtend; break;
      }
    }
    LegState& L = legs_[i];
    const LegAction prev = L.started ? L.action : LegAction::kStance;
    const bool fell = L.started && L.prev_s_phi && !ph.s_phi;
    if (P.mode == ControlMode::kEventBased && P.event.collision_reflex) {
      const LegMode m = in.leg_mode[i];
      const bool touch = m == LegMode::kEarlyContact || m == LegMode::kContactTimeout;
      if (ph.s_phi || fell) L.reflex = Reflex::kNone;  // the scheduled swing is over
      const bool travelled = (in.p_WF[i] - L.p0_W).norm() >= P.event.collision_min_travel;
      if (L.reflex == Reflex::kNone) {
        if (m == LegMode::kEarlyContact && prev == LegAction::kSwing && !ph.s_phi && travelled &&
            is_collision(L.v_des_prev, P.event.collision_slope))
          start_reflex(i, in, ph);
      } else if (L.reflex == Reflex::kTouching) {
        if (m == LegMode::kSwing) L.reflex = Reflex::kFree;  // off the obstacle
      } else if (touch && prev == LegAction::kSwing &&
                 is_collision(L.v_des_prev, P.event.collision_slope)) {
        start_reflex(i, in, ph);  // bumped again: re-plan from here, higher
      }
      if (L.reflex == Reflex::kTouching ||
          (L.reflex == Reflex::kFree && m == LegMode::kSwing))
        a = LegAction::kSwing;  // the reflex trajectory, whatever the FSM says
    }
    if (a == LegAction::kSwing && (fell || (prev != LegAction::kSwing && prev != LegAction::kHold)))
      L.p0_W = in.p_WF[i];  // a new swing starts here (a fleeting early contact resumes it)
    if (a == LegAction::kHold && (!L.started || prev != LegAction::kHold)) {
      L.anchor_W = in.p_WF[i];
      L.t_anchor_s = in.t_s;
    }
    if (a == LegAction::kExtend && (!L.started || prev != LegAction::kExtend)) {
      // Late contact: continue from the planned foothold (or the foot, if already lower);
      // lost contact: from where the foot is now.
      L.anchor_W = in.p_WF[i];
      if (in.leg_mode[i] == LegMode::kLateContact) {
        L.anchor_W.head<2>() = L.foothold_W.head<2>();
        L.anchor_W.z() = std::min(L.foothold_W.z(), in.p_WF[i].z());
      }
      L.t_anchor_s = in.t_s;
    }
    if (a == LegAction::kStance) L.ground_z = in.p_WF[i].z();
    L.action = a;
    L.started = true;
    L.prev_s_phi = ph.s_phi;
    out.action[i] = a;
    use[i] = a == LegAction::kStance;
  }

  // 2. Trunk targets.
  double ground_z = 0;
  for (const auto& L : legs_) ground_z += L.ground_z;
  ground_z /= kNumLegs;
  p_des_W_.head<2>() += v_cmd_W.head<2>() * dt;
  const double lim = P.balance.max_position_error;
  p_des_W_.head<2>() = p_WCom.head<2>() +
                       (p_des_W_.head<2>() - p_WCom.head<2>()).cwiseMax(-lim).cwiseMin(lim);
  yaw_des_ += yaw_rate_ref_ * dt;
  BalanceTarget target;
  target.quat_WB_des = Eigen::Quaterniond(Eigen::AngleAxisd(yaw_des_, Eigen::Vector3d::UnitZ()));
  p_des_W_.z() = ground_z + cmd.body_height + (target.quat_WB_des * P.balance.p_BCom).z();
  target.p_WCom_des = p_des_W_;
  target.v_W_des = v_cmd_W;
  target.w_W_des = Eigen::Vector3d(0, 0, yaw_rate_ref_);

  // 3. Stance legs: QP balance, unloading the legs the schedule is about to lift.
  std::array<double, kNumLegs> fz_upper{};
  std::array<double, kNumLegs> fz_lower{};
  for (int i = 0; i < kNumLegs; ++i) {
    fz_upper[i] = unload_bound(i, out.gait.legs[i], use[i]);
    // A stance foot carries at least stance_fz_min, except that it unloads with the ramp.
    fz_lower[i] = std::min(P.stance_fz_min, fz_upper[i]);
  }
  const BalanceResult& bal = balance_.update(in.trunk, target, in.p_WF, use, fz_upper, fz_lower);
  out.qp_status = bal.status;
  out.qp_fallback = bal.fallback;
  out.num_balance_legs = bal.num_feet;

  // 4. Per-leg torques.
  for (int i = 0; i < kNumLegs; ++i) {
    LegState& L = legs_[i];
    const LegPhase& ph = out.gait.legs[i];
    const Eigen::Matrix3d& J = in.J_leg[i];
    const Eigen::Vector3d v_WF = in.trunk.v_WB + in.trunk.w_WB.cross(in.p_WF[i] - in.trunk.p_WB) +
                                 J * in.qd.segment<3>(3 * i);
    // Foothold for the current (or next) swing, from the hip's ground projection.
    const Eigen::Vector3d p_W_hip = in.trunk.p_WB + R_yaw * P.p_BH[i];
    const double t_left = ph.s_phi ? 0.0 : ph.time_left_s;
    if (L.reflex == Reflex::kNone &&
        (L.action == LegAction::kSwing || L.action == LegAction::kStance)) {
      L.foothold_W = raibert_foothold(p_W_hip, in.trunk.v_WB, v_cmd_W, t_left,
                                      ph.stance_duration_s, L.p0_W.z(), P.swing.foothold);
      if (num_obstacles_ > 0) {
        const Eigen::Vector3d& from = L.action == LegAction::kSwing ? L.p0_W : in.p_WF[i];
        L.foothold_W = push_foothold(from, L.foothold_W);
      }
    }
    if (L.climb && L.reflex == Reflex::kNone &&
        (L.action == LegAction::kHold || L.action == LegAction::kStance) &&
        L.climb_obstacle >= 0) {
      // A climbing foot touched down: past the obstacle, that is the height behind it.
      Obstacle& o = obstacles_[L.climb_obstacle];
      const Eigen::Vector2d u = (L.foothold_W - L.p0_W).head<2>().normalized();
      if ((in.p_WF[i] - o.p_W).head<2>().dot(u) > 0) o.z_land = in.p_WF[i].z();
    }
    if (L.action != LegAction::kSwing || ph.s_phi) {
      L.climb = false;
      L.climb_obstacle = -1;
    }
    if (L.action == LegAction::kSwing && L.reflex == Reflex::kNone && num_obstacles_ > 0) {
      // A remembered obstacle on this swing's path: climb over it (latched for the swing).
      const int k = obstacle_on(L.p0_W, L.foothold_W);
      if (k >= 0 && (!L.climb || obstacles_[k].z_clear > L.climb_z)) {
        L.climb_z = std::min(obstacles_[k].z_clear, L.p0_W.z() + P.event.max_apex);
        L.climb_land_z = obstacles_[k].z_land;
        L.climb_obstacle = k;
        L.climb = true;
      }
      if (L.climb) L.foothold_W.z() = std::max(L.foothold_W.z(), L.climb_land_z);
    }
    out.foothold_W[i] = L.foothold_W;
    out.reflex[i] = L.reflex != Reflex::kNone;
    out.climb[i] = L.climb;
    Eigen::Vector3d tau_i = Eigen::Vector3d::Zero();
    switch (L.action) {
      case LegAction::kStance: {
        out.f_W[i] = bal.f_W[i];
        out.p_des_WF[i] = in.p_WF[i];
        out.v_des_WF[i].setZero();
        tau_i = -J.transpose() * (bal.f_W[i] + P.stance_damping.cwiseProduct(v_WF));
        break;
      }
      case LegAction::kSwing: {
        SwingPoint sp;
        if (L.reflex != Reflex::kNone) {
          const double s = std::clamp((in.t_s - L.r_t0_s) / L.r_T_s, 0.0, 1.0);
          sp = L.r_climb ? swing_trajectory(L.r0_W, L.r1_W, L.r_apex, s, L.r_T_s, kClimbShape)
                         : swing_trajectory(L.r0_W, L.r1_W, 0.0, s, L.r_T_s,
                                            SwingShape{0.05, 0.05, 0.0, 0.3});
        } else {
          const double s = ph.s_phi ? 1.0 : ph.subphase;
          const double T_sw = std::max(ph.swing_duration_s, 1e-3);
          // Lands on the ground guess at the scheduled touchdown, moving down (landing cut
          // of touchdown_depth, swing.hpp).
          Eigen::Vector3d pf = L.foothold_W;
          if (L.climb) {
            // Aim at the height guess past the obstacle (LateContact extends below it).
            pf.z() = std::max(pf.z(), L.climb_land_z);
            const double apex = std::max(P.swing.apex_height,
                                         L.climb_z - std::max(L.p0_W.z(), pf.z()));
            SwingShape shape = kClimbShape;
            shape.land_depth = P.swing.touchdown_depth;
            sp = swing_trajectory(L.p0_W, pf, apex, s, T_sw, shape);
          } else {
            SwingShape shape;
            shape.land_depth = P.swing.touchdown_depth;
            sp = swing_trajectory(L.p0_W, pf, P.swing.apex_height, s, T_sw, shape);
          }
        }
        out.p_des_WF[i] = sp.p;
        out.v_des_WF[i] = sp.v;
        out.f_W[i] = impedance_force(P.swing.gains, sp.p, sp.v, in.p_WF[i], v_WF,
                                     P.swing.ff_mass * sp.a);
        tau_i = J.transpose() * out.f_W[i] + in.tau_gravity.segment<3>(3 * i);
        break;
      }
      case LegAction::kHold: {
        out.p_des_WF[i] = L.anchor_W;
        out.v_des_WF[i].setZero();
        // A detected contact (EarlyContact, Touchdown) is pressed down with the stance
        // minimum, the load the QP gives it once it balances; a foot that found nothing
        // (ContactTimeout) is only held.
        const bool touching = in.leg_mode[i] == LegMode::kEarlyContact ||
                              in.leg_mode[i] == LegMode::kTouchdown;
        const Eigen::Vector3d f_press(0, 0, touching ? -P.event.hold_press : 0.0);
        out.f_W[i] = impedance_force(P.event.hold_gains, L.anchor_W, Eigen::Vector3d::Zero(),
                                     in.p_WF[i], v_WF, f_press);
        tau_i = J.transpose() * out.f_W[i] + in.tau_gravity.segment<3>(3 * i);
        break;
      }
      case LegAction::kExtend: {
        const double depth = P.event.extend_speed * (in.t_s - L.t_anchor_s);
        const bool moving = depth < P.event.max_extend;
        out.p_des_WF[i] = L.anchor_W - Eigen::Vector3d::UnitZ() * std::min(depth, P.event.max_extend);
        out.v_des_WF[i] = moving ? Eigen::Vector3d(0, 0, -P.event.extend_speed)
                                 : Eigen::Vector3d::Zero();
        out.f_W[i] = impedance_force(P.swing.gains, out.p_des_WF[i], out.v_des_WF[i], in.p_WF[i],
                                     v_WF, Eigen::Vector3d::Zero());
        tau_i = J.transpose() * out.f_W[i] + in.tau_gravity.segment<3>(3 * i);
        break;
      }
    }
    L.v_des_prev = L.action == LegAction::kSwing ? out.v_des_WF[i] : Eigen::Vector3d::Zero();
    for (int j = 0; j < 3; ++j) {
      double t = std::isfinite(tau_i[j]) ? tau_i[j] : 0.0;
      const double lim_j = P.effort_limit[j];
      if (std::abs(t) >= lim_j) ++out.clipped_joints;
      out.tau[3 * i + j] = std::clamp(t, -lim_j, lim_j);
    }
  }
  out.obstacles = num_obstacles_;
  out.collisions = collisions_;
  started_ = true;
  t_prev_s_ = in.t_s;
  return out;
}

}  // namespace footfall::control

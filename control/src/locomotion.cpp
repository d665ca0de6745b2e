#include "footfall/control/locomotion.hpp"

#include <algorithm>
#include <cmath>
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
  require(std::isfinite(extend_speed) && extend_speed > 0, "event.extend_speed must be > 0 m/s");
  require(std::isfinite(max_extend) && max_extend > 0, "event.max_extend must be > 0 m");
}

void ControllerParams::validate() const {
  gait.validate();
  swing.validate();
  event.validate();
  balance.validate();
  for (int i = 0; i < kNumLegs; ++i)
    require(p_BH[i].allFinite(), "p_BH[" + std::to_string(i) + "] must be finite");
  require(std::isfinite(max_accel) && max_accel > 0, "max_accel must be > 0 m/s^2");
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
  balance_.reset();
  out_ = ControllerOutput{};
}

const ControllerOutput& LocomotionController::update(const ControllerInput& in) {
  const auto& P = params_;
  ControllerOutput& out = out_;
  out.gait = scheduler_.evaluate(in.t_s);
  out.tau.setZero();
  out.clipped_joints = 0;

  bool finite = std::isfinite(in.t_s) && in.trunk.R_WB.coeffs().allFinite() &&
                in.trunk.p_WB.allFinite() && in.trunk.v_WB.allFinite() &&
                in.trunk.w_WB.allFinite() && in.qd.allFinite() && in.tau_gravity.allFinite() &&
                std::isfinite(in.command.v_forward) && std::isfinite(in.command.v_lateral) &&
                std::isfinite(in.command.yaw_rate) && std::isfinite(in.command.body_height);
  for (int i = 0; i < kNumLegs; ++i)
    finite = finite && in.p_WF[i].allFinite() && in.J_leg[i].allFinite();
  out.input_valid = finite && in.trunk.R_WB.norm() > 1e-9;
  if (!out.input_valid) return out;  // zero torques: nothing sensible can be commanded

  const Eigen::Matrix3d R_WB = in.trunk.R_WB.normalized().toRotationMatrix();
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
        case LegMode::kContactTimeout: a = LegAction::kHold; break;
        case LegMode::kLateContact:
        case LegMode::kContactLost: a = LegAction::kExtend; break;
      }
    }
    LegState& L = legs_[i];
    const LegAction prev = L.started ? L.action : LegAction::kStance;
    const bool fell = L.started && L.prev_s_phi && !ph.s_phi;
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
  target.R_WB_des = Eigen::Quaterniond(Eigen::AngleAxisd(yaw_des_, Eigen::Vector3d::UnitZ()));
  p_des_W_.z() = ground_z + cmd.body_height + (target.R_WB_des * P.balance.p_BCom).z();
  target.p_WCom_des = p_des_W_;
  target.v_W_des = v_cmd_W;
  target.w_W_des = Eigen::Vector3d(0, 0, yaw_rate_ref_);

  // 3. Stance legs: QP balance.
  const BalanceResult& bal = balance_.update(in.trunk, target, in.p_WF, use);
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
    if (L.action == LegAction::kSwing || L.action == LegAction::kStance)
      L.foothold_W = raibert_foothold(p_W_hip, in.trunk.v_WB, v_cmd_W, t_left,
                                      ph.stance_duration_s, L.p0_W.z(), P.swing.foothold);
    out.foothold_W[i] = L.foothold_W;
    Eigen::Vector3d tau_i = Eigen::Vector3d::Zero();
    switch (L.action) {
      case LegAction::kStance: {
        out.f_W[i] = bal.f_W[i];
        out.p_des_WF[i] = in.p_WF[i];
        out.v_des_WF[i].setZero();
        tau_i = -J.transpose() * bal.f_W[i];
        break;
      }
      case LegAction::kSwing: {
        const double s = ph.s_phi ? 1.0 : ph.subphase;
        const double T_sw = std::max(ph.swing_duration_s, 1e-3);
        const Eigen::Vector3d pf = L.foothold_W - Eigen::Vector3d(0, 0, P.swing.touchdown_depth);
        const SwingPoint sp = swing_trajectory(L.p0_W, pf, P.swing.apex_height, s, T_sw);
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
        out.f_W[i] = impedance_force(P.event.hold_gains, L.anchor_W, Eigen::Vector3d::Zero(),
                                     in.p_WF[i], v_WF, Eigen::Vector3d::Zero());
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
    for (int j = 0; j < 3; ++j) {
      double t = std::isfinite(tau_i[j]) ? tau_i[j] : 0.0;
      const double lim_j = P.effort_limit[j];
      if (std::abs(t) >= lim_j) ++out.clipped_joints;
      out.tau[3 * i + j] = std::clamp(t, -lim_j, lim_j);
    }
  }
  started_ = true;
  t_prev_s_ = in.t_s;
  return out;
}

}  // namespace footfall::control

// LocomotionController on an analytic leg model: timed and event-based leg logic on scripted
// inputs, torque mapping, clipping, invalid input, determinism.
#include <gtest/gtest.h>

#include <cmath>

#include "footfall/control/locomotion.hpp"
#include "test_legs.hpp"

namespace footfall::control {
namespace {

using estimator::LegMode;
using testing::standing_input;

ControllerParams trot_params(ControlMode mode) {
  ControllerParams p;
  p.mode = mode;
  p.gait = GaitParams::make(GaitType::kTrot, 0.0);
  return p;
}

TEST(Locomotion, StandingBeforeGaitStartUsesAllLegs) {
  ControllerParams p = trot_params(ControlMode::kTimed);
  p.gait.t0_s = 1.0;
  LocomotionController c(p);
  const ControllerInput in = standing_input(0.0);
  const ControllerOutput& out = c.update(in);
  EXPECT_TRUE(out.input_valid);
  EXPECT_EQ(out.num_balance_legs, 4);
  double fz = 0;
  for (int i = 0; i < kNumLegs; ++i) {
    EXPECT_EQ(out.action[i], LegAction::kStance);
    fz += out.f_W[i].z();
    // Stance torque = -J^T f (f = GRF on the robot).
    const Eigen::Vector3d tau = -in.J_leg[i].transpose() * out.f_W[i];
    EXPECT_LT((out.tau.segment<3>(3 * i) - tau).norm(), 1e-12);
  }
  EXPECT_NEAR(fz, p.balance.mass * p.balance.gravity, 1.0);
}

// A stance leg adds the foot damping f = -D v_WF to the balance force (MIT's Cheetah code
// gives stance legs the swing's Cartesian Kd with zero Kp): checked against the closed form
// tau = -J^T (f_bal + D v_WF) with v_WF = v_WB + w_WB x (p_WF - p_WB) + J qd, and the damping's
// power on the moving foot is negative (it takes energy out of the leg).
TEST(Locomotion, StanceLegDampsTheFootVelocity) {
  ControllerParams p = trot_params(ControlMode::kTimed);
  p.gait.t0_s = 1.0;  // all four legs in stance
  p.stance_damping = Eigen::Vector3d(60, 40, 80);
  ControllerParams undamped = p;
  undamped.stance_damping.setZero();
  LocomotionController c(p), c0(undamped);
  ControllerInput in = standing_input(0.0);
  in.qd.segment<3>(3) = Eigen::Vector3d(0.5, -2.0, 3.0);  // FL's foot moving (in the air)
  in.trunk.v_WB = Eigen::Vector3d(0.1, 0, 0);
  in.trunk.w_WB = Eigen::Vector3d(0, 0, 0.2);
  const ControllerOutput out = c.update(in);
  const ControllerOutput out0 = c0.update(in);
  for (int i = 0; i < kNumLegs; ++i) {
    ASSERT_EQ(out.action[i], LegAction::kStance);
    const Eigen::Vector3d v_WF = in.trunk.v_WB +
                                 in.trunk.w_WB.cross(in.p_WF[i] - in.trunk.p_WB) +
                                 in.J_leg[i] * in.qd.segment<3>(3 * i);
    const Eigen::Vector3d tau =
        -in.J_leg[i].transpose() * (out.f_W[i] + p.stance_damping.cwiseProduct(v_WF));
    EXPECT_LT((out.tau.segment<3>(3 * i) - tau).norm(), 1e-9) << i;
    // Without damping: the balance force alone.
    const Eigen::Vector3d tau0 = -in.J_leg[i].transpose() * out0.f_W[i];
    EXPECT_LT((out0.tau.segment<3>(3 * i) - tau0).norm(), 1e-12) << i;
  }
  // The damping part's power on FL's joint motion (the trunk terms aside) is negative.
  const Eigen::Vector3d v_leg = in.J_leg[1] * in.qd.segment<3>(3);
  const Eigen::Vector3d f_damp = -p.stance_damping.cwiseProduct(
      in.trunk.v_WB + in.trunk.w_WB.cross(in.p_WF[1] - in.trunk.p_WB) + v_leg);
  EXPECT_LT(f_damp.dot(v_leg), 0.0);
}

TEST(Locomotion, TimedTrotObeysSchedule) {
  LocomotionController c(trot_params(ControlMode::kTimed));
  ControllerInput in = standing_input(0.0);
  c.update(in);
  in.t_s = 0.125;  // phi 0.25: FR, RL stance; FL, RR swing (subphase 0.5)
  // The estimator's modes must be ignored in timed mode.
  in.leg_mode = {LegMode::kLateContact, LegMode::kStance, LegMode::kEarlyContact, LegMode::kSwing};
  in.tau_gravity.setConstant(0.5);
  const ControllerOutput& out = c.update(in);
  EXPECT_EQ(out.action[0], LegAction::kStance);
  EXPECT_EQ(out.action[1], LegAction::kSwing);
  EXPECT_EQ(out.action[2], LegAction::kSwing);
  EXPECT_EQ(out.action[3], LegAction::kStance);
  EXPECT_EQ(out.num_balance_legs, 2);
  EXPECT_TRUE(out.gait.legs[0].s_phi);
  EXPECT_DOUBLE_EQ(out.gait.legs[1].subphase, 0.5);
  // Swing: tau = J^T f_foot + gravity compensation, f = impedance toward the trajectory; the
  // swing started at the foot's position on the first tick, so mid-swing the target is at
  // the apex above it.
  const Eigen::Vector3d tau1 = in.J_leg[1].transpose() * out.f_W[1] + Eigen::Vector3d::Constant(0.5);
  EXPECT_LT((out.tau.segment<3>(3) - tau1).norm(), 1e-12);
  EXPECT_NEAR(out.p_des_WF[1].z(),
              in.p_WF[1].z() + c.params().swing.apex_height, 1e-9);
  EXPECT_GT(out.f_W[1].z(), 0.0);  // lifting
}

TEST(Locomotion, EventModeFollowsTheFsm) {
  ControllerParams p = trot_params(ControlMode::kEventBased);
  LocomotionController c(p);
  ControllerInput in = standing_input(0.0);
  c.update(in);
  // FR stance, FL swing, RR early contact, RL late contact.
  in.t_s = 0.125;
  in.leg_mode = {LegMode::kStance, LegMode::kSwing, LegMode::kEarlyContact, LegMode::kLateContact};
  const Eigen::Vector3d held = in.p_WF[2];
  ControllerOutput out = c.update(in);
  EXPECT_EQ(out.action[0], LegAction::kStance);
  EXPECT_EQ(out.action[1], LegAction::kSwing);
  EXPECT_EQ(out.action[2], LegAction::kHold);
  EXPECT_EQ(out.action[3], LegAction::kExtend);
  EXPECT_EQ(out.num_balance_legs, 1);  // only the leg in Stance balances
  EXPECT_LT((out.p_des_WF[2] - held).norm(), 1e-15);
  const Eigen::Vector3d rl_anchor = out.p_des_WF[3];
  EXPECT_NEAR(out.v_des_WF[3].z(), -p.event.extend_speed, 1e-12);

  // 20 ms later: the held foot has been pushed 1 cm, the hold point stays; the late leg's
  // target has moved down by extend_speed x 20 ms.
  in.t_s = 0.145;
  in.p_WF[2] += Eigen::Vector3d(0.01, 0, 0);
  out = c.update(in);
  EXPECT_EQ(out.action[2], LegAction::kHold);
  EXPECT_LT((out.p_des_WF[2] - held).norm(), 1e-15);
  EXPECT_NEAR(out.f_W[2].x(), -p.event.hold_gains.kp.x() * 0.01, 1e-9);
  // A held detected contact is pressed down with hold_press (the standing input has no
  // velocity, so the damping adds nothing).
  EXPECT_NEAR(out.f_W[2].z(), -p.event.hold_press, 1e-9);
  EXPECT_NEAR(out.p_des_WF[3].z(), rl_anchor.z() - p.event.extend_speed * 0.02, 1e-12);
  EXPECT_NEAR(out.p_des_WF[3].x(), rl_anchor.x(), 1e-12);
  // The extension stops at max_extend.
  in.t_s = 1.0;
  out = c.update(in);
  EXPECT_NEAR(out.p_des_WF[3].z(), rl_anchor.z() - p.event.max_extend, 1e-12);
  EXPECT_TRUE(out.v_des_WF[3].isZero());

  // Early contact held long enough -> the FSM says Stance: the leg joins the balance set.
  // Late contact found -> Stance too. Contact lost -> extend from where the foot is.
  in.t_s = 1.001;
  in.leg_mode = {LegMode::kContactLost, LegMode::kSwing, LegMode::kStance, LegMode::kStance};
  const Eigen::Vector3d lost_at = in.p_WF[0];
  out = c.update(in);
  EXPECT_EQ(out.action[0], LegAction::kExtend);
  EXPECT_EQ(out.action[2], LegAction::kStance);
  EXPECT_EQ(out.action[3], LegAction::kStance);
  EXPECT_EQ(out.num_balance_legs, 2);
  EXPECT_LT((out.p_des_WF[0] - lost_at).norm(), 1e-12);
  // Timeout -> hold where the foot is.
  in.t_s = 1.002;
  in.leg_mode[0] = LegMode::kContactTimeout;
  out = c.update(in);
  EXPECT_EQ(out.action[0], LegAction::kHold);
  EXPECT_LT((out.p_des_WF[0] - in.p_WF[0]).norm(), 1e-15);
  // A foot that found nothing is held, not pressed.
  EXPECT_LT(out.f_W[0].norm(), 1e-9);
}

TEST(Locomotion, FleetingEarlyContactResumesTheSameSwing) {
  // Without the collision reflex: whether a contact just past the apex reads as a collision
  // depends on the direction of the (nearly zero) desired velocity there, which the landing
  // cut changed; the reflex has its own tests. This test is about the FSM semantics.
  ControllerParams params = trot_params(ControlMode::kEventBased);
  params.event.collision_reflex = false;
  LocomotionController c(params);
  ControllerInput in = standing_input(0.0);
  in.leg_mode = {LegMode::kStance, LegMode::kStance, LegMode::kStance, LegMode::kStance};
  c.update(in);
  in.t_s = 0.13;
  in.leg_mode[1] = LegMode::kSwing;
  const Eigen::Vector3d p0 = in.p_WF[1];
  c.update(in);
  in.t_s = 0.14;
  in.leg_mode[1] = LegMode::kEarlyContact;
  in.p_WF[1] += Eigen::Vector3d(0, 0, 0.03);
  c.update(in);
  in.t_s = 0.15;
  in.leg_mode[1] = LegMode::kSwing;
  const ControllerOutput& out = c.update(in);
  // Same swing (from p0): at this subphase the target is the trajectory from p0, not from the
  // point of the fleeting contact.
  // (The swing aims at the foothold with the landing cut of touchdown_depth, swing.hpp; it
  // aimed touchdown_depth below the foothold before the cut existed.)
  const GaitState g = c.schedule(0.15);
  SwingShape shape;
  shape.land_depth = c.params().swing.touchdown_depth;
  const SwingPoint sp =
      swing_trajectory(p0, out.foothold_W[1], c.params().swing.apex_height, g.legs[1].subphase,
                       g.legs[1].swing_duration_s, shape);
  EXPECT_LT((out.p_des_WF[1] - sp.p).norm(), 1e-12);
}

TEST(Locomotion, TorquesClippedToEffortLimits) {
  ControllerParams p = trot_params(ControlMode::kTimed);
  p.swing.gains.kp.setConstant(1e6);
  p.effort_limit = Eigen::Vector3d(10, 20, 30);
  LocomotionController c(p);
  ControllerInput in = standing_input(0.0);
  c.update(in);
  in.t_s = 0.125;
  in.p_WF[1] += Eigen::Vector3d(0.2, 0.2, -0.2);
  const ControllerOutput& out = c.update(in);
  EXPECT_GT(out.clipped_joints, 0);
  for (int i = 0; i < kNumLegs; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_LE(std::abs(out.tau[3 * i + j]), p.effort_limit[j]);
}

TEST(Locomotion, NonFiniteInputGivesZeroTorque) {
  LocomotionController c;
  ControllerInput in = standing_input(0.0);
  in.J_leg[2](1, 1) = std::numeric_limits<double>::infinity();
  const ControllerOutput& out = c.update(in);
  EXPECT_FALSE(out.input_valid);
  EXPECT_TRUE(out.tau.isZero());
}

TEST(Locomotion, Deterministic) {
  LocomotionController a(trot_params(ControlMode::kTimed)), b(trot_params(ControlMode::kTimed));
  ControllerInput in = standing_input(0.0);
  in.command.v_forward = 0.4;
  for (int k = 0; k < 600; ++k) {
    in.t_s = k * 1e-3;
    in.trunk.p_WB.x() = 0.3 * in.t_s;
    in.trunk.v_WB.x() = 0.3;
    const JointVector ta = a.update(in).tau;
    const JointVector tb = b.update(in).tau;
    ASSERT_EQ(ta, tb) << k;
    ASSERT_TRUE(ta.allFinite());
  }
  a.reset();
  in.t_s = 0.0;
  LocomotionController fresh(trot_params(ControlMode::kTimed));
  EXPECT_EQ(a.update(in).tau, fresh.update(in).tau);
}

TEST(Locomotion, ValidationNamesTheParameter) {
  auto msg = [](const ControllerParams& p) {
    try {
      LocomotionController c(p);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  ControllerParams p;
  p.swing.apex_height = -1;
  EXPECT_NE(msg(p).find("apex_height"), std::string::npos);
  p = {};
  p.event.extend_speed = 0;
  EXPECT_NE(msg(p).find("extend_speed"), std::string::npos);
  p = {};
  p.effort_limit.x() = 0;
  EXPECT_NE(msg(p).find("effort_limit"), std::string::npos);
  p = {};
  p.gait.duty = 2;
  EXPECT_NE(msg(p).find("duty"), std::string::npos);
  p = {};
  p.stance_damping.y() = -1;
  EXPECT_NE(msg(p).find("stance_damping"), std::string::npos);
  p = {};
  p.balance.alpha = 0;
  EXPECT_NE(msg(p).find("alpha"), std::string::npos);
}

}  // namespace
}  // namespace footfall::control

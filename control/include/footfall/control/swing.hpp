// Swing leg: foot trajectory, Raibert-style foothold and Cartesian impedance (paper Section II:
// "an impedance controller to track a calculated swing trajectory").
//
// Trajectory (World frame) from the lift-off point p0 to the foothold pf over the swing, with
// progress s in [0, 1] (the scheduler's swing subphase) and duration T_sw:
//   horizontal  p_xy(s) = p0_xy + (pf_xy - p0_xy) b(s)
//   vertical    rises from p0_z to apex_z = max(p0_z, pf_z) + apex_height on s in [0, 1/2]
//               (z = p0_z + (apex_z - p0_z) b(2 s)), then falls to pf_z on [1/2, 1]
//   b(s) = 10 s^3 - 15 s^4 + 6 s^5 (quintic smoothstep: b(0) = 0, b(1) = 1, b' = b'' = 0 at both
//   ends), so the foot leaves and reaches the ground with zero velocity and acceleration, and
//   the curve is C2 (also at the apex, where dz/ds = d2z/ds2 = 0).
// Velocities and accelerations are d/dt = (1 / T_sw) d/ds.
// Landing (SwingShape::land_depth = d > 0): the fall aims d below pf_z and is cut where it
// crosses pf_z, so the foot target reaches the ground guess exactly at s = 1 (the scheduled
// touchdown), moving down, rather than d below it early (the uncut curve crosses pf_z at
// b = h / (h + d), h = apex_z - pf_z: s = 0.89 of the swing for d = 10 mm, h = 80 mm):
//   z(s) = apex_z - (h + d) b(sigma_1 sigma),   sigma = (s - fall_start) / (1 - fall_start)
//   with sigma_1 in (0, 1] solving b(sigma_1) = h / (h + d)
// so z(1) = pf_z and the touchdown velocity is -(h + d) b'(sigma_1) sigma_1 / ((1 - fall_start)
// T_sw) (0.20 m/s for d = 3 mm, 0.37 m/s for 10 mm; h = 80 mm, T_sw = 0.4 s). d = 0 is the
// plain curve.
// SwingShape generalizes the timing (defaults: the curve above): z rises on [0, rise_end],
// stays at the apex on [rise_end, fall_start], falls on [fall_start, 1]; the horizontal motion
// runs on [xy_start, xy_end] (each segment the quintic smoothstep of its own progress, so the
// curve stays C2 and starts/ends at rest). The climb shape (kClimbShape) lifts the foot most of
// the way before it moves forward and keeps it at the apex while it crosses, for stepping over
// an obstacle the event-based controller has bumped into (locomotion.hpp).
//
// Foothold (World): the foothold centre's ground projection at touchdown (p_BH: the hip's,
// or for a robot whose COM sits to one side the hip's moved sideways by that offset,
// scenarios/robot_defaults.hpp) plus the Raibert term
//   pf_xy = p_hip_xy + v_xy t_left + v_xy T_st / 2 + k_v (v_xy - v_cmd_xy)
// where p_hip = p_WB + R_yaw p_BH (yaw-only rotation: roll and pitch do not move the foothold),
// t_left the time left in the swing and T_st the stance duration. The offset from the hip
// projection is clipped to max_reach. pf_z is the ground height guess (the lift-off height;
// the event-based mode handles the error).
//
// Impedance (force on the foot, World; tau = J_leg^T f):
//   f = Kp (p_des - p_WF) + Kd (v_des - v_WF) + f_ff
#pragma once

#include <Eigen/Core>

namespace footfall::control {

// Quintic smoothstep and its first two derivatives with respect to s (s clamped to [0, 1]).
struct Smoothstep {
  double b = 0, db = 0, ddb = 0;
};
Smoothstep quintic_smoothstep(double s);

struct SwingPoint {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();  // [m]
  Eigen::Vector3d v = Eigen::Vector3d::Zero();  // [m/s]
  Eigen::Vector3d a = Eigen::Vector3d::Zero();  // [m/s^2]
};

struct SwingShape {
  double rise_end = 0.5;    // (0, 1), <= fall_start
  double fall_start = 0.5;  // [rise_end, 1)
  double xy_start = 0.0;    // [0, 1), < xy_end
  double xy_end = 1.0;      // (xy_start, 1]
  double land_depth = 0.0;  // d of the landing cut [m], >= 0 (see above)
  bool valid() const;
};
inline constexpr SwingShape kClimbShape{0.4, 0.65, 0.3, 0.8};

// sigma_1 of the landing cut: b(sigma_1) = h / (h + d) (1 when d <= 0 or h + d <= 0; 0 when
// h <= 0), by bisection to 1e-12.
double landing_cut(double fall_height, double land_depth);

// The trajectory above at progress s (clamped to [0, 1]). duration_s > 0.
SwingPoint swing_trajectory(const Eigen::Vector3d& p0_W, const Eigen::Vector3d& pf_W,
                            double apex_height, double s, double duration_s,
                            const SwingShape& shape = {});

struct FootholdParams {
  double k_v = 0.03;       // velocity-error gain k_v [s], >= 0
  double max_reach = 0.2;  // clip of |pf_xy - p_hip_xy| [m], > 0
};

// The foothold formula above; returns (pf_x, pf_y, ground_z).
Eigen::Vector3d raibert_foothold(const Eigen::Vector3d& p_W_hip, const Eigen::Vector3d& v_WB,
                                 const Eigen::Vector3d& v_cmd_W, double t_left_s,
                                 double stance_duration_s, double ground_z,
                                 const FootholdParams& params);

struct ImpedanceGains {
  Eigen::Vector3d kp = Eigen::Vector3d(700, 700, 700);  // [N/m], >= 0
  Eigen::Vector3d kd = Eigen::Vector3d(20, 20, 20);     // [N s/m], >= 0
};

// f = Kp (p_des - p) + Kd (v_des - v) + f_ff [N], the force the leg applies to the foot.
Eigen::Vector3d impedance_force(const ImpedanceGains& gains, const Eigen::Vector3d& p_des,
                                const Eigen::Vector3d& v_des, const Eigen::Vector3d& p,
                                const Eigen::Vector3d& v, const Eigen::Vector3d& f_ff);

// Joint torques producing the foot force f_W (World) through the leg Jacobian
// J_leg = d p_WF / d q_leg (World): tau = J_leg^T f_W.
inline Eigen::Vector3d foot_force_to_torque(const Eigen::Matrix3d& J_leg,
                                            const Eigen::Vector3d& f_W) {
  return J_leg.transpose() * f_W;
}

}  // namespace footfall::control

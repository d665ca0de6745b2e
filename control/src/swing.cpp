#include "footfall/control/swing.hpp"

#include <algorithm>
#include <cmath>

namespace footfall::control {

Smoothstep quintic_smoothstep(double s) {
  s = std::clamp(s, 0.0, 1.0);
  const double s2 = s * s, s3 = s2 * s;
  Smoothstep out;
  out.b = s3 * (10.0 - 15.0 * s + 6.0 * s2);
  out.db = 30.0 * s2 * (1.0 - 2.0 * s + s2);  // 30 s^2 (1 - s)^2
  out.ddb = 60.0 * s * (1.0 - 3.0 * s + 2.0 * s2);  // 60 s (1 - s)(1 - 2 s)
  return out;
}

SwingPoint swing_trajectory(const Eigen::Vector3d& p0_W, const Eigen::Vector3d& pf_W,
                            double apex_height, double s, double duration_s) {
  s = std::clamp(s, 0.0, 1.0);
  const double inv_T = 1.0 / duration_s;
  SwingPoint out;
  const Smoothstep h = quintic_smoothstep(s);
  const Eigen::Vector2d d_xy = (pf_W - p0_W).head<2>();
  out.p.head<2>() = p0_W.head<2>() + d_xy * h.b;
  out.v.head<2>() = d_xy * (h.db * inv_T);
  out.a.head<2>() = d_xy * (h.ddb * inv_T * inv_T);

  const double apex_z = std::max(p0_W.z(), pf_W.z()) + apex_height;
  // Rising half on sigma = 2 s, falling half on sigma = 2 s - 1; d sigma / ds = 2.
  const bool rising = s < 0.5;
  const double z_from = rising ? p0_W.z() : apex_z;
  const double z_to = rising ? apex_z : pf_W.z();
  const Smoothstep v = quintic_smoothstep(rising ? 2.0 * s : 2.0 * s - 1.0);
  const double dz = z_to - z_from;
  out.p.z() = z_from + dz * v.b;
  out.v.z() = dz * v.db * 2.0 * inv_T;
  out.a.z() = dz * v.ddb * 4.0 * inv_T * inv_T;
  return out;
}

Eigen::Vector3d raibert_foothold(const Eigen::Vector3d& p_W_hip, const Eigen::Vector3d& v_WB,
                                 const Eigen::Vector3d& v_cmd_W, double t_left_s,
                                 double stance_duration_s, double ground_z,
                                 const FootholdParams& params) {
  const Eigen::Vector2d v = v_WB.head<2>();
  const Eigen::Vector2d hip_td = p_W_hip.head<2>() + v * std::max(t_left_s, 0.0);
  Eigen::Vector2d offset = v * (0.5 * stance_duration_s) + params.k_v * (v - v_cmd_W.head<2>());
  const double n = offset.norm();
  if (n > params.max_reach) offset *= params.max_reach / n;
  return Eigen::Vector3d(hip_td.x() + offset.x(), hip_td.y() + offset.y(), ground_z);
}

Eigen::Vector3d impedance_force(const ImpedanceGains& gains, const Eigen::Vector3d& p_des,
                                const Eigen::Vector3d& v_des, const Eigen::Vector3d& p,
                                const Eigen::Vector3d& v, const Eigen::Vector3d& f_ff) {
  return gains.kp.cwiseProduct(p_des - p) + gains.kd.cwiseProduct(v_des - v) + f_ff;
}

}  // namespace footfall::control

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

bool SwingShape::valid() const {
  return std::isfinite(rise_end) && std::isfinite(fall_start) && std::isfinite(xy_start) &&
         std::isfinite(xy_end) && rise_end > 0 && rise_end <= fall_start && fall_start < 1 &&
         xy_start >= 0 && xy_start < xy_end && xy_end <= 1 && std::isfinite(land_depth) &&
         land_depth >= 0;
}

double landing_cut(double fall_height, double land_depth) {
  if (!(land_depth > 0) || !(fall_height + land_depth > 0)) return 1.0;
  if (!(fall_height > 0)) return 0.0;
  const double target = fall_height / (fall_height + land_depth);  // in (0, 1)
  double lo = 0.0, hi = 1.0;  // b is increasing on [0, 1]
  while (hi - lo > 1e-12) {
    const double mid = 0.5 * (lo + hi);
    (quintic_smoothstep(mid).b < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

SwingPoint swing_trajectory(const Eigen::Vector3d& p0_W, const Eigen::Vector3d& pf_W,
                            double apex_height, double s, double duration_s,
                            const SwingShape& shape) {
  s = std::clamp(s, 0.0, 1.0);
  const double inv_T = 1.0 / duration_s;
  SwingPoint out;
  // Horizontal: smoothstep on [xy_start, xy_end], d sigma / ds = 1 / (xy_end - xy_start).
  const double xy_rate = 1.0 / (shape.xy_end - shape.xy_start);
  const Smoothstep h = quintic_smoothstep((s - shape.xy_start) * xy_rate);
  const Eigen::Vector2d d_xy = (pf_W - p0_W).head<2>();
  out.p.head<2>() = p0_W.head<2>() + d_xy * h.b;
  out.v.head<2>() = d_xy * (h.db * xy_rate * inv_T);
  out.a.head<2>() = d_xy * (h.ddb * xy_rate * xy_rate * inv_T * inv_T);

  const double apex_z = std::max(p0_W.z(), pf_W.z()) + apex_height;
  if (s >= shape.rise_end && s <= shape.fall_start) {  // at the apex
    out.p.z() = apex_z;
    return out;
  }
  // Rising on sigma = s / rise_end, falling on sigma = (s - fall_start) / (1 - fall_start).
  const bool rising = s < shape.rise_end;
  const double rate = rising ? 1.0 / shape.rise_end : 1.0 / (1.0 - shape.fall_start);
  const double z_from = rising ? p0_W.z() : apex_z;
  // Falling with a landing cut: toward pf_z - d, progress scaled by sigma_1.
  const double cut = rising ? 1.0 : landing_cut(apex_z - pf_W.z(), shape.land_depth);
  const double z_to = rising ? apex_z : (cut < 1.0 ? pf_W.z() - shape.land_depth : pf_W.z());
  const double r = rate * cut;  // d(cut sigma) / ds
  const Smoothstep v = quintic_smoothstep(rising ? s * rate : (s - shape.fall_start) * r);
  const double dz = z_to - z_from;
  out.p.z() = z_from + dz * v.b;
  out.v.z() = dz * v.db * r * inv_T;
  out.a.z() = dz * v.ddb * r * r * inv_T * inv_T;
  if (!rising && cut < 1.0 && s >= 1.0) out.p.z() = pf_W.z();  // exact at the touchdown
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

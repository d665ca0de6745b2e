// Spatial-vector algebra in body coordinates (Featherstone's conventions), shared by the Eigen
// rigid-body passes (rigid_body_terms.cpp, eigen_rhs.cpp). Eigen only; private to model/src.
//   motion [w; v_o], force [n_o; f], both about the body origin, in body axes;
//   a child C at p_PC with axes R_PC in its parent P.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace footfall::model::spatial {

using Vector6d = Eigen::Matrix<double, 6, 1>;

// [r]x, and -[r]x^2 = |r|^2 I - r r^T.
inline Eigen::Matrix3d skew(const Eigen::Vector3d& r) {
  Eigen::Matrix3d S;
  S << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  return S;
}
inline Eigen::Matrix3d skew_sq(const Eigen::Vector3d& r) {
  return r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose();
}

// v x m (motion) and v x* f (force).
inline Vector6d cross_motion(const Vector6d& v, const Vector6d& m) {
  Vector6d out;
  out.head<3>() = v.head<3>().cross(m.head<3>());
  out.tail<3>() = v.head<3>().cross(m.tail<3>()) + v.tail<3>().cross(m.head<3>());
  return out;
}
inline Vector6d cross_force(const Vector6d& v, const Vector6d& f) {
  Vector6d out;
  out.head<3>() = v.head<3>().cross(f.head<3>()) + v.tail<3>().cross(f.tail<3>());
  out.tail<3>() = v.head<3>().cross(f.tail<3>());
  return out;
}

// A parent motion vector re-expressed at the child origin in child coordinates.
inline Vector6d motion_to_child(const Eigen::Matrix3d& R_PC, const Eigen::Vector3d& p_PC,
                                const Vector6d& m_P) {
  Vector6d out;
  out.head<3>() = R_PC.transpose() * m_P.head<3>();
  out.tail<3>() = R_PC.transpose() * (m_P.tail<3>() + m_P.head<3>().cross(p_PC));
  return out;
}
// A force on the child re-expressed about the parent origin in parent coordinates.
inline Vector6d force_to_parent(const Eigen::Matrix3d& R_PC, const Eigen::Vector3d& p_PC,
                                const Vector6d& f_C) {
  Vector6d out;
  out.tail<3>() = R_PC * f_C.tail<3>();
  out.head<3>() = R_PC * f_C.head<3>() + p_PC.cross(out.tail<3>());
  return out;
}

// Spatial inertia [[I_o, h x], [-h x, m]] (about the body origin, h = m c) times a motion.
inline Vector6d inertia_times(double mass, const Eigen::Vector3d& h, const Eigen::Matrix3d& I_o,
                              const Vector6d& m) {
  Vector6d out;
  out.head<3>() = I_o * m.head<3>() + h.cross(m.tail<3>());
  out.tail<3>() = mass * m.tail<3>() - h.cross(m.head<3>());
  return out;
}
// Rotational inertia about the body origin from the one about the COM c (parallel axes).
inline Eigen::Matrix3d about_origin(double mass, const Eigen::Vector3d& c,
                                    const Eigen::Matrix3d& I_c) {
  return I_c + mass * skew_sq(c);
}

}  // namespace footfall::model::spatial

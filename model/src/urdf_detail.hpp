// Helpers shared by the URDF reader's translation units (robot_description.cpp: the tree,
// the merged bodies, the legs; urdf_transmission.cpp: the <transmission> extension;
// robot_variants.cpp: descriptions derived from a description). Private to model/src.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <initializer_list>
#include <map>
#include <sstream>
#include <string>
#include <string_view>
#include <urdf_model/pose.h>

#include "footfall/model/robot_description.hpp"

namespace footfall::model::urdf_detail {

// Concatenates strings and string-likes into one (no temporaries per '+').
template <class... Parts>
std::string cat(const Parts&... parts) {
  std::string s;
  ((s += parts), ...);
  return s;
}

// Message pieces joined without operator+ chains (message loops would otherwise trip
// clang-tidy's performance-inefficient-string-concatenation).
inline std::string cat(std::initializer_list<std::string_view> parts) {
  std::string s;
  for (const std::string_view p : parts) s += p;
  return s;
}

[[noreturn]] inline void fail(const std::string& file, const std::string& what) {
  throw ModelError(file + ": " + what);
}

inline std::string num(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

// `what` (e.g. "joint 'x': <origin>") must have finite numbers, |xyz| <= kMaxLength.
inline void check_pose(const std::string& file, const std::string& what, const urdf::Pose& pose) {
  const urdf::Vector3& p = pose.position;
  const urdf::Rotation& r = pose.rotation;
  for (const double v : {p.x, p.y, p.z}) {
    if (!std::isfinite(v) || std::abs(v) > kMaxLength)
      fail(file, what + " xyz (" + num(p.x) + ", " + num(p.y) + ", " + num(p.z) +
                     ") must be finite and within +-" + num(kMaxLength) + " m");
  }
  if (!std::isfinite(r.x) || !std::isfinite(r.y) || !std::isfinite(r.z) || !std::isfinite(r.w) ||
      !(r.x * r.x + r.y * r.y + r.z * r.z + r.w * r.w > 0.25))
    fail(file, what + " rpy must be finite");
}

inline Eigen::Isometry3d to_iso(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y,
                                  pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return X;
}

// Mass properties of one rigid piece in some frame: mass, COM, inertia about the COM.
struct MassProps {
  double m = 0;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
};

inline Eigen::Matrix3d skew_sq(const Eigen::Vector3d& r) {  // |r|^2 I - r r^T (parallel-axis term)
  return r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose();
}

// Combines two pieces already expressed in the same frame.
inline MassProps combine(const MassProps& a, const MassProps& b) {
  MassProps out;
  out.m = a.m + b.m;
  if (out.m <= 0) return out;
  out.c = (a.m * a.c + b.m * b.c) / out.m;
  out.I = a.I + a.m * skew_sq(a.c - out.c) + b.I + b.m * skew_sq(b.c - out.c);
  return out;
}

// `mp` (in frame B) expressed in frame A.
inline MassProps transformed(const MassProps& mp, const Eigen::Isometry3d& X_AB) {
  const Eigen::Matrix3d R = X_AB.linear();
  return {mp.m, X_AB * mp.c, R * mp.I * R.transpose()};
}

// Checks an inertia about the COM: symmetric positive definite and the triangle inequality
// on its principal moments (any physical body satisfies both); ModelError quoting `what`.
// `triangle_hint` is appended to the triangle-inequality message (how to get past it).
void check_inertia_of(const std::string& file, const std::string& what, const Eigen::Matrix3d& I,
                      const std::string& triangle_hint = "");

// Reads every <transmission> of the URDF text into the bodies of `robot` (built from the same
// text; merged_into: URDF link -> body index, link_in_body: each link's frame in its body),
// and checks them (robot_description.hpp); ModelError naming the transmission otherwise.
void read_transmissions(const std::string& file, const std::string& text,
                        const std::map<std::string, int>& merged_into,
                        const std::map<std::string, Eigen::Isometry3d>& link_in_body,
                        RobotDescription& robot);

}  // namespace footfall::model::urdf_detail

// The trunk's attitude as roll, pitch, yaw (one definition for the loop's trace and falls and
// the stand's tilt check).
//
// Z-Y-X Tait-Bryan angles of R_WB = Rz(yaw) Ry(pitch) Rx(roll), World W z up:
//   roll  = atan2(R(2,1), R(2,2)),  pitch = asin(-R(2,0)) (R(2,0) clamped to [-1, 1] against
//   rounding),  yaw = atan2(R(1,0), R(0,0))  [rad]; roll, yaw in (-pi, pi], pitch in
//   [-pi/2, pi/2].
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace footfall::scenarios {

inline Eigen::Vector3d roll_pitch_yaw(const Eigen::Quaterniond& quat_WB) {
  const Eigen::Matrix3d R_WB = quat_WB.toRotationMatrix();
  return {std::atan2(R_WB(2, 1), R_WB(2, 2)), std::asin(std::clamp(-R_WB(2, 0), -1.0, 1.0)),
          std::atan2(R_WB(1, 0), R_WB(0, 0))};
}

}  // namespace footfall::scenarios

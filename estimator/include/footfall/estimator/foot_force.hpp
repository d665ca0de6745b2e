// Foot force from the disturbance estimate (paper Section III-C):
//   f_i = (S_li J_i^T)^-1 S_li tau_d,
// i.e. solve J_leg^T f_W = tau_d[leg dofs], with J_leg the 3 x 3 World-frame foot Jacobian
// block over the leg's three joint rates. f_W is the force the environment applies to the
// foot, in World (so a supporting ground pushes with f_W.z() > 0). This assumes every
// disturbance on the leg acts at the foot.
//
// Near a singular leg Jacobian (a straight knee, where the hip and knee columns become
// parallel) the plain inverse blows up. When the smallest singular value sigma_min of J_leg
// drops below sigma_threshold_m, the solve switches to damped least squares:
//   f_W = (J J^T + mu^2 I)^-1 J tau_leg,   mu^2 = damping_max_m^2 (1 - (sigma_min / threshold)^2),
// which is continuous at the threshold (mu = 0 there), finite for any finite J (even J = 0,
// which gives f = 0), and flagged as regularized in the result.
//
// Validity: near the singularity the force along the weak direction (for a straight leg, the
// axial one, i.e. mostly the vertical force the contact model uses) is not observable from
// the joint torques: the damped solve suppresses it and amplifies torque errors up to
// 1 / (2 mu) times (25 N per N m at the defaults). So the estimate is flagged `valid = false`
// when sigma_min < sigma_valid_m (or when the result is not finite, which finite input never
// gives): f_W is still finite, but the contact fusion drops the force measurement for that
// leg while it is flagged (estimator.hpp).
#pragma once

#include <Eigen/Core>

namespace footfall::estimator {

struct ForceMapParams {
  // Regularize below this smallest singular value of J_leg [m] (J maps rad/s to m/s).
  // Range (0, 1]. 0.02 m is a knee about 7 degrees from straight on the Cheetah 3 leg.
  double sigma_threshold_m = 0.02;
  // Damping at sigma_min = 0 [m]. Range (0, 1].
  double damping_max_m = 0.02;
  // Below this smallest singular value [m] the force is flagged invalid. Range (0, 1].
  // 0.01 m: a Cheetah 3 knee about 3.4 degrees from straight; the damped solve's gain along
  // the weak direction is then 25 N per N m of torque error.
  double sigma_valid_m = 0.01;
};

void validate(const ForceMapParams& params);

struct FootForce {
  Eigen::Vector3d f_W = Eigen::Vector3d::Zero();  // force on the foot, World [N]
  double sigma_min_m = 0.0;                       // smallest singular value of J_leg [m]
  bool regularized = false;                       // damped least squares was used
  bool valid = true;  // sigma_min >= sigma_valid_m and f_W finite (see above)
};

// Stateless; holds the validated parameters.
class FootForceMapper {
 public:
  explicit FootForceMapper(const ForceMapParams& params = {});
  // J_leg: d(p_WF)/d(u_leg) [m/rad]; tau_leg: disturbance on the leg's joints [N m].
  FootForce map(const Eigen::Matrix3d& J_leg, const Eigen::Vector3d& tau_leg) const;
  const ForceMapParams& params() const { return params_; }

 private:
  ForceMapParams params_;
};

}  // namespace footfall::estimator

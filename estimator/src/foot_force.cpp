#include "footfall/estimator/foot_force.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "validate.hpp"

namespace footfall::estimator {

void validate(const ForceMapParams& params) {
  EstimatorParams e;
  e.force_map = params;
  detail::check_group(e, ParamGroup::kForceMap);
}

FootForceMapper::FootForceMapper(const ForceMapParams& params) : params_(params) {
  validate(params);
}

FootForce FootForceMapper::map(const Eigen::Matrix3d& J_leg, const Eigen::Vector3d& tau_leg) const {
  FootForce out;
  // Eigenvalues of J^T J in closed form (3 x 3): sigma_min^2 is the smallest. Round-off can
  // make it slightly negative for a singular J.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(J_leg.transpose() * J_leg, Eigen::EigenvaluesOnly);
  const double sigma_min_sq = std::max(0.0, eig.eigenvalues()[0]);
  out.sigma_min_m = std::sqrt(sigma_min_sq);
  const double thr = params_.sigma_threshold_m;
  if (out.sigma_min_m >= thr) {
    // Well conditioned: the 3 x 3 closed-form inverse is accurate (sigma_min >= thr).
    out.f_W = J_leg.transpose().inverse() * tau_leg;
  } else {
    const double mu_sq =
        params_.damping_max_m * params_.damping_max_m * (1.0 - sigma_min_sq / (thr * thr));
    const Eigen::Matrix3d A = J_leg * J_leg.transpose() + mu_sq * Eigen::Matrix3d::Identity();
    // A is SPD with smallest eigenvalue >= min(mu^2 + sigma_min^2) > 0.
    out.f_W = A.llt().solve(J_leg * tau_leg);
    out.regularized = true;
  }
  out.valid = out.sigma_min_m >= params_.sigma_valid_m && out.f_W.allFinite();
  return out;
}

}  // namespace footfall::estimator

#include "footfall/estimator/friction_compensation.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "validate.hpp"

namespace footfall::estimator {

void validate(const FrictionCompensationParams& p) {
  EstimatorParams e;
  e.friction_compensation = p;
  detail::check_group(e, ParamGroup::kFriction);
}

double nominal_friction(const FrictionCompensationParams& p, double qd) {
  return p.scale * (p.damping * qd + p.dry * std::tanh(qd / p.velocity));
}

void compensate_friction(const FrictionCompensationParams& p, const Eigen::VectorXd& Stau,
                         const Eigen::VectorXd& qd, Eigen::VectorXd& out) {
  out = Stau;  // no allocation once `out` has Stau's size
  if (!p.enabled) return;
  if (qd.size() != Stau.size() - 6)
    throw std::invalid_argument("footfall::estimator: friction compensation needs the " +
                                std::to_string(Stau.size() - 6) + " joint rates (DynamicsTerms::qd), got " +
                                std::to_string(qd.size()));
  for (Eigen::Index j = 0; j < qd.size(); ++j) out[6 + j] -= nominal_friction(p, qd[j]);
}

}  // namespace footfall::estimator

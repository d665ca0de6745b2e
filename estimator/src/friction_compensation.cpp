#include "footfall/estimator/friction_compensation.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "validate.hpp"

namespace footfall::estimator {

void validate(const FrictionCompensationParams& p) {
  detail::require(detail::in_closed(p.damping, 0.0, 1e6), "friction_compensation.damping",
                  p.damping, "finite and in [0, 1e6] N m s/rad");
  detail::require(detail::in_closed(p.dry, 0.0, 1e6), "friction_compensation.dry", p.dry,
                  "finite and in [0, 1e6] N m");
  detail::require(detail::in_open_closed(p.velocity, 0.0, 1e6), "friction_compensation.velocity",
                  p.velocity, "finite and in (0, 1e6] rad/s");
  detail::require(detail::in_closed(p.scale, 0.0, 10.0), "friction_compensation.scale", p.scale,
                  "finite and in [0, 10]");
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

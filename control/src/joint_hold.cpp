#include "footfall/control/joint_hold.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace footfall::control {

void JointHoldParams::validate() const {
  const Eigen::Index n = q_nominal.size();
  if (kp.size() != n || kd.size() != n || tau_ff.size() != n || effort.size() != n ||
      static_cast<Eigen::Index>(names.size()) != n)
    throw std::invalid_argument("joint hold: " + std::to_string(n) +
                                " nominal angles but other sizes for kp, kd, tau_ff, effort or "
                                "names");
  for (Eigen::Index j = 0; j < n; ++j) {
    const std::string who = "joint hold: joint '" + names[static_cast<std::size_t>(j)] + "': ";
    if (!std::isfinite(q_nominal[j]) || !std::isfinite(tau_ff[j]))
      throw std::invalid_argument(who + "nominal angle and feed-forward must be finite");
    if (!(kp[j] >= 0 && std::isfinite(kp[j])) || !(kd[j] >= 0 && std::isfinite(kd[j])))
      throw std::invalid_argument(who + "kp and kd must be finite and >= 0");
    if (!(effort[j] > 0)) throw std::invalid_argument(who + "effort limit must be > 0");
  }
}

JointHold::JointHold(JointHoldParams params) : params_(std::move(params)) { params_.validate(); }

void JointHold::torques(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, bool qd_valid,
                        Eigen::VectorXd& tau) const {
  const int n = params_.size();
  if (q.size() != n || qd.size() != n)
    throw std::invalid_argument("joint hold: expected " + std::to_string(n) + " angles and rates");
  tau = params_.tau_ff + params_.kp.cwiseProduct(params_.q_nominal - q);
  if (qd_valid) tau -= params_.kd.cwiseProduct(qd);
  tau = tau.cwiseMax(-params_.effort).cwiseMin(params_.effort);
}

}  // namespace footfall::control

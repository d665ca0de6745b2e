// Joint hold for the revolute joints outside the legs (e.g. an arm on the trunk): each joint j
// is held at its nominal angle by a PD with a constant feed-forward,
//   tau_j = clamp(tau_ff_j + kp_j (q_nom_j - q_j) - kd_j qd_j,  -effort_j, effort_j),
// on the sensed angle q_j [rad] and rate qd_j [rad/s] (encoders, differenced). Gains and the
// feed-forward come from the caller (scenarios/robot_defaults.hpp derives them from the chain's
// inertia and gravity load); this unit only applies them, so it runs on any plant or robot.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace footfall::control {

struct JointHoldParams {
  std::vector<std::string> names;  // joint names, for messages
  Eigen::VectorXd q_nominal;       // [rad]
  Eigen::VectorXd kp;              // [N m/rad], >= 0
  Eigen::VectorXd kd;              // [N m s/rad], >= 0
  Eigen::VectorXd tau_ff;          // [N m]: the gravity load at the nominal pose
  Eigen::VectorXd effort;          // [N m], > 0: the URDF effort limits
  int size() const { return static_cast<int>(q_nominal.size()); }
  // Throws std::invalid_argument naming the joint and the value (sizes differ, a value not
  // finite, a gain < 0, an effort <= 0).
  void validate() const;
};

class JointHold {
 public:
  explicit JointHold(JointHoldParams params);  // validates
  // tau (resized to size()) from the sensed q, qd (size() each); qd_valid false: no D term.
  void torques(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, bool qd_valid,
               Eigen::VectorXd& tau) const;
  const JointHoldParams& params() const { return params_; }

 private:
  JointHoldParams params_;
};

}  // namespace footfall::control

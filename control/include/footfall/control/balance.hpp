// Stance: QP balance controller in the spirit of the MIT Cheetah 3 balance controller
// (Bledt et al., IROS 2018; Focchi et al., Auton. Robots 2017).
//
// SIGN CONVENTION: f_i (World) is the ground reaction force acting ON THE ROBOT at foot i
// (f_z > 0 pushes the robot up). The leg produces it by pushing the ground with -f_i, so its
// joint torques are tau_leg = -J_leg^T f_i (J_leg = d p_WF / d q_leg, World).
//
// 1. Desired trunk wrench from a PD on the trunk pose and velocity (World frame):
//      a_des    = Kp_p (p_des - p_WCom) + Kd_p (v_des - v_WB)
//      wdot_des = Kp_R log(R_des R_WB^T) + Kd_w (w_des - w_WB)
//      b = [ m (a_des + g e_z) ;  I_W wdot_des ],   I_W = R_WB I_B R_WB^T
//    with p_WCom = p_WB + R_WB p_BCom (a fixed COM offset in the trunk frame) and the
//    position error clipped to max_position_error per axis.
// 2. Distribution over the k balance feet (x = [f_1; ...; f_k], 3k):
//      A = [ I_3 ... I_3 ; [r_1]x ... [r_k]x ],  r_i = p_WF_i - p_WCom
//      minimize (A x - b)^T S (A x - b) + alpha |x|^2 + beta |x - x_prev|^2
//      subject to, per foot: fz_min_i <= f_z <= fz_max_i and the 4-face friction pyramid
//                 |f_x| <= mu f_z, |f_y| <= mu f_z  (World axes: flat-ground normal e_z).
//    x_prev is the previous tick's solution (0 for a foot that just joined). fz_max_i is
//    fz_max unless the caller lowers it for foot i (unloading before a scheduled lift-off,
//    locomotion.hpp), clamped to [fz_min, fz_max]; fz_min_i is fz_min unless the caller raises
//    it for foot i (a stance foot's minimum load, locomotion.hpp), clamped to [fz_min, fz_max_i].
// 3. Fallback (documented; the QP is always feasible for valid params since f = (0, 0, fz_min)
//    satisfies every constraint, so this covers numerical failure only): each foot gets
//    (0, 0, clamp(m g / k, fz_min, fz_max)). Non-finite inputs give zero forces. Never NaN.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "footfall/control/qp.hpp"
#include "footfall/estimator/dynamics_terms.hpp"

namespace footfall::control {

using estimator::kNumLegs;

struct BalanceParams {
  double mass = 45.07;      // [kg], > 0 (whole robot)
  Eigen::Vector3d inertia_B = Eigen::Vector3d(1.2, 2.6, 2.8);  // whole-robot principal
                                                               // inertia about the COM in the
                                                               // trunk frame [kg m^2], > 0
  Eigen::Vector3d p_BCom = Eigen::Vector3d(0.0, 0.0, -0.04);   // COM in the trunk frame [m]
  double gravity = 9.81;    // [m/s^2], >= 0
  Eigen::Vector3d kp_p = Eigen::Vector3d(60, 60, 400);   // [1/s^2], >= 0
  Eigen::Vector3d kd_p = Eigen::Vector3d(25, 25, 40);    // [1/s], >= 0
  Eigen::Vector3d kp_R = Eigen::Vector3d(400, 400, 200); // [1/s^2], >= 0
  Eigen::Vector3d kd_w = Eigen::Vector3d(40, 40, 30);    // [1/s], >= 0
  double max_position_error = 0.1;  // [m], > 0
  // S = diag(force weights, moment weights) [-], > 0
  Eigen::Matrix<double, 6, 1> wrench_weights =
      (Eigen::Matrix<double, 6, 1>() << 1, 1, 10, 20, 20, 10).finished();
  double alpha = 1e-4;   // force regularization [1/N^2 in wrench units], > 0
  double beta = 1e-5;    // smoothing against the previous solution, >= 0
  double mu = 0.6;       // friction coefficient for the pyramid, > 0
  double fz_min = 5.0;   // [N], >= 0
  double fz_max = 900.0; // [N], > fz_min
  void validate() const; // throws std::invalid_argument naming the parameter
};

struct BalanceTarget {
  Eigen::Vector3d p_WCom_des = Eigen::Vector3d::Zero();  // desired COM position [m]
  Eigen::Vector3d v_W_des = Eigen::Vector3d::Zero();     // [m/s]
  Eigen::Quaterniond quat_WB_des = Eigen::Quaterniond::Identity();
  Eigen::Vector3d w_W_des = Eigen::Vector3d::Zero();     // [rad/s]
};

struct TrunkState {
  Eigen::Quaterniond quat_WB = Eigen::Quaterniond::Identity();
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();  // trunk origin [m]
  Eigen::Vector3d v_WB = Eigen::Vector3d::Zero();  // trunk origin velocity, World [m/s]
  Eigen::Vector3d w_WB = Eigen::Vector3d::Zero();  // World [rad/s]
};

struct BalanceResult {
  std::array<Eigen::Vector3d, kNumLegs> f_W{};   // GRF on the robot per leg (0 if not used)
  Eigen::Matrix<double, 6, 1> wrench_des = Eigen::Matrix<double, 6, 1>::Zero();  // b
  Eigen::Matrix<double, 6, 1> wrench_achieved = Eigen::Matrix<double, 6, 1>::Zero();  // A x
  QpStatus status = QpStatus::kOptimal;
  bool fallback = false;   // the fallback distribution was used
  int num_feet = 0;
  int qp_iterations = 0;
};

class BalanceController {
 public:
  explicit BalanceController(const BalanceParams& params = {});  // validates

  // use[i]: foot i is in the balance set. p_WF: foot positions [m]. Keeps the solution for
  // the next tick's smoothing term.
  const BalanceResult& update(const TrunkState& trunk, const BalanceTarget& target,
                              const std::array<Eigen::Vector3d, kNumLegs>& p_WF,
                              const std::array<bool, kNumLegs>& use);
  // The same with a per-foot normal-force upper bound fz_upper[i] [N] (clamped to
  // [fz_min, fz_max]).
  const BalanceResult& update(const TrunkState& trunk, const BalanceTarget& target,
                              const std::array<Eigen::Vector3d, kNumLegs>& p_WF,
                              const std::array<bool, kNumLegs>& use,
                              const std::array<double, kNumLegs>& fz_upper);
  // And a per-foot normal-force lower bound fz_lower[i] [N] (clamped to [fz_min, the foot's
  // upper bound], so the QP stays feasible: f = (0, 0, lower) meets every constraint).
  const BalanceResult& update(const TrunkState& trunk, const BalanceTarget& target,
                              const std::array<Eigen::Vector3d, kNumLegs>& p_WF,
                              const std::array<bool, kNumLegs>& use,
                              const std::array<double, kNumLegs>& fz_upper,
                              const std::array<double, kNumLegs>& fz_lower);
  void reset();
  const BalanceParams& params() const { return params_; }
  const BalanceResult& result() const { return result_; }
  // The desired wrench b of step 1 (exposed for tests).
  Eigen::Matrix<double, 6, 1> desired_wrench(const TrunkState& trunk,
                                             const BalanceTarget& target) const;

 private:
  double upper_bound(double fz_upper) const;                 // [fz_min, fz_max]
  double lower_bound(double fz_lower, double upper) const;   // [fz_min, upper]
  BalanceParams params_;
  DenseQp qp_;
  BalanceResult result_;
  std::array<Eigen::Vector3d, kNumLegs> f_prev_{};
  std::array<bool, kNumLegs> used_prev_{};
  // Workspace (fixed capacity: 12 variables, 24 inequalities).
  Eigen::Matrix<double, 6, 12> A_;
  Eigen::Matrix<double, 12, 12> H_;
  Eigen::Matrix<double, 12, 1> g_;
  Eigen::Matrix<double, 24, 12> C_;
  Eigen::Matrix<double, 24, 1> c_;
  Eigen::Matrix<double, 0, 12> E_;
  Eigen::Matrix<double, 0, 1> e_;
};

}  // namespace footfall::control

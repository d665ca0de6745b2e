// The estimator's dynamics terms computed without Simbody: recursive Newton-Euler passes
// (Featherstone's body-frame spatial algebra, Eigen fixed-size types) over a
// RobotDescription. Eigen only, so it also runs inside the estimator FMU.
//
// Same layout and conventions as the Simbody model (robot_description.hpp, plant.hpp):
//   q = [qw qx qy qz, p_WB, joints], u = [w_WB (World), v_WB (World), joint rates]
// and, in the paper's convention M udot + C u + g = S^T tau + J^T f:
//   p    = M u          = ID(q, u = 0, udot = u), no gravity
//   C u                 = ID(q, u, udot = 0), no gravity
//   g                   = ID(q, 0, 0) with gravity
//   C^T u = Mdot u - C u, Mdot u by a central difference of M(q) u along the motion q(t)
//          (the trunk rotated by exp(+-h w), the rest moved by +-h qdot)
//   J_leg: columns a_Wj x (p_WF - p_Wj) of the leg's three revolute joints.
//
// Rotors (robot_description.hpp, RotorModel):
//   kExact    each rotor is one more body in the passes: carried by its joint's parent P, at
//             X_PR Rot(axis, N q), spatial velocity v_R = X v_P + s_R N qd; its force f_R adds
//             N s_R^T f_R to the joint's torque and X^T f_R to P's force. That is the
//             Lagrangian of the plant's constrained system exactly (plant.hpp, "Rotors").
//   kArmature rotor mass properties welded to P (angle-averaged) and N^2 I_spin on the
//             joint's diagonal of M (reflected inertia): drops the order-N coupling terms
//             N I_spin (s_R . w_P) between the joint and P's rotation and the rotor's
//             gyroscopic moment, and (for an unbalanced rotor, like Cheetah 3's numbers with
//             COMs 2-6 mm off the axis) the rotor's own unbalance terms turning at N q: a
//             measured mismatch (tests/model/rotor_test.cpp).
//   kLumped   rotor mass properties welded to P, no spin.
// Cross-checked against Simbody in tests/model/dynamics_test.cpp (Dynamics.EstimatorTerms*,
// Dynamics.EigenInverseDynamicsMatchesSimbody) and tests/model/rotor_test.cpp.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "footfall/estimator/dynamics_terms.hpp"
#include "footfall/model/robot_description.hpp"

namespace footfall::model {

class RigidBodyTerms {
 public:
  using Vector6d = Eigen::Matrix<double, 6, 1>;
  using Matrix6d = Eigen::Matrix<double, 6, 6>;

  // The robot must be floating with revolute joints (a quadruped from load_quadruped()).
  explicit RigidBodyTerms(const RobotDescription& robot, double gravity = 9.81,
                          RotorModel rotors = RotorModel::kArmature);
  RotorModel rotor_model() const { return rotor_model_; }

  int nq() const { return 7 + nj_; }
  int nu() const { return 6 + nj_; }

  // Fills `out` (sized on first use; no allocation afterwards). tau: the nj joint torques.
  void compute(const Eigen::VectorXd& q, const Eigen::VectorXd& u, const Eigen::VectorXd& tau,
               estimator::DynamicsTerms& out);

  // Inverse dynamics tau = M(q) udot + C(q,u) u + [g(q) if with_gravity] (nu), for tests.
  Eigen::VectorXd inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                                   const Eigen::VectorXd& udot, bool with_gravity);

  // Central-difference step of the Mdot u term [s].
  static constexpr double kMdotStep = 1e-6;

 private:
  struct Body {
    int parent;                 // -1 for the trunk
    Eigen::Matrix3d R_PJ;       // joint frame in the parent (fixed part)
    Eigen::Vector3d p_PJ;
    Eigen::Vector3d axis;       // unit axis in the body frame (revolute)
    double mass;
    Eigen::Vector3d h;          // first moment m c in the body frame
    Eigen::Matrix3d I_o;        // rotational inertia about the body origin, body axes
    double armature = 0;        // reflected rotor inertia on this joint [kg m^2] (kArmature)
    // Exact rotor of this body's joint (carried by the parent), in the rotor frame R.
    bool has_rotor = false;
    double ratio = 1;
    Eigen::Matrix3d R_PR0 = Eigen::Matrix3d::Identity();  // R in the parent at rotor angle 0
    Eigen::Vector3d p_PR = Eigen::Vector3d::Zero();
    Eigen::Vector3d axis_R = Eigen::Vector3d::UnitZ();
    double rotor_mass = 0;
    Eigen::Vector3d rotor_h = Eigen::Vector3d::Zero();
    Eigen::Matrix3d rotor_I_o = Eigen::Matrix3d::Zero();
  };
  // Per-pass kinematics: rotation of each body in World and in its parent, positions.
  struct Kinematics {
    std::vector<Eigen::Matrix3d> R_WB, R_PB;
    std::vector<Eigen::Vector3d> p_WB, p_PB;  // p_PB: body origin in parent coordinates
    std::vector<Eigen::Matrix3d> R_PR;        // body i's rotor in body i's parent
  };
  void forward_kinematics(const Eigen::Quaterniond& quat_W0, const Eigen::Vector3d& p_W0,
                          const double* joints, Kinematics& k) const;
  // RNEA on given kinematics; writes nu generalized forces into `tau`.
  void rnea(const Kinematics& k, const Eigen::VectorXd& u, const Eigen::VectorXd& udot,
            bool with_velocity, bool with_gravity, Eigen::VectorXd& tau);

  std::vector<Body> bodies_;
  RotorModel rotor_model_;
  int nj_ = 0;
  double gravity_;
  std::array<std::array<int, kJointsPerLeg>, kNumLegs> leg_body_{};
  std::array<Eigen::Vector3d, kNumLegs> p_KF_{};
  // Scratch (sized once).
  Kinematics kin_, kin_plus_, kin_minus_;
  std::vector<Vector6d> v_, a_, f_, vr_, ar_, fr_;  // bodies and (per body) its joint's rotor
  Eigen::VectorXd zero_, joints_plus_, joints_minus_, Mu_plus_, Mu_minus_, cu_;
};

}  // namespace footfall::model

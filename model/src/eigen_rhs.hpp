// The plant's right-hand side in Eigen (IntegratorConfig::rhs = kEigen): the same model as
// the Simbody Multibody (sim_multibody.hpp), evaluated without Simbody. Eigen only (no Simbody
// header), so it is compiled as C++20 with NDEBUG like the rest of the library.
//
// State and layout (plant.hpp): y = [q; u], q = [qw qx qy qz, p_WB, joints], u = [w_WB
// (World), v_WB (World), joint rates]; body i > 0 of the description turns about its axis by
// q[6 + i], u[5 + i]. With rotors (ModelOptions::rotors = kExact) each rotor R of joint j is
// one more body of the tree, on j's parent P at X_PR Rot(axis_R, N q_j), spinning at N u_j;
// the equations are the reduced ones (P^T M_ext P) udot = P^T (f_ext - C_ext u_ext - g_ext),
// as Multibody::reduced_udot solves them. Per evaluation:
//   qdot   quaternion 1/2 [-e . w; e0 w + w x e] (the stored, unnormalized q, as the Jacobian
//          function of sim_integrator.hpp), p_dot = v_WB, joint q_dot = u;
//   M      composite-rigid-body algorithm over the extended tree (body-frame spatial algebra
//          as rigid_body_terms.cpp), folded by P (a rotor's entries times N into its joint's
//          row and column);
//   b      recursive Newton-Euler at udot = 0 with gravity and the foot contact forces as
//          external body forces: b = C u + g - J^T f_contact;
//   tau    joint forces: held commands through the actuator model (actuator_torque, for
//          joints with a motor and ModelOptions::actuator), viscous + smoothed dry friction
//          -d qd - f tanh(qd / v) (URDF <dynamics>, ModelOptions::joint_friction), limits
//          (joint_limit_torque with the Multibody's stiffness and damping);
//   udot   = M^-1 (tau - b) by Cholesky (LLT).
// Contact: per foot the sphere centre S on the knee body B, compute_foot_contact(p_WS, v_WS,
// w_WB) (contact.hpp), f_W applied at the contact point p_WC: force f_W and moment
// (p_WC - p_WB) x f_W about the body origin, as FootContactForce::calcForce applies it.
// Supported: a floating base whose other bodies are all revolute (the quadrupeds); rotor models
// kExact and kLumped (the plant's). Anything else is refused at construction
// (std::invalid_argument naming the reason).
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

#include "footfall/model/contact.hpp"
#include "footfall/model/legs.hpp"
#include "footfall/model/plant.hpp"
#include "footfall/model/robot_description.hpp"
#include "footfall/model/terrain.hpp"

namespace footfall::model {

class EigenRhs {
 public:
  // `robot` as given to the Multibody (rotors approximated here by options.rotors); limits:
  // per revolute joint k its limit (with the Multibody's stiffness and damping) or nullopt;
  // terrain (nullptr: no contact; else it must outlive this) with the contact params the
  // Multibody's element uses (foot_radius set).
  EigenRhs(const RobotDescription& robot, const ModelOptions& options,
           std::vector<std::optional<JointLimit>> limits, const Terrain* terrain,
           const ContactParams& contact);
  // Not copyable: joints_ points into robot_'s motors.
  EigenRhs(const EigenRhs&) = delete;
  EigenRhs& operator=(const EigenRhs&) = delete;

  int nq() const { return 7 + nj_; }
  int nu() const { return 6 + nj_; }
  void set_joint_torques(const Eigen::VectorXd& tau) { tau_cmd_ = tau; }
  // ydot = [qdot; udot] at y (nq + nu values each).
  void evaluate(const double* y, double* ydot);
  // M_red(q) (nu x nu) into M (CRBA).
  void mass_matrix(const double* q, Eigen::MatrixXd& M);

 private:
  using Vector6d = Eigen::Matrix<double, 6, 1>;
  struct Body {
    int parent;            // index in bodies_, -1 for the trunk
    int coord;             // its u index (the joint's for a rotor), -1 for the trunk
    double ratio = 1;      // u_body = ratio u[coord]
    Eigen::Matrix3d R_PJ;  // joint frame in the parent at angle 0
    Eigen::Vector3d p_PJ;
    Eigen::Vector3d axis;  // unit axis, body frame
    double mass;
    Eigen::Vector3d h;    // first moment about the body origin, body frame
    Eigen::Matrix3d I_o;  // rotational inertia about the body origin, body frame
  };
  struct Inertia {  // spatial inertia about a body's origin in its frame
    double m;
    Eigen::Vector3d h;
    Eigen::Matrix3d I;
  };
  struct JointForce {
    int k;  // joint index (u = 6 + k)
    double damping = 0, friction = 0;
    const MotorDesc* motor = nullptr;
    double ratio = 1;
    std::optional<JointLimit> limit;
  };
  void kinematics(const double* q);
  void velocities(const double* u);
  void bias(Eigen::VectorXd& b);  // RNEA at udot = 0, gravity, contact: into b
  void crba(Eigen::MatrixXd& M);  // on the current kinematics
  void joint_torques(const double* q, const double* u, Eigen::VectorXd& tau) const;

  RobotDescription robot_;  // with rotors approximated
  ModelOptions options_;
  std::vector<Body> bodies_;
  std::vector<JointForce> joints_;
  const Terrain* terrain_;
  std::array<ContactParams, kNumLegs> contact_;  // per leg: its foot sphere's radius
  std::array<int, kNumLegs> foot_body_{};
  std::array<Eigen::Vector3d, kNumLegs> p_BS_{};
  int nj_ = 0;
  Eigen::VectorXd tau_cmd_;
  // Scratch (sized once).
  std::vector<Eigen::Matrix3d> R_PB_, R_WB_;
  std::vector<Eigen::Vector3d> p_WB_;
  std::vector<Vector6d> v_, a_, f_;
  std::vector<Inertia> Ic_;
  Eigen::MatrixXd M_;
  Eigen::VectorXd b_, tau_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
};

}  // namespace footfall::model

// A Simbody MultibodySystem built once from a RobotDescription; const afterwards, so any
// number of runs (each with its own SimTK::State) can share it.
//
// Mobilized bodies are added in RobotDescription order, so Simbody's q/u layout is the one
// documented in robot_description.hpp. A revolute joint is a MobilizedBody::Pin whose F and M
// frames have z along the URDF axis, so its q is the URDF joint angle.
//
// Force elements: uniform gravity; Force::DiscreteForces holding the joint torques (a
// Dynamics-stage discrete variable, so setting them invalidates Simbody's cache and they are
// held constant between samples); optional joint friction (viscous + smoothed dry, from the
// URDF <dynamics>); optional actuator model (motors of the URDF transmission extension, fed by
// the held commands); joint limits (a one-sided spring-damper past each URDF <limit>,
// plant.hpp JointLimit); optional foot contact on a terrain.
//
// Rotors (ModelOptions::rotors = kExact, plant.hpp): one extra pin-mobilized body per rotor,
// added after every robot body so that their q/u come after the robot's in the State
// (nq(), nu() count the robot's only), and one velocity constraint u_R = N u_j each. Every
// State handed to Simbody has its rotor coordinates slaved first (sync_rotors).
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <SimTKsimbody.h>
#include <memory>
#include <vector>

#include "footfall/model/plant.hpp"
#include "sim_contact.hpp"

namespace footfall::model {


class Multibody {
 public:
  // Contact is added when `terrain` is set (the robot must be a quadruped description).
  Multibody(RobotDescription robot, const ModelOptions& options = {},
            std::shared_ptr<const Terrain> terrain = nullptr,
            const ContactParams& contact = {});
  ~Multibody();
  Multibody(const Multibody&) = delete;
  Multibody& operator=(const Multibody&) = delete;

  const RobotDescription& description() const { return robot_; }
  const ModelOptions& options() const { return options_; }
  const SimTK::MultibodySystem& system() const { return *system_; }
  const SimTK::SimbodyMatterSubsystem& matter() const { return *matter_; }
  const SimTK::Force::Gravity& gravity() const { return *gravity_; }
  bool has_contact() const { return contact_index_.isValid(); }
  // The contact force element (only when has_contact()).
  const FootContactForce& contact_force() const;
  const FootContactElement& contact_force_element() const { return contact_; }

  int nq() const { return nq_; }
  int nu() const { return nu_; }
  int num_joints() const { return static_cast<int>(joint_body_.size()); }  // revolute joints
  // Mobilized body of RobotDescription body i (Ground for a massless welded "world").
  const SimTK::MobilizedBody& mobod(int body) const;
  // Revolute joint k (in q/u order): its q and u indices in the State.
  int joint_q_index(int k) const { return joint_q_[k]; }
  int joint_u_index(int k) const { return joint_u_[k]; }
  int joint_body(int k) const { return joint_body_[k]; }  // its RobotDescription body
  // Foot point of leg i in its knee body's frame; the knee mobilized body (quadruped only).
  SimTK::Vec3 foot_station(int leg) const;
  const SimTK::MobilizedBody& foot_body(int leg) const;

  // A fresh state: realized Topology/Model, all q = 0 (identity quaternion), u = 0, torques 0.
  SimTK::State default_state() const { return default_state_; }
  // Joint torques held until the next call (size num_joints(), q/u order).
  void set_joint_torques(SimTK::State& state, const Eigen::VectorXd& tau) const;
  Eigen::VectorXd joint_torques(const SimTK::State& state) const;

  // Whole-system kinetic + gravitational potential (+ contact spring) energy (Velocity stage).
  double energy(const SimTK::State& state) const;

  // Rotors (exact model): count, and slaving q_R = N q_j, u_R = N u_j in a State.
  int num_rotors() const { return static_cast<int>(rotors_.size()); }
  void sync_rotors(SimTK::State& state) const;
  // P = d u_ext / d u (nu_ext x nu): identity on the robot's u, N at (rotor u, joint u).
  const Eigen::MatrixXd& reduction() const { return P_; }
  // Accelerations of the rotor system by its reduced equations (no constraint solve):
  //   (P^T M_ext P) udot = -P^T r,  r = C_ext u_ext - f_applied (Simbody's residual at
  //   udot = 0), the robot's nu values into `udot`. `state` realized to Dynamics, rotors
  //   synced. Equal to Simbody's constrained solution (plant.hpp); about 5x cheaper than it
  //   (12 multipliers). Scratch in `w`, no allocation after the first call.
  struct ReducedScratch {
    SimTK::Vector zero, v, Mv, residual;
    SimTK::Matrix Mext;
    Eigen::MatrixXd M;
    Eigen::VectorXd f;
    Eigen::LLT<Eigen::MatrixXd> llt;
    // The composite-rigid-body route (sim_mass_matrix.cpp): composite inertias, each
    // mobility's spatial axis, body origins (index 0: Ground), M_ext.
    SimTK::Array_<SimTK::SpatialInertia, SimTK::MobilizedBodyIndex> R;
    std::vector<SimTK::SpatialVec> S;
    std::vector<SimTK::Vec3> o;
    Eigen::MatrixXd Mx;
  };
  void reduced_udot(const SimTK::State& state, ReducedScratch& w, double* udot) const;
  // M_red = P^T M_ext P (nu x nu) into w.M; the plain M without rotors. Position stage. By
  // the composite-rigid-body algorithm (sim_mass_matrix.cpp) when every mobilizer is a pin, a
  // weld or the free base; otherwise from Simbody's calcM.
  void reduced_mass_matrix(const SimTK::State& state, ReducedScratch& w) const;
  // The calcM route, for any tree (reduced_mass_matrix's fallback).
  void reduced_mass_matrix_calcm(const SimTK::State& state, ReducedScratch& w) const;
  bool composite_mass_matrix_applies() const { return crba_ok_; }
  // The applied generalized forces' derivatives for the integrator's Newton matrix, added
  // into D_x (per displacement dx, dq = N dx) and D_u (per du), both nu x nu: foot contact
  // (FootContactForce::add_generalized_derivatives), joint damping and smoothed dry friction,
  // the joint limits' spring and damping slopes, and the actuators' back-EMF slope. Rigid-body terms (C u, g, dM/dq) are left out: Newton
  // needs an approximation only. State realized to Velocity; `js` is scratch.
  void add_force_derivatives(const SimTK::State& state, Eigen::MatrixXd& D_x,
                             Eigen::MatrixXd& D_u, SimTK::Matrix& js) const;
  // Revolute joint k's limit force (ModelOptions::joint_limit_*), nullptr when it has none.
  const JointLimit* joint_limit(int k) const;
  // The held joint torque commands and the actuators' output at the state's joint rates.
  Eigen::VectorXd applied_joint_torques(const SimTK::State& state) const;

 private:
  RobotDescription robot_;
  ModelOptions options_;
  std::unique_ptr<SimTK::MultibodySystem> system_;
  std::unique_ptr<SimTK::SimbodyMatterSubsystem> matter_;
  std::unique_ptr<SimTK::GeneralForceSubsystem> forces_;
  std::unique_ptr<SimTK::Force::Gravity> gravity_;
  std::unique_ptr<SimTK::Force::DiscreteForces> torques_;
  std::vector<SimTK::MobilizedBodyIndex> body_mobod_;  // per RobotDescription body
  std::vector<int> joint_body_;                        // revolute joint k -> body index
  std::vector<int> joint_q_, joint_u_;
  void set_limit_gains();  // stiffness and damping of limits_ from M (constructor)
  SimTK::ForceIndex contact_index_;
  FootContactElement contact_;
  SimTK::State default_state_;
  int nq_ = 0, nu_ = 0;
  struct Rotor {
    int joint;      // revolute joint index k
    double ratio;   // N
    int q, u;       // rotor's q and u index in the State
  };
  std::vector<Rotor> rotors_;
  std::vector<const MotorDesc*> motors_;  // per joint k: its motor (actuator on) or nullptr
  std::vector<double> gear_;              // per joint k: gear ratio (with a motor)
  struct FrictionJoint {
    int u;
    double damping, friction;  // [N m s/rad], [N m]
  };
  std::vector<FrictionJoint> friction_;
 public:
  struct LimitJoint {
    SimTK::MobilizedBodyIndex mobod;
    int k, u;          // joint index, its u index
    JointLimit limit;  // stiffness and damping set once M is known (constructor's end)
  };

 private:
  // Shared with the JointLimits force element, which reads it; filled in the constructor.
  std::shared_ptr<std::vector<LimitJoint>> limits_;
  Eigen::MatrixXd P_;
  // The composite-rigid-body route's tree: per mobilized body (MobilizedBodyIndex - 1) its
  // parent's MobilizedBodyIndex (0: Ground), first u and count, and, for a pin, its mobilizer
  // frame's z axis and origin in the body frame (sim_mass_matrix.cpp).
  struct CrbaBody {
    enum Kind { kPin, kWeld, kFreeBase, kOther } kind = kOther;
    int parent = 0, u0 = 0, nu = 0;
    SimTK::Vec3 z_B, p_BM;
  };
  std::vector<CrbaBody> crba_bodies_;
  bool crba_ok_ = false;
  void setup_composite_mass_matrix();  // constructor, after the default state is realized
  void composite_mass_matrix_ext(const SimTK::State& state, ReducedScratch& w) const;
  void composite_mass_matrix(const SimTK::State& state, ReducedScratch& w) const;
  // w.M = P^T w.Mx P: the robot's columns e_k + N_k e_{r_k} (sim_mass_matrix.cpp).
  void reduce_by_rotors(ReducedScratch& w) const;
};

}  // namespace footfall::model

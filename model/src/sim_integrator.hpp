// SUNDIALS CVODE (BDF, dense direct solver) integrating a Multibody between fixed sample
// instants. Simbody evaluates, CVODE integrates: y = [Q; U], the right-hand side realizes a
// scratch State to Acceleration and returns [QDot; UDot]. Joint torques live in the State's
// discrete variables and are held (zero-order hold) over each interval.
//
// With IntegratorConfig::rhs = kEigen the right-hand side is EigenRhs (eigen_rhs.hpp: the same
// model in Eigen, no Simbody State); samples are still loaded into the Simbody State.
//
// Each advance_to() sets CVODE's stop time to the next sample so no step crosses a sample
// (torques change there), without CVodeReInit (which would discard the Jacobian and the BDF
// history every tick). Quaternions of free bodies are kept on the unit sphere by CVODE's
// projection interface (CVodeSetProjFn).
//
// Newton matrix (IntegratorConfig::analytic_jacobian): CVODE gets a Jacobian function
// instead of building J = d[QDot; UDot]/d[Q; U] from nq + nu difference quotients of the
// right-hand side. With qdot = N(q) u and M(q) udot = f(q, u) - C(q, u) u:
//   q-rows, exact:  d qdot / du = N (identity for pins and translations; the quaternion block
//     1/2 [-e^T; e0 I - [e]x] for a Free body's angular velocity in Ground), and
//     d qdot / dq = the quaternion's 1/2 [0 -w^T; w [w]x] (zero elsewhere);
//   u-rows, approximate:  d udot / du = M^-1 D_u,  d udot / dq = M^-1 D_x N+, with D_u, D_x
//     the applied forces' derivatives (Multibody::add_force_derivatives: contact through the
//     foot-point Jacobians, joint damping and friction, the actuators' back-EMF) and N+ the
//     left inverse of N (4 N^T on a unit quaternion block). Coriolis and dM/dq terms are
//     dropped: BDF's Newton iteration needs an approximation only (convergence, not accuracy).
// M is the reduced M_red with rotors (Multibody::reduced_mass_matrix; with the Eigen
// right-hand side EigenRhs::mass_matrix, the same matrix), factored by Cholesky.
#pragma once

#include <Eigen/Core>
#include <SimTKsimbody.h>
#include <array>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "eigen_rhs.hpp"
#include "sim_multibody.hpp"

namespace footfall::model {

class CvodeIntegrator {
 public:
  // `initial` must belong to `model`'s system; it is copied. Initial time = initial.getTime().
  CvodeIntegrator(const Multibody& model, const SimTK::State& initial,
                  const IntegratorConfig& config = {});
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  // Integrates to t_next (> time()). Throws IntegrationError on failure (the state then stays
  // at the last successful sample).
  void advance_to(double t_next);
  // The state at the current sample, realized to Velocity (enough for kinematics and contact;
  // realized on the first call after each sample, so runs that only read y() skip Simbody).
  const SimTK::State& state() const;
  // The current sample's y = [q; u] (nq + nu values; no Simbody involved).
  const double* y() const;
  // The same state realized to Acceleration by Simbody's constrained solution, the rotor
  // gears enabled (computed on demand on a copy: for tests cross-checking the routes).
  const SimTK::State& accelerations() const;
  // udot (nu values) at the current sample: the right-hand side's accelerations, evaluated on
  // the sample state itself, so its Position and Velocity stages are shared with state()
  // (the same numbers as rhs(time(), y())). False with the Eigen right-hand side (call rhs()).
  // Throws std::runtime_error when Simbody fails or the result is not finite.
  bool sample_udot(double* udot) const;
  double time() const { return sample_.getTime(); }
  // Torques for the next interval (held until set again).
  void set_joint_torques(const Eigen::VectorXd& tau);
  IntegratorStats stats() const;
  IntegratorStats counters() const;  // stats() without the step diagnostics (no allocation)

  // Internals for the C callbacks.
  int rhs(double t, const double* y, double* ydot);
  int project(const double* y, double* corr, double* err);
  // The Newton matrix's J (column-major, (nq + nu)^2 values) at (t, y).
  int jacobian(double t, const double* y, double* J);
  // False when a mobilizer is not a pin, translation-like or quaternion-Free/Ball one (the
  // difference-quotient Jacobian is then used).
  bool has_jacobian() const { return jacobian_ok_; }
  void on_error(int code, const char* function, const char* msg);

 private:
  void load(SimTK::State& s, double t, const double* y) const;
  void set_gears_enabled(SimTK::State& s, bool enabled) const;  // then realized to Instance
  int finite_derivative(const double* ydot);  // 0, or 1 with rhs_error_ set
  std::unique_ptr<EigenRhs> eigen_;           // IntegratorConfig::Rhs::kEigen
  const Multibody& model_;
  IntegratorConfig config_;
  SimTK::State work_;    // scratch for right-hand-side evaluations
  mutable SimTK::State sample_;  // state at the last sample instant (cache realized lazily)
  mutable SimTK::State constrained_;  // accelerations(): sample_ with the rotor gears enabled
  std::vector<int> quaternion_q_;  // first q index of each quaternion (free bodies)
  int nq_, nu_;
  struct Sundials;
  std::unique_ptr<Sundials> cv_;
  std::string last_error_;  // CVODE's own message
  std::string rhs_error_;
  // Rotor systems: the reduced right-hand side's scratch (rhs() and sample_udot()).
  mutable Multibody::ReducedScratch reduced_;
  // Jacobian function: q index -> u index for the q's with qdot_i = u_j; the quaternions'
  // first u (angular velocity); scratch.
  std::vector<std::pair<int, int>> q_to_u_;
  std::vector<int> quaternion_u_;
  bool jacobian_ok_ = true;
  SimTK::State jac_state_;
  Multibody::ReducedScratch jac_mass_;
  Eigen::MatrixXd D_x_, D_u_, J_x_, J_u_;
  SimTK::Matrix js_;
  // Per sample: its last step's BDF order and the component with the largest weighted local
  // error (IntegratorStats::bdf_order, ::limiting); read-only CVODE getters, so counting them
  // changes no result.
  void count_step_limits();
  std::array<long, 5> bdf_order_{};
  std::vector<long> limiting_;
  bool restart_pending_ = false;  // torques changed since the last restart
  IntegratorStats base_;          // counters accumulated before the last CVodeReInit
};

}  // namespace footfall::model

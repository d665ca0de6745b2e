// The plant's public face, in Eigen types only. Simbody lives behind it (model/src/sim_*):
// Simbody 3.7's headers do not compile as C++20 with GCC 12 (its index types' operator== is
// ambiguous with C++20's reversed candidates), so those files are C++17 and nothing else
// includes Simbody.
//
// RobotModel: built once from a RobotDescription (a Simbody MultibodySystem with gravity,
// joint torques held between samples, optional joint friction and foot contact); const
// afterwards and shareable between runs and threads.
// Plant: one run. Its own state and CVODE integrator (see sim_integrator.hpp) stepping from
// sample to sample with the joint torques held.
// EstimatorTermsEvaluator: the estimator's dynamics terms at a sampled state.
//
// Layout (robot_description.hpp): q = [qw qx qy qz, p_WB (3), joints], u = [w_WB (3, World),
// v_WB (3, World), joint rates]; the quadruped has nq = 19, nu = 18.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "footfall/estimator/dynamics_terms.hpp"
#include "footfall/model/contact.hpp"
#include "footfall/model/rigid_body_terms.hpp"
#include "footfall/model/robot_description.hpp"
#include "footfall/model/sensors.hpp"
#include "footfall/model/terrain.hpp"

namespace footfall::model {

struct ModelOptions {
  double gravity = 9.81;  // [m/s^2], along -z of World
  // Joint friction from the URDF <dynamics>: tau_f = -damping qd - friction tanh(qd / v).
  bool joint_friction = false;
  double friction_velocity = 0.05;  // v [rad/s], smoothing of the dry friction
  // Rotors of the URDF's transmission extension (robot_description.hpp): kExact = each rotor
  // an extra Simbody body on a pin mobilizer on its carrier, its rate held at N x the joint
  // rate by a velocity constraint (u_rotor = N u_joint; see "Rotors" below); kLumped = the
  // rotors' mass properties welded to their carriers ("rotors off"). kArmature is an
  // estimator-only approximation and is refused here. No effect on a URDF without rotors.
  RotorModel rotors = RotorModel::kExact;
  // The motor model of the URDF's <footfall:motor> elements (actuator_torque() below) between
  // the commanded and the applied joint torque. No effect on joints without a motor.
  bool actuator = true;
  // Joint position limits (JointLimit below): the URDF <limit lower upper> of each revolute
  // joint with lower < upper becomes a one-sided spring-damper past the limit; none on
  // continuous joints or lower = upper. joint_limit_scale s multiplies the stiffness (the
  // damping keeps its ratio); 0 turns the limit force off. At s = 1 the limit of a joint with
  // reflected inertia I (its diagonal entry of the reduced M at the zero pose, rotors
  // included) has natural frequency joint_limit_frequency and damping ratio
  // joint_limit_damping_ratio: k = s I (2 pi f)^2 [N m/rad], d = 2 zeta sqrt(k I) [N m s/rad].
  double joint_limit_scale = 1.0;
  double joint_limit_frequency = 50.0;     // f [Hz] at s = 1
  double joint_limit_damping_ratio = 1.0;  // zeta [-]
  double joint_limit_width = 5e-3;         // w [rad], the smoothing band past the limit
};

// Joint limit force (ModelOptions::joint_limit_*). With delta the excursion past the nearer
// limit (q - upper above it, lower - q below it; sigma = +1 / -1) and its rate
// delta_dot = sigma qd, the push-back is
//   f = max(0, s(delta) + d r(delta) delta_dot),  tau = -sigma f  [N m] on the joint,
//   s = k delta^2 / (2 w) for 0 < delta < w,  k (delta - w / 2) beyond,   (C1 spring)
//   r = 3 x^2 - 2 x^3 with x = delta / w for delta < w, 1 beyond          (C1 damping ramp)
// and exactly 0 (no force at all) for lower <= q <= upper. s and r are continuous with their
// slopes, so the force and its Jacobian (dtau/dq = -(s' + d r' delta_dot), dtau/dqd = -d r)
// have no jump at the limit or at the band's end: CVODE's error control sees a smooth
// right-hand side. The max(0, .) keeps the stop from pulling while the joint leaves it faster
// than the spring pushes (a kink in the slope only there, as in a one-sided contact). Static
// deflection under a torque tau pushing past the limit: delta = sqrt(2 w |tau| / k) inside the
// band (|tau| < k w / 2), |tau| / k + w / 2 beyond.
// Why these defaults: CVODE's BDF is implicit, so stiffness is no stability issue, but the
// error control resolves the limit's oscillation: 50 Hz (a 20 ms period, 20 samples, about 80
// of the trot's 0.25 ms internal steps) is resolved without cutting the step, and critical
// damping leaves no bounce to resolve. Cheetah 3 (exact rotors): knee I = 0.095 kg m^2,
// k = 9.4e3 N m/rad, d = 60 N m s/rad, 0.013 rad (0.75 deg) past the limit under 100 N m;
// hip I = 0.24 kg m^2, k = 2.4e4 N m/rad.
struct JointLimit {
  double lower = 0, upper = 0;  // [rad]
  double stiffness = 0;         // k [N m/rad]
  double damping = 0;           // d [N m s/rad]
  double width = 0;             // w [rad]
};
struct JointLimitTorque {
  double tau = 0;      // [N m]
  double dtau_dq = 0;  // [N m/rad]
  double dtau_dqd = 0; // [N m s/rad]
};
JointLimitTorque joint_limit_torque(const JointLimit& limit, double q, double qd);
double joint_limit_energy(const JointLimit& limit, double q);  // integral of s [J]

// Rotors (ModelOptions::rotors = kExact)
// The rotor of joint j (gear ratio N) is a rigid body R on a pin mobilizer on j's parent body,
// turning about its axis by N q_j. The rotors' coordinates are not integrated: they are
// slaved (q_R = N q_j, u_R = N u_j) in every state the plant builds, and Simbody's
// acceleration-level constraint udot_R = N udot_j (a Lagrange multiplier, i.e. the gear's
// tooth force) makes the accelerations those of the constrained system. So the plant's
// q/u layout stays the robot's (rotor coordinates live after it in Simbody's state), and its
// dynamics are those of the reduced Lagrangian T(q, u) = T_ext(q, N q_j; u, N u_j): the
// rotor's spin N^2 I_spin, its gyroscopic and Coriolis coupling with the carrier's rotation
// (the N I_spin (a . w_carrier) cross terms the armature approximation drops), and its mass
// on the carrier. The rigid-body queries below (M, C u, g, energy) are of that reduced system
// (P^T M_ext P etc., P = d u_ext / d u). The integrator's right-hand side solves the same
// reduced equations directly, (P^T M_ext P) udot = P^T (f_applied - C_ext u_ext), with
// M_ext P from O(n) products (for the quadruped 9: the legs are separate branches), which is
// much cheaper than Simbody's 12-multiplier constraint solve; Plant::udot() keeps the
// constraint route, and the tests check the two against each other through the dynamics
// residual, the momentum balance and energy conservation.

// MIT's simulator actuator model (public Cheetah-Software), joint side, for a joint torque
// command tau_cmd [N m] at joint rate qd [rad/s] and gear ratio N:
//   tau_m = tau_cmd / N, i = tau_m / (1.5 K_t), e = 2 K_t N qd (back-EMF),
//   v = clip(i R + e, +-V_max), tau = N clip(1.5 K_t (v - e) / R, +-tau_m_max).
// Below both limits tau = tau_cmd. Joint damping and dry friction are separate (the URDF
// <dynamics> through ModelOptions::joint_friction). In the plant it is evaluated inside the
// right-hand side (continuously in qd), not once per sample: the command is held over the
// sample but the back-EMF follows the joint rate, as on the robot, and the model is a
// continuous (piecewise smooth) function of the state, which BDF handles.
double actuator_torque(const MotorDesc& motor, double gear_ratio, double tau_cmd, double qd);

struct IntegratorConfig {
  // Defaults: the torques jump at every sample (quantized, differenced encoder velocities in
  // the controller), and an atol on u much below the velocity change such a jump causes over
  // one sample makes BDF cut its step several times per sample. atol_u chosen by the trot's
  // trajectory error against a tight reference (tests/scenarios/plant_bench, 3 s trot in
  // place, max over the run; floor = two tight references: trunk 1.5e-4 m, foot 7.4e-5 m):
  //   atol_u 1e-2: 1.31 steps, 1.62 RHS per sample; trunk 1.8e-3 m, foot height 1.5e-3 m
  //   atol_u 3e-3: 1.65 steps, 2.23 RHS;             trunk 8.3e-4 m, foot 8.8e-4 m
  //   atol_u 1e-3: 3.32 steps, 5.53 RHS;             trunk 3.7e-4 m, foot 2.5e-4 m
  // Only 1e-3 meets the trot's 5e-4 m error target, but it costs 2.7x on the stand (27k instead
  // of 10k steps in 10 s) and brings the trot back to the old speed (error-test failures
  // after every torque jump: 1.6k in 3 s), and it moved step_down/event's worst touchdown
  // delay to 68 ms (bound 62; 34 ms at 1e-2). So the default stays 1e-2; runs that need the
  // trajectory accuracy set `integrator: {atol_u: 1e-3}`.
  double rtol = 1e-3;      // relative tolerance [-]
  double atol_q = 1e-5;    // absolute tolerance on q [rad or m]
  double atol_u = 1e-2;    // absolute tolerance on u [rad/s or m/s]
  long max_steps = 20000;  // CVODE steps per sample interval before giving up
  double max_step = 0;     // largest internal step [s]; 0 = no limit
  bool project_quaternion = true;  // keep free-body quaternions on the unit sphere
  // Restart CVODE (CVodeReInit) at every sample. The torques jump there; a BDF history that
  // spans the jump needs ever smaller steps at tight tolerances and can fail its error test
  // repeatedly. Restarting handles the jump exactly, at the cost of a new Jacobian per
  // sample (several times slower): for tight-tolerance reference runs.
  bool restart_at_samples = false;
  // Give CVODE a Jacobian function (sim_integrator.hpp: exact kinematic rows, contact,
  // friction and actuator terms through M^-1) instead of difference quotients of the whole
  // right-hand side (nq + nu = 37 evaluations per Jacobian for the quadruped).
  bool analytic_jacobian = true;
  // Reuse of the Newton matrix's LU: CVODE refactors I - gamma J after at most
  // lsetup_max_steps steps, or when gamma changed by more than the fraction dgamma_lsetup
  // (CVodeSetLSetupFrequency, CVodeSetDeltaGammaMaxLSetup; CVODE's defaults 20 and 0.3), and
  // evaluates a new J after jac_max_steps steps (CVodeSetJacEvalFrequency, default 51).
  long lsetup_max_steps = 20;
  double dgamma_lsetup = 0.3;
  long jac_max_steps = 51;
  // Which code evaluates the right-hand side. kSimbody (default): Simbody realizes a State to
  // Acceleration (with rotors the reduced equations, Multibody::reduced_udot). kEigen: the same
  // model's forward dynamics in Eigen (model/src/eigen_rhs.hpp: CRBA mass matrix, Newton-Euler
  // bias, the plant's contact, friction, actuator and limit forces, Cholesky solve), the same
  // udot to round-off and several times cheaper: for sweeps. Samples are still loaded into a
  // Simbody State, so everything downstream is the same. Floating-base robots with revolute
  // joints only (the plant refuses other models with kEigen at construction).
  enum class Rhs { kSimbody, kEigen };
  Rhs rhs = Rhs::kSimbody;
  void validate() const;   // throws std::invalid_argument naming the field
};

// CVODE failed: the time reached, CVODE's flag name and number, and its message.
class IntegrationError : public std::runtime_error {
 public:
  IntegrationError(double t, int flag, const std::string& message);
  double time() const { return t_; }
  int flag() const { return flag_; }

 private:
  double t_;
  int flag_;
};

struct IntegratorStats {
  // rhs_evals includes those spent on difference-quotient Jacobians (none with
  // IntegratorConfig::analytic_jacobian).
  long steps = 0, rhs_evals = 0, jac_evals = 0, error_test_fails = 0, nonlinear_fails = 0;
  // Where the steps were limited, one count per sample (advance_to), from the sample's last
  // CVODE step: bdf_order[k - 1] counts the samples whose last step had BDF order k
  // (CVodeGetLastOrder); limiting[i] those in which state component i of y = [q; u] had the
  // largest weighted local error estimate |e_i| w_i (CVodeGetEstLocalErrors x
  // CVodeGetErrWeights, w_i = 1 / (rtol |y_i| + atol_i)): the component CVODE's error test
  // binds on, so the one whose dynamics set the step size. limiting is empty before the first
  // sample, else nq + nu long (Plant::state_names() names them).
  std::array<long, 5> bdf_order{};
  std::vector<long> limiting;
  long samples() const {
    long n = 0;
    for (long c : bdf_order) n += c;
    return n;
  }
  // The five counters alone (no step diagnostics, so nothing is allocated): for callers that
  // read them every sample, e.g. the plant FMU's integrator_stats output.
  IntegratorStats& add_counters(const IntegratorStats& o) {
    steps += o.steps;
    rhs_evals += o.rhs_evals;
    jac_evals += o.jac_evals;
    error_test_fails += o.error_test_fails;
    nonlinear_fails += o.nonlinear_fails;
    return *this;
  }
  IntegratorStats& operator+=(const IntegratorStats& o) {
    add_counters(o);
    for (std::size_t k = 0; k < bdf_order.size(); ++k) bdf_order[k] += o.bdf_order[k];
    if (limiting.size() < o.limiting.size()) limiting.resize(o.limiting.size(), 0);
    for (std::size_t i = 0; i < o.limiting.size(); ++i) limiting[i] += o.limiting[i];
    return *this;
  }
};

// The non-zero IntegratorStats::limiting counts by state component (names: Plant::state_names(),
// nq + nu of them), most samples first, ties in state order. Throws std::invalid_argument when
// the sizes differ (an empty limiting gives an empty list).
std::vector<std::pair<std::string, long>> named_step_limits(const IntegratorStats& stats,
                                                            const std::vector<std::string>& names);

class RobotModel {
 public:
  // Contact is added when `terrain` is set (needs a quadruped description, i.e. legs).
  explicit RobotModel(RobotDescription robot, const ModelOptions& options = {},
                      std::shared_ptr<const Terrain> terrain = nullptr,
                      const ContactParams& contact = {});
  ~RobotModel();
  RobotModel(const RobotModel&) = delete;
  RobotModel& operator=(const RobotModel&) = delete;

  const RobotDescription& description() const;
  int nq() const;
  int nu() const;
  int num_joints() const;
  bool has_contact() const;
  bool floating() const { return description().floating(); }
  double gravity() const;  // [m/s^2]

  // q from a trunk pose and joint angles; u from trunk velocities (World) and joint rates.
  // For a fixed-base robot the trunk arguments are ignored.
  Eigen::VectorXd make_q(const Eigen::Quaterniond& quat_WB, const Eigen::Vector3d& p_WB,
                         const Eigen::VectorXd& joints) const;
  Eigen::VectorXd make_u(const Eigen::Vector3d& w_WB, const Eigen::Vector3d& v_WB,
                         const Eigen::VectorXd& joint_rates) const;
  Eigen::VectorXd joint_angles(const Eigen::VectorXd& q) const;
  Eigen::VectorXd joint_rates(const Eigen::VectorXd& u) const;
  // q of a level trunk with every leg at `leg_joints` (abad, hip, knee), raised so that the
  // lowest foot sphere (each leg's, LegDesc::foot_radius, the sphere the contact uses) is
  // `clearance` above `terrain` (quadruped only).
  Eigen::VectorXd standing_q(const Eigen::Vector3d& leg_joints, const Terrain& terrain,
                             double clearance) const;
  // The same with every joint's angle given (num_joints, the model's joint order).
  Eigen::VectorXd standing_q(const Eigen::VectorXd& joints, const Terrain& terrain,
                             double clearance) const;

  // Rigid-body queries at (q[, u]); no contact or joint friction involved.
  Eigen::MatrixXd mass_matrix(const Eigen::VectorXd& q) const;                  // calcM
  // The same M by the integrator's route (the composite-rigid-body algorithm on Simbody's
  // composite body inertias where the tree allows it, sim_mass_matrix.cpp; else calcM), and
  // whether that algorithm applies to this model: for tests cross-checking the two.
  Eigen::MatrixXd integrator_mass_matrix(const Eigen::VectorXd& q) const;
  bool composite_mass_matrix_applies() const;
  Eigen::VectorXd mass_times(const Eigen::VectorXd& q, const Eigen::VectorXd& v) const;
  Eigen::VectorXd bias_force(const Eigen::VectorXd& q, const Eigen::VectorXd& u) const;  // C u
  Eigen::VectorXd gravity_force(const Eigen::VectorXd& q) const;  // g (left-hand side)
  Eigen::MatrixXd foot_jacobian(const Eigen::VectorXd& q, int leg) const;  // 3 x nu, World
  // Jacobian of the point of leg's knee body that is at p_WP (World) in configuration q.
  Eigen::MatrixXd point_jacobian(const Eigen::VectorXd& q, int leg,
                                 const Eigen::Vector3d& p_WP) const;
  Eigen::Vector3d foot_position(const Eigen::VectorXd& q, int leg) const;  // p_WF
  Eigen::Vector3d com_position(const Eigen::VectorXd& q) const;            // p_WCom
  double total_mass() const { return description().total_mass(); }
  // Kinetic + gravitational (+ contact spring, + joint limit spring) energy at (q, u) [J].
  double energy(const Eigen::VectorXd& q, const Eigen::VectorXd& u) const;
  // Revolute joint k's limit force parameters (ModelOptions::joint_limit_*); nullptr when the
  // joint has none (continuous, lower = upper, or joint_limit_scale = 0).
  const JointLimit* joint_limit(int k) const;

  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

// A saved plant state (Plant::save / Plant::restore), like MuJoCo's mj_getState / mj_setState
// and what FMI's Get/SetFMUState need; copyable, opaque.
//
// What is saved, and why it is a history and not a vector: the next samples of a plant depend
// on its q, u and held torques AND on CVODE's multistep history (Nordsieck array, step size
// and order, error weights, the age of the Jacobian and of its LU), which SUNDIALS' public API
// can neither read nor set. So a snapshot holds the plant's start (q0, u0, t0, the integrator
// configuration) and every (torques, t_next) it advanced with since, and restore() builds a
// fresh integrator at the start and replays them: the same CVODE calls in the same order.
// Guarantee ("bit-identical after restore"): after restore(S), the plant's time, q, u, held
// torques and stats() equal, bit for bit, those of the plant S was saved from at the moment
// of saving, and for the same later set_joint_torques / advance_to calls every later sample
// (q, u, accelerations, contacts, stats) equals the one that plant produced or would produce.
// Queries between samples (udot(), contacts(), true_sample(), ...) do not enter the history
// and do not change it (tests/model/plant_snapshot_test.cpp checks both rhs routes).
// Cost: restore replays the simulated time since the start (the plant's share of the CPU time
// the run took to get there); memory (num_joints + 2) doubles per sample, kept only after
// enable_snapshots(). With IntegratorConfig::restart_at_samples CVODE restarts at every sample
// whose torques were set, so there the history starts anew at the last such sample (one sample
// long when torques are set at every sample, as in the loop: restore is then O(1)).
// A snapshot refers to the RobotModel it was saved from and must not outlive it.
class PlantSnapshot {
 public:
  double time() const { return t_; }
  std::size_t samples() const;  // advance_to calls replayed by a restore

  // The snapshot as bytes (byte_stream.hpp: this build's in-memory representation, for FMU
  // states) and back. from_bytes checks the sizes against `model` (joint count, nq, nu), the
  // history's length and stride, finiteness and the integrator configuration (validate()),
  // and throws std::invalid_argument naming what is wrong; the snapshot it returns is tied to
  // `model`. to_bytes of an empty snapshot throws std::logic_error.
  std::vector<std::uint8_t> to_bytes() const;
  static PlantSnapshot from_bytes(const RobotModel& model, const std::uint8_t* data,
                                  std::size_t size);

 private:
  friend class Plant;
  const RobotModel* model_ = nullptr;
  int num_joints_ = 0;  // the history's stride is num_joints_ + 2
  IntegratorConfig config_;
  Eigen::VectorXd q0_, u0_, tau_;  // start state; torques held at the save
  double t0_ = 0, t_ = 0;
  bool torques_pending_ = false;  // set_joint_torques after the last advance
  IntegratorStats start_stats_;   // the plant's stats() at the start
  // Per advance: 1 if torques were set since the previous advance (else 0), the torques then
  // held (num_joints), t_next.
  std::vector<double> history_;
};

class Plant {
 public:
  Plant(const RobotModel& model, const Eigen::VectorXd& q0, const Eigen::VectorXd& u0,
        const IntegratorConfig& config = {}, double t0 = 0.0);
  ~Plant();
  Plant(const Plant&) = delete;
  Plant& operator=(const Plant&) = delete;

  // Torques (num_joints, q/u order) held from now until set again. NaN/inf throws.
  void set_joint_torques(const Eigen::VectorXd& tau);
  // Integrates to t_next > time(). Throws IntegrationError; the plant then stays at the last
  // sample.
  void advance_to(double t_next);

  double time() const;
  const Eigen::VectorXd& q() const { return q_; }
  const Eigen::VectorXd& u() const { return u_; }
  // Generalized accelerations at the current sample with the current torques (computed on
  // demand: the integrator's right-hand side, i.e. the reduced equations with rotors,
  // evaluated on the sample state, whose kinematics contacts() and foot_positions() share).
  Eigen::VectorXd udot() const;
  // The same from Simbody's own constrained solution (realize to Acceleration: with rotors its
  // 12 gear multipliers, several times the cost); for tests cross-checking the two routes.
  Eigen::VectorXd udot_constrained() const;
  const Eigen::VectorXd& joint_torques() const { return tau_; }  // the commands
  // The torque the actuators apply at the current sample: actuator_torque() of the command at
  // the current joint rates for joints with a motor (ModelOptions::actuator), the command
  // otherwise; joint friction not included.
  Eigen::VectorXd applied_joint_torques() const;
  Eigen::Quaterniond quat_WB() const;
  Eigen::Vector3d p_WB() const { return q_.segment<3>(4); }
  Eigen::Vector3d w_WB() const { return u_.head<3>(); }
  Eigen::Vector3d v_WB() const { return u_.segment<3>(3); }
  // Ground truth per foot at the current sample (the "force plate"); requires contact.
  std::array<FootContact, kNumLegs> contacts() const;
  // The current sample as the sensors see it (t, trunk pose and velocities, joint angles and
  // rates, and the torques held over the interval that ended here).
  TrueSample true_sample() const;
  // Foot point positions in World at the current sample.
  std::array<Eigen::Vector3d, kNumLegs> foot_positions() const;
  IntegratorStats stats() const;
  // stats() without the step diagnostics (bdf_order zero, limiting empty): no allocation.
  IntegratorStats counters() const;
  // Names of the integrator's state components y = [q; u] (nq + nu; IntegratorStats::limiting):
  // "trunk qw" .. "trunk qz", "trunk x" .. "trunk z" (q of the free base: quaternion, position
  // in World), "trunk wx" .. "trunk wz", "trunk vx" .. "trunk vz" (its u: angular, linear
  // velocity in World), "<joint> angle" and "<joint> rate" for each revolute joint (URDF name).
  std::vector<std::string> state_names() const;
  const RobotModel& model() const { return model_; }

  // Snapshots (PlantSnapshot above). enable_snapshots() must come before the first advance_to
  // (std::logic_error otherwise): the plant then keeps its history. save() throws
  // std::logic_error when snapshots are not enabled or after an advance_to that failed (CVODE's
  // history then holds the failed attempt, which no replay reproduces). restore() takes a
  // snapshot of this plant's model (std::invalid_argument otherwise), also one saved from
  // another Plant or later than the current time (a rollback or a jump forward); the plant takes
  // the snapshot's integrator configuration and keeps snapshots enabled. If the replay throws,
  // the plant is unchanged.
  void enable_snapshots();
  // Doubles of history kept for snapshots ((num_joints + 2) per advance_to; 0 without
  // enable_snapshots()).
  std::size_t snapshot_history_size() const { return history_.size(); }
  PlantSnapshot save() const;
  void restore(const PlantSnapshot& snapshot);
  // The integrator's view at y = [q; u] (nq + nu) with the held torques, for tests: the
  // right-hand side [qdot; udot] and the Jacobian function's J (sim_integrator.hpp; throws
  // std::logic_error when the model has none). Use a y near the current sample.
  Eigen::VectorXd state_derivative(const Eigen::VectorXd& y) const;
  Eigen::MatrixXd newton_jacobian(const Eigen::VectorXd& y) const;

 private:
  void pull();
  struct Impl;
  static std::unique_ptr<Impl> make_impl(const RobotModel& model, const Eigen::VectorXd& q0,
                                         const Eigen::VectorXd& u0,
                                         const IntegratorConfig& config, double t0);
  const RobotModel& model_;
  std::unique_ptr<Impl> impl_;
  Eigen::VectorXd q_, u_, tau_;
  // Snapshot history (PlantSnapshot): the start and, when enabled, every advance.
  IntegratorConfig config_;
  Eigen::VectorXd q0_, u0_;
  double t0_ = 0;
  IntegratorStats start_stats_, stats_base_;  // stats at the start; added to the integrator's
  bool keep_history_ = false, failed_ = false, advanced_ = false;
  std::vector<double> history_;
};

// The estimator's dynamics terms on `model`'s description (rigid_body_terms.hpp: Eigen
// recursive Newton-Euler, cross-checked against this model's Simbody routes in the tests).
class EstimatorTermsEvaluator {
 public:
  explicit EstimatorTermsEvaluator(const RobotModel& model,
                                   RotorModel rotors = RotorModel::kArmature)
      : terms_(model.description(), model.gravity(), rotors) {}
  // q (nq), u (nu) in the model's layout; tau: the joint torques for S^T tau. No allocation
  // after the first call.
  void compute(const Eigen::VectorXd& q, const Eigen::VectorXd& u, const Eigen::VectorXd& tau,
               estimator::DynamicsTerms& out) {
    terms_.compute(q, u, tau, out);
  }

 private:
  RigidBodyTerms terms_;
};

}  // namespace footfall::model

// Penalty foot contact between foot spheres and a height-field Terrain: the pure per-foot force
// law and its result (also the "force plate" ground truth). Eigen only and C++17-clean: the
// Simbody force element that applies this law (FootContactForce, FootContactElement,
// add_foot_contact) lives in model/src/sim_contact.hpp, because Simbody 3.7's headers only
// compile as C++17 (see plant.hpp).
//
// Geometry (tangent-plane approximation). For a foot sphere with centre S (p_WS) and radius r,
// the terrain is replaced by its tangent plane at the point directly below S, i.e. at
// (x_S, y_S, h(x_S, y_S)) with upward unit normal n = terrain.normal(x_S, y_S). Then
//   signed distance   g = (z_S - h) * n_z - r        (sphere surface to that plane, < 0 inside)
//   penetration       d = max(0, -g)
//   contact point     p_WC = p_WS - (z_S - h) * n_z * n (projection of S onto the plane)
// This is exact for flat and sloped ground. On curved ground it misses the true closest point
// by about curvature * (r * slope)^2 / 2 in d (micrometres on rough ground whose correlation
// length is >> r); at a smoothed step the foot feels the riser only once its centre is over
// the smoothing band (the sphere's front may overlap the riser by up to r before). There is no
// search for a farther closest point, so d and n are as smooth as the terrain (C2 terrain:
// continuous force Jacobian away from touchdown and the no-pull clip).
// Footprint cap: the tangent plane of a steep, short riser (a smoothed step edge, peak slope
// 9.4 for a 10 cm step over 2 cm) reaches far above the real ground; unbounded, it made a
// 10 cm step behave as a 24 cm wall. So g is also bounded below by z_S - r - h_max, with
// h_max the highest terrain at the centre and at (x_S +- r, y_S), (x_S, y_S +- r). On a plane
// this bound is never the tighter one near contact ((1 - sin a)/cos a <= 1), so flat and
// sloped ground stay exact; where it governs (a foot passing over an edge), d is continuous
// and the force keeps the plane's normal.
//
// Force law (on the foot, World frame):
//   d_dot = -n . v_WC                                   penetration rate [m/s]
//   f_n   = max(0, k d (1 + c d_dot))                   Hunt-Crossley-like, linear spring: never
//   pulls f_t   = -mu f_n v_t / sqrt(|v_t|^2 + v_eps^2)       regularized Coulomb, |f_t| < mu f_n
//   f_W   = f_n n + f_t
// with v_WC = v_WS + w_WB x (p_WC - p_WS) the velocity of the foot body's material point at C
// and v_t its part tangent to the plane (the slip). Using the contact point (not the centre)
// makes a foot that rolls on its sphere feel no friction, as a rigid rolling sphere should.
// The force is applied at p_WC, so friction also exerts its moment on the foot body.
// Potential energy 0.5 k d^2 per foot; on flat or sloped ground the spring part is exactly its
// negative gradient, and the damping and friction only dissipate, so total energy can only fall.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "footfall/model/terrain.hpp"

namespace footfall::model {

// Defaults are for a ~45 kg quadruped (Cheetah 3) with 2 cm rubber foot spheres on hard ground.
struct ContactParams {
  // k [N/m]. Static penetration m g / (4 k) = 1.1 mm standing on four feet, 2.2 mm on two;
  // about 5-7 mm at trotting peaks (2-3 m g on two feet), well inside the 2 cm sphere.
  double stiffness = 1.0e5;
  // c [s/m], Hunt-Crossley dissipation. With the linear spring the damping ratio at rest is
  // c g sqrt(m_foot / k) / 2 and the settling rate c g / 2 = 9.8 1/s (independent of m and k);
  // a 1 m/s touchdown is nearly inelastic, as for a rubber foot on a leg.
  double dissipation = 2.0;
  // mu [-]: rubber on dry concrete is about 0.8, above the 0.4-0.6 that balance controllers
  // assume, so the controller's friction cone stays conservative.
  double friction_coefficient = 0.8;
  // v_eps [m/s]. The friction's slope at zero slip, mu f_n / v_eps, is the plant's stiffest
  // term (it sets the Newton matrix's largest entries), so v_eps trades integrator speed against
  // creep: a foot carrying a tangential load of a fraction u of mu f_n creeps at
  // v_eps u / sqrt(1 - u^2), e.g. 1 mm/s at u = 0.05 for 0.02 m/s; a 10 degree slope
  // (u = 0.22 at mu = 0.8) creeps at 4.5 mm/s. In the stand scenario (CVODE BDF, rtol 1e-3)
  // the step count barely changed over v_eps = 0.005 .. 0.1, and the trunk moved 0.5 mm in
  // the last 3 s of 6 at 0.02.
  double slip_velocity = 0.02;
  // r [m], foot sphere radius.
  double foot_radius = 0.02;

  // Throws std::invalid_argument naming the first bad field (all must be finite; k > 0,
  // c >= 0, mu >= 0, v_eps > 0, r > 0).
  void validate() const;
};

// Contact state of one foot. All vectors in World; force on the foot (the ground gets -f_W).
struct FootContact {
  bool in_contact = false;        // d > 0 (geometric overlap; f_n may still be 0 while
                                  // separating faster than 1 / c)
  double penetration = 0.0;       // d >= 0 [m]
  double signed_distance = 0.0;   // g [m]: foot clearance above the tangent plane, -d inside
  double penetration_rate = 0.0;  // d_dot [m/s] (> 0 approaching)
  double normal_force = 0.0;      // f_n >= 0 [N]
  Eigen::Vector3d f_W = Eigen::Vector3d::Zero();       // total contact force on the foot [N]
  Eigen::Vector3d p_WC = Eigen::Vector3d::Zero();      // contact point (on the tangent plane) [m]
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();   // terrain normal n used [-]
  Eigen::Vector3d v_slip_W = Eigen::Vector3d::Zero();  // tangential velocity at C, v_t [m/s]
};

// The force law above, for one foot sphere. p_WS, v_WS: sphere centre position and velocity;
// w_WB: angular velocity of the body carrying the sphere (zero for a point foot or when
// rolling is to be ignored). Pure and thread-safe; params are not re-validated here.
FootContact compute_foot_contact(const Terrain& terrain, const Eigen::Vector3d& p_WS,
                                 const Eigen::Vector3d& v_WS, const Eigen::Vector3d& w_WB,
                                 const ContactParams& params);
FootContact compute_foot_contact(const Terrain& terrain, const Eigen::Vector3d& p_WS,
                                 const Eigen::Vector3d& v_WS, const ContactParams& params);

// Derivatives of f_W (the law above) with respect to the sphere centre's position and
// velocity, for the integrator's Newton matrix: K_p = d f_W / d p_WS, K_v = d f_W / d v_WS
// [N/m, N s/m]. Exact for the law on a plane with the rotation term w_WB x r_SC held fixed;
// on curved ground the normal's change along the terrain is dropped (curvature * d, small
// beside the spring), and where the footprint cap governs the gap's gradient is e_z. With
//   f_n = k d (1 + c d_dot),  d_dot = -n . v,  v_t = T v (T = I - n n^T),  s = |v_t|_eps:
//   grad_p f_n = -k (1 + c d_dot) e,  grad_v f_n = -k c d n   (e = the gap's gradient)
//   d f_t = -mu [ v_t/s (d f_n) + f_n (I/s - v_t v_t^T / s^3) T dv ]
// Both are zero out of contact and where the no-pull clip holds f_n at 0. Returns in_contact.
bool foot_contact_derivatives(const Terrain& terrain, const Eigen::Vector3d& p_WS,
                              const Eigen::Vector3d& v_WS, const Eigen::Vector3d& w_WB,
                              const ContactParams& params, Eigen::Matrix3d& K_p,
                              Eigen::Matrix3d& K_v);

// Signed distance g of the sphere surface from the terrain's tangent plane below its centre
// (the geometry above; Position-only, used for the potential energy) [m].
double foot_signed_distance(const Terrain& terrain, const Eigen::Vector3d& p_WS, double radius);

// Spring energy stored at penetration d >= 0 [J].
inline double contact_potential_energy(double penetration, const ContactParams& params) {
  return 0.5 * params.stiffness * penetration * penetration;
}

// ---------------------------------------------------------------------------------------------
// Test and calibration harness: one rigid ball (solid sphere of radius params.foot_radius,
// centre = body origin) on `terrain`, pushed only by gravity and this contact law through the
// Simbody force element (model/src/sim_contact.hpp, the same one the robot uses), integrated by
// Simbody's RungeKuttaMersonIntegrator in a TimeStepper (explicit: CPodesIntegrator is unusable
// in this binary: the link-order trap in model/CMakeLists.txt). Lets tests check the element in a
// real multibody system without including Simbody, which only model/src/sim_*.cpp may do.
struct BallRunConfig {
  double mass = 1.0;       // [kg], > 0
  double gravity = 9.81;   // [m/s^2] along -z of World, >= 0
  bool can_rotate = true;  // true: MobilizedBody::Free (6 dof, can roll);
                           // false: MobilizedBody::Translation (3 dof, slides only)
  Eigen::Vector3d p_WS0 = Eigen::Vector3d(0.0, 0.0, 0.1);  // initial centre position [m]
  Eigen::Vector3d v_WS0 = Eigen::Vector3d::Zero();         // initial centre velocity [m/s]
  Eigen::Vector3d w_WB0 = Eigen::Vector3d::Zero();         // initial angular velocity [rad/s]
  double duration = 1.0;                                   // [s], > 0
  double sample_interval = 0.01;                           // [s], > 0
  double accuracy = 1e-8;                                  // integrator accuracy (relative), > 0
  void validate() const;  // throws std::invalid_argument naming the field
};

struct BallSample {
  double t = 0.0;                                  // [s]
  Eigen::Vector3d p_WS = Eigen::Vector3d::Zero();  // centre position [m]
  Eigen::Vector3d v_WS = Eigen::Vector3d::Zero();  // centre velocity [m/s]
  Eigen::Vector3d w_WB = Eigen::Vector3d::Zero();  // angular velocity [rad/s]
  double energy = 0.0;  // kinetic + gravity + contact spring (MultibodySystem::calcEnergy) [J]
  FootContact contact;  // the element's ground-truth query at this sample
  // What the element's calcForce applied to the ball: force and moment about the centre [N, Nm].
  Eigen::Vector3d applied_force_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d applied_moment_W = Eigen::Vector3d::Zero();
};

// Samples at t = 0, sample_interval, ... up to duration (inclusive when it divides evenly).
std::vector<BallSample> simulate_ball_on_terrain(std::shared_ptr<const Terrain> terrain,
                                                 const ContactParams& params,
                                                 const BallRunConfig& config);

}  // namespace footfall::model

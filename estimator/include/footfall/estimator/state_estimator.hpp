// Trunk state estimator: a linear Kalman filter over the trunk position and velocity, the
// four foot positions and the accelerometer bias, driven by the IMU and corrected by leg
// kinematics, each leg weighted by footfall's own contact estimate (the structure of the
// Cheetah 3 state estimator in MIT's public Cheetah-Software, plus the bias states). Eigen only;
// no allocation in update().
//
// Frames and units. W: World, z up, gravity g_W = (0, 0, -g). B: the trunk body; its origin is
// the point p_WB the plant reports and where the IMU is assumed to sit (no lever-arm terms).
// F_i: leg i's foot point (the centre of its foot sphere, as in DynamicsTerms::p_WF). SI units.
//
// State (21):  x = [p_WB (3) [m], v_WB (3) [m/s], p_WF_0 .. p_WF_3 (4 x 3) [m], all World;
//                   b_B (3) [m/s^2], the accelerometer's bias in trunk axes]
// (the Cheetah 3 filter has the first 18; the bias states are ours, optional: with
// estimate_accel_bias = false they keep zero variance and b_B = 0, i.e. the 18-state filter).
//
// Inputs at sample k (time t_k), all measured (StateEstimatorInput):
//   quat_WB         IMU attitude: the rotation R_WB as a unit quaternion
//   f_B             accelerometer: specific force R_WB^T (a_WB - g_W) in trunk axes [m/s^2]
//   r_i             p_WF_i - p_WB in World axes from the encoders: R_WB p_BF_i(q) [m]
//   rdot_i          its rate: J_i qdot_i + w_W x r_i, with J_i the World-frame 3x3 foot
//                   Jacobian over leg i's joint rates and w_W = R_WB w_B (gyro) [m/s]
//   u_i             the velocity foot point i has while its foot is in contact, World [m/s]:
//                   0 for a point foot; for a foot sphere of radius rho rolling without
//                   slipping on ground of normal n, omega_K x (rho n) (omega_K: the foot
//                   body's angular velocity; the sphere centre moves, its contact point not)
//   c_i in [0, 1]   trust in leg i's contact: the contact estimator's fused P(c) of the
//                   previous tick (not the gait schedule, not ground truth)
// leg_kinematics() fills r_i, rdot_i from DynamicsTerms (its p_WF, J_leg) at the same sample.
//
// Prediction from t_{k-1} to t_k, h = m dt (m = 1; m > 1 bridges refused samples):
//   a_j  = R_WB,j (f_B,j - b_B) + g_W   (j = k-1, k: World acceleration of the trunk origin,
//                                         both with the current bias estimate)
//   p_WB += h v_WB + h^2 (2 a_{k-1} + a_k) / 6
//   v_WB += h (a_{k-1} + a_k) / 2
//   p_WF_i += h c_i u_i (a foot in contact moves at u_i; in swing the kinematics rows rule)
//   b_B unchanged
// i.e. the exact motion under an acceleration linear in time between the two samples (so also
// exact for a constant one). Transition F = I except F_pv = h I, F_pb = -h^2 (2 R_{k-1} + R_k)
// / 6, F_vb = -h (R_{k-1} + R_k) / 2. Process noise Q (ours):
//   (p_WB, v_WB), per axis: q_a [h^3/3, h^2/2; h^2/2, h] + diag(sigma_p^2 h, 0),
//                 q_a = accel_noise_std^2 dt (white acceleration of per-sample std
//                 accel_noise_std, as a density [m^2/s^3])
//   p_WF_i:       sigma_f(c_i)^2 h I3 (a random walk: tiny for a foot in contact, huge in swing)
//   b_B:          accel_bias_noise_std^2 h I3 (a slow random walk)
//
// Measurement at t_k, per leg i (linear in x: y = H x + n with constant H):
//   kinematics   y = r_i          = p_WF_i - p_WB      R = kinematic_position_std^2 I3
//                (no row sees b_B: it is observed through the prediction, i.e. as the
//                acceleration that makes the IMU agree with the stance-foot kinematics)
//   velocity     y = u_i - rdot_i = v_WB               R = sigma_v(c_i)^2 I3
//                (a foot in contact: v_WF = v_WB + rdot_i = u_i)
//   height       y = foot_height + rho_i = e_z^T p_WF_i  R = sigma_z(c_i)^2  (optional)
//                (flat ground: a stance foot's contact point is foot_height above World
//                z = 0, and its foot point p_WF_i, where the leg kinematics end, is rho_i
//                above that: the foot sphere's radius, per leg; the Cheetah 3 filter uses the
//                same row with point feet)
// The kinematic position row is NOT contact-weighted (as in the Cheetah 3 filter): a swing
// foot's state must follow its kinematics so that it touches down where the leg is; its huge
// process noise alone keeps it from pulling the trunk (its innovation goes into the foot).
// Update (Joseph form, symmetric by construction; symmetrized against round-off):
//   S = H P- H^T + R,  K = P- H^T S^-1,  x = x- + K (y - H x-),
//   P = (I - K H) P- (I - K H)^T + K R K^T.
//
// Contact weighting (ours): with s_st the stance and s_sw the swing standard deviation of a
// contact-weighted noise (sigma_f, sigma_v, sigma_z), trust c gives the geometric blend
//   sigma(c) = s_st^c s_sw^(1 - c)      (log-linear in the variance)
// so c = 1 is full stance trust, c = 0 swing, and the trust changes smoothly with P(c): a
// linear blend of variances, c s_st^2 + (1 - c) s_sw^2, would make any c < 0.99 practically
// untrusted, and a linear blend of information would still trust a foot half at c = 0.5.
//
// Observability: nothing measures the horizontal position absolutely, so x, y of p_WB move
// together with the feet (a random walk of the common mode, growing with the stance feet's
// process noise); z is observable only through the height rows; v_WB is observable through the
// kinematics of stance feet (rows 2) and the kinematic positions of pinned feet (rows 1);
// b_B once v_WB is (all three axes, the attitude being measured). Without the bias states an
// accelerometer bias b leaves a steady velocity error of about b times the velocity
// correction's time constant (measured in the paper trot with accel_bias_states: false: a
// mean x-velocity error of 1.6 cm/s for seed 1's bias draw of 3.4e-2 m/s^2; 0.3 cm/s with).
//
// Numbers from MIT's public Cheetah 3 / Mini Cheetah code (facts, for comparison; their
// filter is tuned in covariances per 1 ms tick, not in densities): P0 = 100 I;
// Q per tick: trunk position 0.02 dt / 20 = 1e-6 m^2, trunk velocity 0.02 dt 9.8 / 20 =
// 9.8e-6 m^2/s^2, foot 0.002 dt = 2e-6 m^2; R: kinematic position 0.001 m^2, velocity
// 0.1 m^2/s^2, foot height 0.001 m^2; a leg's trust (from the contact phase, ramping over the
// first and last 20 % of stance) scales the foot process noise, the velocity and the height
// variances by 1 + 100 (1 - trust); their prediction is p += dt v, v += dt a (no dt^2 term).
// Every default below is ours (reasons at each).
//
// Bad input: a NaN or inf in the input, or a time not after the last accepted sample, refuses
// the sample (status says so; state and outputs stay at the last accepted sample). The next
// accepted sample predicts over the whole gap (m = round((t - t_last) / dt) intervals, the
// acceleration interpolated between the last accepted and the new sample).
//
// Determinism: plain arithmetic, no randomness; equal inputs give bit-identical outputs.
// serialize()/deserialize() (state_io.hpp) restore the state bit-identically.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "footfall/estimator/dynamics_terms.hpp"
#include "footfall/estimator/state_io.hpp"

namespace footfall::estimator {

struct StateEstimatorParams {
  double dt = 1e-3;      // sample period [s], (0, 1]
  double gravity = 9.81; // [m/s^2], (0, 100]

  // Process noise.
  // White acceleration, per-sample std [m/s^2], [0, 1e3]. Covers the accelerometer's noise
  // (0.05 m/s^2 in the sensor model), the attitude error times g (1e-3 rad x 9.81), and what
  // the linear interpolation between 1 kHz samples misses at foot impacts; 0.5 is ours.
  double accel_noise_std = 0.5;
  // Extra random walk of the trunk position [m/sqrt(s)], [0, 1e3]; ours, small.
  double position_noise_std = 1e-3;
  // Foot random walk in stance / swing [m/sqrt(s)], (0, 1e3]. Stance: the foot sphere rolls
  // (a 2 cm radius turning 0.5 rad moves its centre 1 cm) and the contact is compliant: 1 cm
  // over 1 s. Swing: 10 m/sqrt(s) (0.3 m per 1 ms tick), i.e. free. Ours.
  double foot_stance_noise_std = 0.01;
  double foot_swing_noise_std = 10.0;
  // Accelerometer bias states: on/off; random walk [m/s^2/sqrt(s)], [0, 1e3] (1e-3: a bias
  // that wanders by 1e-3 m/s^2 in 1 s, far slower than the 0.1 s the kinematics need to see
  // it); initial std [m/s^2], (0, 1e3] (0.1: five times the sensor model's 0.02). Ours.
  bool estimate_accel_bias = true;
  double accel_bias_noise_std = 1e-3;
  double initial_accel_bias_std = 0.1;

  // Measurement noise.
  // r_i [m], (0, 1]: encoder counts (2e-4 rad x 0.7 m = 0.14 mm) and attitude noise
  // (1e-3 rad x 0.5 m) plus margin; ours.
  double kinematic_position_std = 2e-3;
  // -rdot_i in stance / swing [m/s], (0, 1e4]. Stance: differenced encoders quantize qdot to
  // 0.2 rad/s steps (std ~0.08 rad/s) on a 0.3-0.7 m lever, plus the foot's rolling; ours.
  double kinematic_velocity_stance_std = 0.1;
  double kinematic_velocity_swing_std = 10.0;
  // Foot-height rows: a stance foot's contact point is foot_height [m] above World z = 0
  // (its foot point is StateEstimatorInput::foot_radius higher).
  bool use_foot_height = true;
  double foot_height = 0.0;             // [m], |.| <= 100
  double foot_height_stance_std = 5e-3; // [m], (0, 1e4]; ours
  double foot_height_swing_std = 10.0;  // [m], (0, 1e4]; ours

  // Initial state standard deviations (diagonal P0), (0, 1e3]. The initial state is
  // StateEstimator::reset()'s p_WB, v_WB; the feet start at p_WB + r_i of the first sample.
  double initial_position_std = 1.0;   // [m]
  double initial_velocity_std = 1.0;   // [m/s]
  double initial_foot_std = 1.0;       // [m]
};

// Throws std::invalid_argument naming the parameter and the value if out of range.
void validate(const StateEstimatorParams& params);

// Four zero vectors (Eigen's default constructor leaves a vector uninitialized).
inline std::array<Eigen::Vector3d, kNumLegs> zero_leg_vectors() {
  std::array<Eigen::Vector3d, kNumLegs> v;
  for (auto& x : v) x.setZero();
  return v;
}

// One sample's sensor values (plain data; an FMU can map its inputs onto it directly).
struct StateEstimatorInput {
  double t_s = 0.0;                                          // sample time [s]
  Eigen::Quaterniond quat_WB = Eigen::Quaterniond::Identity();  // IMU attitude (normalized on use)
  Eigen::Vector3d w_B = Eigen::Vector3d::Zero();             // gyro, trunk axes [rad/s]
  Eigen::Vector3d f_B = Eigen::Vector3d::Zero();             // accelerometer, trunk axes [m/s^2]
  std::array<Eigen::Vector3d, kNumLegs> r_W = zero_leg_vectors();   // p_WF_i - p_WB, World [m]
  std::array<Eigen::Vector3d, kNumLegs> rdot_W = zero_leg_vectors();      // d/dt r_W [m/s]
  std::array<Eigen::Vector3d, kNumLegs> u_stance_W = zero_leg_vectors();  // u_i (0: point feet)
  std::array<double, kNumLegs> foot_radius{};  // rho_i: foot point above contact [m] (0: point feet)
  std::array<double, kNumLegs> contact{};                    // trust c_i; clamped to [0, 1]
};

// r_W[i] = dyn.p_WF[i] - p_WB_used and rdot_W[i] = dyn.J_leg[i] qd_i + w_W x r_W[i], where
// p_WB_used is the trunk position the terms were computed at (foot positions relative to it
// do not depend on it), w_W the trunk angular velocity in World and qd the 12 joint rates
// (leg-major, leg_dof_start order). Sets only r_W and rdot_W.
void leg_kinematics(const DynamicsTerms& dyn, const Eigen::Vector3d& p_WB_used,
                    const Eigen::Vector3d& w_W, const Eigen::Matrix<double, 12, 1>& qd,
                    StateEstimatorInput& in);

enum class StateEstimatorStatus : int {
  kOk = 0,
  kRejectedNonFinite = 1,  // NaN/inf in the input
  kRejectedTime = 2,       // time not after the last accepted sample
  kRejectedNumeric = 3,    // the innovation covariance was not positive definite
};
std::string_view state_estimator_status_name(StateEstimatorStatus status);

struct StateEstimatorOutput {
  StateEstimatorStatus status = StateEstimatorStatus::kOk;  // of the latest update() call
  double time_s = 0.0;                                      // last accepted sample [s]
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();           // [m]
  Eigen::Vector3d v_WB = Eigen::Vector3d::Zero();           // [m/s]
  std::array<Eigen::Vector3d, kNumLegs> p_WF = zero_leg_vectors();  // [m]
  Eigen::Vector3d p_WB_std = Eigen::Vector3d::Zero();       // sqrt(diag P) [m]
  Eigen::Vector3d v_WB_std = Eigen::Vector3d::Zero();       // [m/s]
  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();            // acceleration used, World [m/s^2]
  Eigen::Vector3d accel_bias_B = Eigen::Vector3d::Zero();   // b_B estimate [m/s^2]
  std::array<double, kNumLegs> contact{};                   // the clamped trusts used
  int gap_intervals = 0;   // m of the last accepted prediction (0 on the first sample)
  std::uint64_t accepted = 0;
  std::uint64_t rejected = 0;
};

class StateEstimator {
 public:
  static constexpr int kBiasIndex = 6 + 3 * kNumLegs;   // 18
  static constexpr int kStateSize = kBiasIndex + 3;      // 21
  static constexpr int kRowsPerLeg = 7;                 // 3 position, 3 velocity, 1 height
  static constexpr int kMaxRows = kRowsPerLeg * kNumLegs;  // 28
  using StateVector = Eigen::Matrix<double, kStateSize, 1>;
  using StateMatrix = Eigen::Matrix<double, kStateSize, kStateSize>;

  explicit StateEstimator(const StateEstimatorParams& params = {});

  // One sample. The first accepted sample after construction or reset() initializes the feet
  // at p_WB + r_i and applies the measurement update (no prediction). Returns output().
  const StateEstimatorOutput& update(const StateEstimatorInput& in);

  // Back to the state right after construction, with the initial trunk state p_WB, v_WB and
  // the diagonal P0 of the params.
  void reset(const Eigen::Vector3d& p_WB = Eigen::Vector3d::Zero(),
             const Eigen::Vector3d& v_WB = Eigen::Vector3d::Zero());

  const StateEstimatorOutput& output() const { return out_; }
  const StateEstimatorParams& params() const { return params_; }
  const StateVector& state() const { return x_; }
  const StateMatrix& covariance() const { return P_; }
  bool initialized() const { return initialized_; }

  // sigma(c) = stance^c swing^(1 - c) (see the header), c clamped to [0, 1].
  static double blend_std(double stance_std, double swing_std, double c);

  // Full mutable state as doubles (state_io.hpp); deserialize() into a filter with the same
  // parameters restores it bit-identically. Throws std::invalid_argument on a snapshot of a
  // different format or size, or one taken with other parameters.
  std::vector<double> serialize() const;
  void deserialize(std::span<const double> state);
  void save_state(StateWriter& out) const;
  void load_state(StateReader& in);

 private:
  static bool all_finite(const StateEstimatorInput& in);
  Eigen::Vector3d world_acceleration(const Eigen::Matrix3d& R_WB,
                                     const Eigen::Vector3d& f_B) const;
  void initialize_feet(const StateEstimatorInput& in);
  void predict(const StateEstimatorInput& in, const Eigen::Matrix3d& R_WB, int intervals);
  bool correct(const StateEstimatorInput& in);
  void publish();

  StateEstimatorParams params_;
  int rows_ = 0;  // measurement rows per sample: 24, or 28 with the height rows
  Eigen::Matrix<double, kMaxRows, kStateSize> H_;  // constant (first rows_ rows used)
  bool initialized_ = false;
  double t_last_ = 0.0;
  Eigen::Matrix3d R_last_ = Eigen::Matrix3d::Identity();  // attitude of the last sample
  Eigen::Vector3d f_last_B_ = Eigen::Vector3d::Zero();    // accelerometer of the last sample
  std::array<double, kNumLegs> trust_{};
  StateVector x_;
  StateMatrix P_;
  StateEstimatorOutput out_;
  // Scratch (fixed size: no allocation).
  Eigen::Matrix<double, kMaxRows, 1> y_, innovation_, r_diag_;
  Eigen::Matrix<double, kStateSize, kMaxRows> PHt_, K_;
  Eigen::Matrix<double, kMaxRows, kMaxRows> S_;
  StateMatrix IKH_;
};

}  // namespace footfall::estimator

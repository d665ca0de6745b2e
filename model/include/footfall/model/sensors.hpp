// The robot's sensors, sampled once per control tick: joint encoders (quantized, velocity by
// differencing), measured joint torque, IMU (orientation, body-frame gyro with bias, body-frame
// accelerometer with bias), and the trunk's position and velocity. Eigen only; it sees the
// plant through TrueSample.
//
// The trunk position and linear velocity (p_WB, v_WB of MeasuredSample) are ground truth plus
// white noise: a stand-in for a state estimator, kept for comparison runs. The robot's own
// estimate comes from the IMU and leg kinematics (estimator/state_estimator.hpp); the
// accelerometer is what that filter's prediction needs.
//
// Accelerometer: at the trunk origin (no lever arm), body axes, specific force
//   f_B = R_WB^T (a_WB - g_W) + bias + white noise,   g_W = (0, 0, -gravity),
// with a_WB the true acceleration of the trunk origin in World at the sample (TrueSample).
//
// Determinism: every random draw comes from one std::mt19937_64 seeded with
// SensorParams::seed; normal deviates come from our own Box-Muller transform (not
// std::normal_distribution, whose output differs between standard libraries). Two Sensors with
// equal params produce bit-identical outputs for equal inputs; reset() restarts the stream.
// Draw order: at construction/reset, the gyro bias (x, y, z). Then per sample(): joint torque
// noise (12, joint order), orientation noise (3), gyro white noise (3), position noise (3),
// velocity noise (3). Every draw is made even when its standard deviation is zero, so changing
// one noise level never changes the noise of another channel. The accelerometer draws from a
// second std::mt19937_64 (seeded with seed XOR 0x9e3779b97f4a7c15), so adding it changed no
// other channel's noise: its bias (x, y, z) at construction/reset, then its white noise (3)
// per sample().
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "footfall/model/legs.hpp"
#include "footfall/model/robot_description.hpp"

namespace footfall::model {

// One value per joint, leg-major: FR, FL, RR, RL, each (abad, hip, knee); see legs.hpp.
using SensorJointVector = Eigen::Matrix<double, kNumJoints, 1>;

// Per-joint gear ratios, leg-major (a literal type: SensorParams is a constant of the plant's
// parameter table, plant_parameters.hpp).
using JointGearRatios = std::array<double, kNumJoints>;

// Gear ratios per joint from MIT's public Cheetah-Software (Cheetah 3 model builder): ab/ad
// 7.667, hip 7.667, knee 8.846.
constexpr JointGearRatios cheetah3_gear_ratios() {
  JointGearRatios g{};
  for (std::size_t j = 0; j < g.size(); ++j) g[j] = j % kJointsPerLeg == 2 ? 8.846 : 7.667;
  return g;
}

struct SensorParams {
  double dt = 1e-3;  // sample period [s]; the paper samples at 1 kHz

  // Joint encoders sit on the motors: one joint count is 2 pi / (counts_per_motor_rev x gear
  // ratio) rad. 4096 (a 12-bit magnetic encoder) is an ASSUMPTION: the paper mentions encoder
  // quantization but gives no resolution (nor do MIT's public Cheetah 3 sources). With the
  // default gear ratios one count is 2 pi / (4096 x 7.667) = 2.0e-4 rad (ab/ad, hip) and
  // 2 pi / (4096 x 8.846) = 1.73e-4 rad (knee). A robot's URDF can state its own
  // (<footfall:encoder counts_per_motor_rev> in a <transmission>, robot_description.hpp; the
  // scenario applies it, robot_defaults.hpp); published figures: ODRI Solo 20000 (5000-line
  // optical encoder, quadrature; open_robot_actuator_hardware, actuator_module_v1/README.md),
  // Unitree A1 / B1 joint motor 16384 (14-bit; unitree_actuator_sdk, motor_msg_A1B1.h).
  int encoder_counts_per_motor_rev = 4096;
  JointGearRatios gear_ratio = cheetah3_gear_ratios();  // motor turns per joint turn [-]

  // Optional first-order low-pass on the differenced joint velocity, cutoff in Hz; 0 = off.
  double velocity_cutoff_hz = 0.0;

  // Noise levels (standard deviations; 0 = none). The defaults are assumed orders of magnitude,
  // not published Cheetah 3 figures.
  double tau_noise_std = 0.5;           // measured joint torque, white [N m]
  double orientation_noise_std = 1e-3;  // IMU attitude, small-angle, per body axis, white [rad]
  double gyro_noise_std = 1e-2;         // gyro white noise per axis, per sample [rad/s]
  double gyro_bias_std = 5e-3;          // gyro bias per axis, drawn once per run [rad/s]
  double position_noise_std = 5e-3;     // trunk position in World, white [m]
  double velocity_noise_std = 2e-2;     // trunk velocity in World, white [m/s]
  // Accelerometer (assumed orders of magnitude of a MEMS IMU sampled at 1 kHz, like the gyro's):
  double accel_noise_std = 5e-2;        // white noise per axis, per sample [m/s^2]
  double accel_bias_std = 2e-2;         // bias per axis, drawn once per run [m/s^2]
  double gravity = 9.81;                // [m/s^2], along -z of World (the plant's)

  std::uint64_t seed = 1;

  // Throws std::invalid_argument naming the parameter and its value, e.g.
  // "SensorParams.dt must be finite and > 0 (got -0.001)".
  void validate() const;
};

// What the sensors see of the plant at one sample (ground truth).
struct TrueSample {
  double t = 0;                                              // sample time [s]
  Eigen::Quaterniond quat_WB = Eigen::Quaterniond::Identity();  // trunk orientation, B in World
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();            // trunk origin in World [m]
  Eigen::Vector3d v_WB = Eigen::Vector3d::Zero();            // trunk origin velocity, World [m/s]
  Eigen::Vector3d w_WB = Eigen::Vector3d::Zero();         // trunk angular velocity, World [rad/s]
  // Acceleration of the trunk origin, World [m/s^2] (Plant::udot() at the sample, i.e. with
  // the torques held over the interval that ended here). Zero in the default TrueSample.
  Eigen::Vector3d a_WB = Eigen::Vector3d::Zero();
  SensorJointVector q = SensorJointVector::Zero();        // joint angles [rad]
  SensorJointVector qd = SensorJointVector::Zero();       // joint rates [rad/s] (unused by the
                                                          // encoders; kept for logging)
  SensorJointVector tau_cmd = SensorJointVector::Zero();  // commanded joint torques [N m]
};

// What the estimator gets at one sample.
struct MeasuredSample {
  double t = 0;  // sample time [s] (copied from the TrueSample)
  // Encoder angle: the true angle rounded to the nearest count (std::round: halves away from
  // zero), times the count size; exactly count x resolution()[j]. The encoder is ideal
  // otherwise: absolute, zero count at zero angle, no offset or missed counts.
  SensorJointVector q = SensorJointVector::Zero();  // [rad]
  // Backward difference of successive encoder angles / dt, then the optional low-pass. The first
  // sample after construction or reset() has no predecessor: qd = 0 and qd_valid = false. The
  // low-pass state starts at the first valid difference (no start-up transient).
  SensorJointVector qd = SensorJointVector::Zero();  // [rad/s]
  bool qd_valid = false;
  SensorJointVector tau = SensorJointVector::Zero();  // tau_cmd + noise [N m]
  // IMU attitude: R_WB * exp(dtheta), dtheta ~ N(0, orientation_noise_std^2 I3) in body axes.
  Eigen::Quaterniond quat_WB = Eigen::Quaterniond::Identity();
  // Gyro, body frame: R_WB^T w_WB + bias + white noise [rad/s].
  Eigen::Vector3d w_B = Eigen::Vector3d::Zero();
  // Accelerometer, body frame: R_WB^T (a_WB - g_W) + bias + white noise [m/s^2] (true R_WB).
  Eigen::Vector3d f_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();  // truth + noise [m] (state-estimator stand-in)
  Eigen::Vector3d v_WB = Eigen::Vector3d::Zero();  // truth + noise [m/s] (state-estimator stand-in)
};

// Encoders for joints outside the legs (RobotDescription::extra_joints, e.g. an arm): the
// same model as Sensors' (nearest count of 2 pi / (counts_per_motor_rev x gear ratio) rad,
// backward-differenced rate, the optional low-pass), no noise draws (the legs' random stream
// is untouched). The gear ratio per joint: its URDF transmission's, else the legs' abad ratio
// (SensorParams::gear_ratio[0]: an assumption for an arm without a transmission).
class JointEncoders {
 public:
  JointEncoders(const SensorParams& params, std::vector<double> gear_ratio);
  // q_true: the joints' true angles; fills q (counts x resolution), qd (0 and qd_valid false on
  // the first sample).
  void sample(const Eigen::VectorXd& q_true, Eigen::VectorXd& q, Eigen::VectorXd& qd,
              bool& qd_valid);
  const Eigen::VectorXd& resolution() const { return resolution_; }

 private:
  double dt_;
  double lowpass_alpha_ = 1.0;
  Eigen::VectorXd resolution_, q_previous_, qd_filtered_;
  bool has_previous_ = false, filter_started_ = false;
};

// The encoders of robot.extra_joints (their order), with the gear ratios described above.
JointEncoders extra_joint_encoders(const SensorParams& params, const RobotDescription& robot);

class Sensors {
 public:
  // Validates params (std::invalid_argument) and draws the gyro bias.
  explicit Sensors(const SensorParams& params = {});

  // Samples the sensors at truth.t. Successive calls must be one sample period apart (within
  // 1e-6 dt), else std::invalid_argument; so must truth be finite and quat_WB a unit quaternion
  // (within 1e-6).
  MeasuredSample sample(const TrueSample& truth);

  // Back to the state right after construction: the random stream restarts from the seed (the
  // same bias is drawn again), the encoder history and the filter are cleared.
  void reset();

  // The sensors' state as bytes (both random streams, the biases, the encoder history and the
  // velocity filter; byte_stream.hpp) and back: Sensors with equal params restored from it
  // continue bit for bit as the saved ones. restore_state throws std::invalid_argument naming
  // what is malformed and then leaves the sensors unchanged.
  std::vector<std::uint8_t> save_state() const;
  void restore_state(const std::uint8_t* data, std::size_t size);

  const SensorParams& params() const { return params_; }
  // Size of one encoder count at each joint [rad].
  const SensorJointVector& resolution() const { return resolution_; }
  // This run's gyro bias, body frame [rad/s] (for tests and logs; the estimator must not use it).
  const Eigen::Vector3d& gyro_bias() const { return gyro_bias_; }
  // This run's accelerometer bias, body frame [m/s^2] (tests and logs only).
  const Eigen::Vector3d& accel_bias() const { return accel_bias_; }

 private:
  static double standard_normal(std::mt19937_64& rng);
  double standard_normal() { return standard_normal(rng_); }

  SensorParams params_;
  SensorJointVector resolution_;
  double lowpass_alpha_ = 1.0;  // 1 - exp(-2 pi fc dt); 1 = filter off
  std::mt19937_64 rng_;
  Eigen::Vector3d gyro_bias_ = Eigen::Vector3d::Zero();
  std::mt19937_64 accel_rng_;
  Eigen::Vector3d accel_bias_ = Eigen::Vector3d::Zero();
  bool has_previous_ = false;
  bool filter_started_ = false;
  double t_previous_ = 0;
  SensorJointVector q_previous_ = SensorJointVector::Zero();
  SensorJointVector qd_filtered_ = SensorJointVector::Zero();
};


// ---------------------------------------------------------------------------------------------
// Fault injection between the sensors and the estimator.
//
// A SensorFaultInjector corrupts a MeasuredSample AFTER Sensors::sample(), so the sensors'
// own state (noise stream, encoder history, velocity filter) never sees a fault: a run with
// faults draws exactly the same sensor noise as the run without, and every sample outside a
// burst is bit-identical to the fault-free one.
//   dropout    the affected sensor groups deliver nothing for N samples: every value of
//              theirs reads NaN (the "no data" value); encoders also clear qd_valid.
//   NaN burst  corrupted values for N samples: in each affected group a random non-empty
//              subset of the values reads NaN, +inf or -inf (drawn per sample).
// Schedule: the explicit `events` plus, when burst_rate_hz > 0, a random one drawn at
// construction from its own std::mt19937_64 seeded with `seed`: at each sample of
// [t_begin_s, t_end_s) not inside a random burst, a burst starts with probability
// burst_rate_hz * dt; its length is uniform in [burst_min_samples, burst_max_samples], its
// kind is a dropout with probability dropout_fraction (else a NaN burst), and its groups are a
// uniformly drawn non-empty subset of random_groups. The corrupted values of NaN bursts come
// from a second engine (seed-derived) drawn only on corrupted samples. So the schedule and the
// corruption are deterministic functions of (params, dt, number of samples) and of the call
// sequence apply(0), apply(1), ... -- the master loop's.
enum SensorGroup : unsigned {
  kSensorEncoders = 1u << 0,  // joint angles q (and the differenced velocities qd)
  kSensorTorque = 1u << 1,    // measured joint torques
  kSensorImu = 1u << 2,       // attitude R_WB, gyro w_B and accelerometer f_B
  kSensorTrunk = 1u << 3,     // trunk position p_WB and velocity v_WB
  kSensorAll = 0xFu,
};

enum class SensorFaultKind : int { kDropout = 0, kNanBurst = 1 };

struct SensorFaultEvent {
  double t_start_s = 0.0;    // first affected sample (rounded to the sample grid) [s], >= 0
  int samples = 1;           // N, >= 1
  SensorFaultKind kind = SensorFaultKind::kDropout;
  unsigned groups = kSensorAll;  // non-empty subset of kSensorAll
};

struct SensorFaultParams {
  std::vector<SensorFaultEvent> events;  // explicit schedule
  double burst_rate_hz = 0.0;            // random bursts per second; 0 = none, [0, 1000]
  int burst_min_samples = 1;             // [1, burst_max_samples]
  int burst_max_samples = 20;            // [burst_min_samples, 1e6]
  double dropout_fraction = 0.5;         // [0, 1]
  unsigned random_groups = kSensorAll;   // non-empty subset of kSensorAll
  double t_begin_s = 0.0;                // random bursts start in [t_begin_s, t_end_s)
  double t_end_s = std::numeric_limits<double>::infinity();
  std::uint64_t seed = 1;

  bool any() const { return !events.empty() || burst_rate_hz > 0; }
  // Throws std::invalid_argument naming the field, e.g.
  // "SensorFaultParams.events[2].samples must be >= 1 (got 0)".
  void validate() const;
};

// One scheduled burst: samples [begin, end) (sample index k = time / dt).
struct SensorFaultBurst {
  long begin = 0, end = 0;
  SensorFaultKind kind = SensorFaultKind::kDropout;
  unsigned groups = kSensorAll;
};

class SensorFaultInjector {
 public:
  // Validates params; builds the schedule over samples [0, num_samples).
  SensorFaultInjector(const SensorFaultParams& params, double dt, long num_samples);

  // Corrupts `m`, the sample with index k, if a burst covers k; returns whether it did.
  bool apply(long k, MeasuredSample& m);
  // Whether a burst covers sample k (no side effects).
  bool covers(long k) const;

  const std::vector<SensorFaultBurst>& schedule() const { return bursts_; }  // by begin
  long scheduled_samples() const { return scheduled_samples_; }  // distinct samples covered
  long corrupted_samples() const { return corrupted_; }          // apply() calls that corrupted

 private:
  double draw_uniform();
  std::vector<SensorFaultBurst> bursts_;
  long scheduled_samples_ = 0;
  long corrupted_ = 0;
  std::mt19937_64 pattern_rng_;
};

}  // namespace footfall::model

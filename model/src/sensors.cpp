#include "footfall/model/sensors.hpp"

#include "footfall/model/byte_stream.hpp"

#include <cmath>
#include <locale>
#include <numbers>
#include <utility>
#include <sstream>
#include <stdexcept>
#include <string>

namespace footfall::model {
namespace {

[[noreturn]] void bad_param(const std::string& name, const std::string& rule, double value) {
  std::ostringstream os;
  os << "SensorParams." << name << " must be " << rule << " (got " << value << ")";
  throw std::invalid_argument(os.str());
}

void require_positive(const std::string& name, double v) {
  if (!std::isfinite(v) || !(v > 0)) bad_param(name, "finite and > 0", v);
}

void require_non_negative(const std::string& name, double v) {
  if (!std::isfinite(v) || !(v >= 0)) bad_param(name, "finite and >= 0", v);
}

std::string joint_label(int j) {
  return std::string(kLegNames[static_cast<std::size_t>(j / kJointsPerLeg)]) + " " +
         std::string(kJointRoles[static_cast<std::size_t>(j % kJointsPerLeg)]);
}

template <typename Derived>
void require_finite(const char* field, const Eigen::MatrixBase<Derived>& v) {
  if (!v.allFinite()) {
    std::ostringstream os;
    os << "Sensors::sample: TrueSample." << field << " is not finite: " << v.transpose();
    throw std::invalid_argument(os.str());
  }
}

// exp map of a rotation vector (body axes) as a unit quaternion.
Eigen::Quaterniond quat_exp(const Eigen::Vector3d& rv) {
  const double angle = rv.norm();
  if (angle == 0.0) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, rv / angle));
}

}  // namespace

void SensorParams::validate() const {
  require_positive("dt", dt);
  if (encoder_counts_per_motor_rev <= 0)
    bad_param("encoder_counts_per_motor_rev", "> 0", encoder_counts_per_motor_rev);
  for (int j = 0; j < kNumJoints; ++j)
    require_positive("gear_ratio[" + std::to_string(j) + "] (" + joint_label(j) + ")",
                     gear_ratio[j]);
  require_non_negative("velocity_cutoff_hz", velocity_cutoff_hz);
  require_non_negative("tau_noise_std", tau_noise_std);
  require_non_negative("orientation_noise_std", orientation_noise_std);
  require_non_negative("gyro_noise_std", gyro_noise_std);
  require_non_negative("gyro_bias_std", gyro_bias_std);
  require_non_negative("position_noise_std", position_noise_std);
  require_non_negative("velocity_noise_std", velocity_noise_std);
  require_non_negative("accel_noise_std", accel_noise_std);
  require_non_negative("accel_bias_std", accel_bias_std);
  require_positive("gravity", gravity);
}

Sensors::Sensors(const SensorParams& params) : params_(params) {
  params_.validate();
  const double counts = static_cast<double>(params_.encoder_counts_per_motor_rev);
  for (int j = 0; j < kNumJoints; ++j)
    resolution_[j] = 2.0 * std::numbers::pi / (counts * params_.gear_ratio[j]);
  if (params_.velocity_cutoff_hz > 0)
    lowpass_alpha_ = -std::expm1(-2.0 * std::numbers::pi * params_.velocity_cutoff_hz * params_.dt);
  reset();
}

void Sensors::reset() {
  rng_.seed(params_.seed);
  for (int i = 0; i < 3; ++i) gyro_bias_[i] = params_.gyro_bias_std * standard_normal();
  accel_rng_.seed(params_.seed ^ 0x9e3779b97f4a7c15ULL);
  for (int i = 0; i < 3; ++i) accel_bias_[i] = params_.accel_bias_std * standard_normal(accel_rng_);
  has_previous_ = false;
  filter_started_ = false;
  t_previous_ = 0;
  q_previous_.setZero();
  qd_filtered_.setZero();
}

namespace {

// A random engine's state in its standard text form (operator<<, classic locale): exact.
std::string engine_text(const std::mt19937_64& rng) {
  std::ostringstream os;
  os.imbue(std::locale::classic());
  os << rng;
  return os.str();
}

std::mt19937_64 engine_from_text(const std::string& text) {
  std::istringstream is(text);
  is.imbue(std::locale::classic());
  std::mt19937_64 rng;
  is >> rng;
  if (is.fail()) throw std::invalid_argument("sensor state: a random stream is malformed");
  return rng;
}

// Every Sensors state has the same size; 64 kB bounds a stream's text (about 6.6 kB).
constexpr std::size_t kMaxEngineText = 1 << 16;
constexpr std::uint64_t kSensorStateMagic = 0x53544154534e4553ull;  // "SENSTATS"

}  // namespace

std::vector<std::uint8_t> Sensors::save_state() const {
  ByteWriter w;
  w.put(kSensorStateMagic);
  w.put_string(engine_text(rng_));
  w.put_string(engine_text(accel_rng_));
  w.put_doubles(gyro_bias_.data(), 3);
  w.put_doubles(accel_bias_.data(), 3);
  w.put<std::uint8_t>(has_previous_ ? 1 : 0);
  w.put<std::uint8_t>(filter_started_ ? 1 : 0);
  w.put(t_previous_);
  w.put_doubles(q_previous_.data(), kNumJoints);
  w.put_doubles(qd_filtered_.data(), kNumJoints);
  return std::move(w.out);
}

void Sensors::restore_state(const std::uint8_t* data, std::size_t size) {
  if (data == nullptr && size > 0) throw std::invalid_argument("sensor state: no data");
  ByteReader r{data, size, "sensor state"};
  if (r.get<std::uint64_t>() != kSensorStateMagic)
    throw std::invalid_argument("sensor state: not a footfall sensor state");
  std::mt19937_64 rng = engine_from_text(r.get_string(kMaxEngineText));
  std::mt19937_64 accel_rng = engine_from_text(r.get_string(kMaxEngineText));
  const std::vector<double> gyro_bias = r.get_doubles(3), accel_bias = r.get_doubles(3);
  const auto has_previous = r.get<std::uint8_t>(), filter_started = r.get<std::uint8_t>();
  if (has_previous > 1 || filter_started > 1)
    throw std::invalid_argument("sensor state: a flag is not 0 or 1");
  const double t_previous = r.get<double>();
  const std::vector<double> q_previous = r.get_doubles(kNumJoints);
  const std::vector<double> qd_filtered = r.get_doubles(kNumJoints);
  r.expect_end();
  // Parsed whole: now the no-throw assignments.
  rng_ = rng;
  accel_rng_ = accel_rng;
  gyro_bias_ = Eigen::Vector3d(gyro_bias.data());
  accel_bias_ = Eigen::Vector3d(accel_bias.data());
  has_previous_ = has_previous == 1;
  filter_started_ = filter_started == 1;
  t_previous_ = t_previous;
  q_previous_ = Eigen::Map<const SensorJointVector>(q_previous.data());
  qd_filtered_ = Eigen::Map<const SensorJointVector>(qd_filtered.data());
}

// Box-Muller from two 53-bit uniforms: u1 in (0, 1] (so log(u1) is finite), u2 in [0, 1).
// One deviate per call, no cached second value: the stream position depends only on the call
// count.
double Sensors::standard_normal(std::mt19937_64& rng) {
  constexpr double kTwoPowMinus53 = 1.0 / 9007199254740992.0;
  const double u1 = static_cast<double>((rng() >> 11) + 1) * kTwoPowMinus53;
  const double u2 = static_cast<double>(rng() >> 11) * kTwoPowMinus53;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

MeasuredSample Sensors::sample(const TrueSample& truth) {
  if (!std::isfinite(truth.t)) {
    throw std::invalid_argument("Sensors::sample: TrueSample.t is not finite");
  }
  require_finite("quat_WB", truth.quat_WB.coeffs());
  require_finite("p_WB", truth.p_WB);
  require_finite("v_WB", truth.v_WB);
  require_finite("w_WB", truth.w_WB);
  require_finite("a_WB", truth.a_WB);
  require_finite("q", truth.q);
  require_finite("tau_cmd", truth.tau_cmd);
  if (std::abs(truth.quat_WB.norm() - 1.0) > 1e-6) {
    std::ostringstream os;
    os << "Sensors::sample: TrueSample.quat_WB must be a unit quaternion (norm " << truth.quat_WB.norm()
       << ")";
    throw std::invalid_argument(os.str());
  }
  if (has_previous_ && std::abs((truth.t - t_previous_) - params_.dt) > 1e-6 * params_.dt) {
    std::ostringstream os;
    os.precision(17);
    os << "Sensors::sample: samples must be dt = " << params_.dt
       << " s apart (previous t = " << t_previous_ << " s, this t = " << truth.t << " s)";
    throw std::invalid_argument(os.str());
  }

  MeasuredSample m;
  m.t = truth.t;

  // Encoders: nearest count.
  for (int j = 0; j < kNumJoints; ++j)
    m.q[j] = std::round(truth.q[j] / resolution_[j]) * resolution_[j];

  // Differenced velocity, optional low-pass y += alpha (x - y): the exact discretization of
  // tau dy/dt = x - y with x held over the interval (t_{k-1}, t_k] the difference covers.
  if (has_previous_) {
    const SensorJointVector raw = (m.q - q_previous_) / params_.dt;
    if (!filter_started_) {
      qd_filtered_ = raw;
      filter_started_ = true;
    } else {
      qd_filtered_ += lowpass_alpha_ * (raw - qd_filtered_);
    }
    m.qd = qd_filtered_;
    m.qd_valid = true;
  }
  q_previous_ = m.q;
  t_previous_ = truth.t;
  has_previous_ = true;

  // Fixed draw order (see the header).
  for (int j = 0; j < kNumJoints; ++j)
    m.tau[j] = truth.tau_cmd[j] + params_.tau_noise_std * standard_normal();

  Eigen::Vector3d dtheta;
  for (int i = 0; i < 3; ++i) dtheta[i] = params_.orientation_noise_std * standard_normal();
  m.quat_WB = (truth.quat_WB * quat_exp(dtheta)).normalized();

  const Eigen::Vector3d w_B_true = truth.quat_WB.conjugate() * truth.w_WB;
  for (int i = 0; i < 3; ++i)
    m.w_B[i] = w_B_true[i] + gyro_bias_[i] + params_.gyro_noise_std * standard_normal();

  for (int i = 0; i < 3; ++i)
    m.p_WB[i] = truth.p_WB[i] + params_.position_noise_std * standard_normal();
  for (int i = 0; i < 3; ++i)
    m.v_WB[i] = truth.v_WB[i] + params_.velocity_noise_std * standard_normal();

  // Accelerometer (its own stream; see the header).
  const Eigen::Vector3d f_B_true =
      truth.quat_WB.conjugate() * (truth.a_WB + Eigen::Vector3d(0.0, 0.0, params_.gravity));
  for (int i = 0; i < 3; ++i)
    m.f_B[i] = f_B_true[i] + accel_bias_[i] + params_.accel_noise_std * standard_normal(accel_rng_);
  return m;
}

JointEncoders::JointEncoders(const SensorParams& params, std::vector<double> gear_ratio)
    : dt_(params.dt) {
  params.validate();
  resolution_.resize(static_cast<Eigen::Index>(gear_ratio.size()));
  for (std::size_t j = 0; j < gear_ratio.size(); ++j) {
    if (!(gear_ratio[j] > 0))
      bad_param("extra joint gear_ratio[" + std::to_string(j) + "]", "> 0", gear_ratio[j]);
    resolution_[static_cast<Eigen::Index>(j)] =
        2.0 * std::numbers::pi /
        (static_cast<double>(params.encoder_counts_per_motor_rev) * gear_ratio[j]);
  }
  if (params.velocity_cutoff_hz > 0)
    lowpass_alpha_ = -std::expm1(-2.0 * std::numbers::pi * params.velocity_cutoff_hz * params.dt);
  q_previous_ = qd_filtered_ = Eigen::VectorXd::Zero(resolution_.size());
}

void JointEncoders::sample(const Eigen::VectorXd& q_true, Eigen::VectorXd& q, Eigen::VectorXd& qd,
                           bool& qd_valid) {
  if (q_true.size() != resolution_.size())
    throw std::invalid_argument("JointEncoders::sample: expected " +
                                std::to_string(resolution_.size()) + " angles");
  q = (q_true.cwiseQuotient(resolution_)).array().round().matrix().cwiseProduct(resolution_);
  qd = Eigen::VectorXd::Zero(q.size());
  qd_valid = has_previous_;
  if (has_previous_) {
    const Eigen::VectorXd raw = (q - q_previous_) / dt_;
    qd_filtered_ = filter_started_
                       ? Eigen::VectorXd(qd_filtered_ + lowpass_alpha_ * (raw - qd_filtered_))
                       : raw;
    filter_started_ = true;
    qd = qd_filtered_;
  }
  q_previous_ = q;
  has_previous_ = true;
}

JointEncoders extra_joint_encoders(const SensorParams& params, const RobotDescription& robot) {
  std::vector<double> gear;
  gear.reserve(robot.extra_joints.size());
  for (const ExtraJointDesc& e : robot.extra_joints) {
    const BodyDesc& b = robot.bodies[static_cast<std::size_t>(e.body)];
    gear.push_back(b.transmission ? b.transmission->gear_ratio : params.gear_ratio[0]);
  }
  return JointEncoders(params, std::move(gear));
}

}  // namespace footfall::model

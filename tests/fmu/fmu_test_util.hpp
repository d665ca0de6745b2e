// Shared helpers of the FMU tests: a deterministic synthetic sensor sequence (a trotting-like
// schedule with moving joints, trunk motion and torques, so that forces, probabilities and
// FSM transitions all change), log capture, and bitwise output comparison.
#pragma once

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include "footfall/fmu/fmu_estimator.hpp"
#include "footfall/fmu/importer.hpp"
#include "footfall/fmu/sensor_estimator.hpp"
#include "footfall/fmu/slot.hpp"
#include "footfall/model/robot_description.hpp"

namespace footfall::fmu::test {

// A minimal FMI 3 co-simulation modelDescription: time (vr 0) and the given variables.
inline ModelDescription fmi3_description(const std::string& variables) {
  return parse_model_description(
      "<fmiModelDescription fmiVersion=\"3.0\" modelName=\"m\" instantiationToken=\"t\">"
      "<CoSimulation modelIdentifier=\"m\"/><ModelVariables>"
      "<Float64 name=\"time\" valueReference=\"0\" causality=\"independent\"/>" +
      variables + "</ModelVariables></fmiModelDescription>");
}

// The FmuError message of connect_slot(md, spec, parameters) (empty: connected).
inline std::string slot_refusal(const ModelDescription& md, const SlotSpec& spec,
                                const std::vector<SlotParameter>& parameters = {}) {
  try {
    connect_slot(md, spec, parameters);
  } catch (const FmuError& e) {
    return e.what();
  }
  return "";
}

// A numeric slot parameter `name` = v.
inline SlotParameter number(const std::string& name, double v) {
  SlotParameter p;
  p.name = name;
  p.number = v;
  return p;
}

inline const char* fmu_path(int version) {
  return version == 2 ? FOOTFALL_FMU2_PATH : FOOTFALL_FMU3_PATH;
}

// Sample k of the synthetic run (t = k dt). Gait period 0.4 s, diagonal pairs, half stance.
inline SensorSample synthetic_sample(int k, double dt = 1e-3, double seed = 0.0) {
  const double t = k * dt;
  SensorSample s;
  const double yaw = 0.1 * std::sin(1.3 * t + seed);
  const double roll = 0.05 * std::sin(2.1 * t);
  const Eigen::Quaterniond R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
  s.quat_WB = Eigen::Vector4d(R.w(), R.x(), R.y(), R.z());
  s.w_B = Eigen::Vector3d(0.1 * std::cos(2.1 * t), 0.02 * std::sin(t), 0.13 * std::cos(1.3 * t));
  s.p_WB = Eigen::Vector3d(0.3 * t, 0.01 * std::sin(t), 0.45 + 0.01 * std::sin(15.7 * t));
  s.v_WB = Eigen::Vector3d(0.3, 0.01 * std::cos(t), 0.157 * std::cos(15.7 * t));
  const double period = 0.4;
  for (int leg = 0; leg < 4; ++leg) {
    const double offset = (leg == 0 || leg == 3) ? 0.0 : 0.5;
    double ph = std::fmod(t / period + offset, 1.0);
    const bool stance = ph < 0.5;
    s.s_phi[leg] = stance;
    s.phi[leg] = stance ? ph / 0.5 : (ph - 0.5) / 0.5;
    const double swing_lift = stance ? 0.0 : std::sin(M_PI * s.phi[leg]);
    const double w = 2.0 * M_PI / period;
    s.q_joint(3 * leg + 0) = 0.05 * std::sin(w * t + leg);
    s.q_joint(3 * leg + 1) = -0.8 - 0.3 * swing_lift;
    s.q_joint(3 * leg + 2) = 1.6 + 0.6 * swing_lift;
    s.qd_joint(3 * leg + 0) = 0.05 * w * std::cos(w * t + leg);
    s.qd_joint(3 * leg + 1) = stance ? 0.0 : -0.3 * M_PI / (0.5 * period) * std::cos(M_PI * s.phi[leg]);
    s.qd_joint(3 * leg + 2) = stance ? 0.0 : 0.6 * M_PI / (0.5 * period) * std::cos(M_PI * s.phi[leg]);
    // Stance legs push (about body weight / 2 on two legs), swing legs nearly free.
    const double load = stance ? 1.0 : 0.05;
    s.tau_joint(3 * leg + 0) = load * 2.0 * std::sin(3.0 * t + leg);
    s.tau_joint(3 * leg + 1) = load * 25.0;
    s.tau_joint(3 * leg + 2) = load * -40.0;
  }
  return s;
}

inline model::RobotDescription cheetah() {
  return model::load_quadruped(model::embedded_cheetah3_urdf());
}

// Bitwise comparison of every field the FMU exports.
inline bool bits_equal(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

inline void expect_identical(const estimator::EstimatorOutput& a,
                             const estimator::EstimatorOutput& b, int k, const char* what) {
  ASSERT_EQ(a.status, b.status) << what << " tick " << k;
  ASSERT_EQ(a.transitions, b.transitions) << what << " tick " << k;
  ASSERT_EQ(a.tau_d.size(), b.tau_d.size());
  for (int i = 0; i < a.tau_d.size(); ++i)
    ASSERT_TRUE(bits_equal(a.tau_d(i), b.tau_d(i)))
        << what << " tick " << k << " tau_d[" << i << "] " << a.tau_d(i) << " vs " << b.tau_d(i);
  for (int leg = 0; leg < 4; ++leg) {
    const auto& x = a.legs[leg];
    const auto& y = b.legs[leg];
    for (int j = 0; j < 3; ++j)
      ASSERT_TRUE(bits_equal(x.f_hat_W(j), y.f_hat_W(j))) << what << " tick " << k << " leg " << leg;
    ASSERT_TRUE(bits_equal(x.p_contact, y.p_contact)) << what << " tick " << k << " leg " << leg;
    ASSERT_TRUE(bits_equal(x.p_phase, y.p_phase)) << what << " tick " << k;
    ASSERT_TRUE(bits_equal(x.p_height, y.p_height)) << what << " tick " << k;
    ASSERT_TRUE(bits_equal(x.p_force, y.p_force)) << what << " tick " << k;
    ASSERT_TRUE(bits_equal(x.sigma_min_J_m, y.sigma_min_J_m)) << what << " tick " << k;
    ASSERT_EQ(x.s_hat, y.s_hat) << what << " tick " << k << " leg " << leg;
    ASSERT_EQ(x.mode, y.mode) << what << " tick " << k << " leg " << leg;
    ASSERT_EQ(x.hold_foot, y.hold_foot) << what << " tick " << k;
    ASSERT_EQ(x.balance_available, y.balance_available) << what << " tick " << k;
    ASSERT_EQ(x.extend_to_ground, y.extend_to_ground) << what << " tick " << k;
    ASSERT_EQ(x.force_regularized, y.force_regularized) << what << " tick " << k;
    ASSERT_EQ(x.force_valid, y.force_valid) << what << " tick " << k << " leg " << leg;
  }
  ASSERT_EQ(a.resynced, b.resynced) << what << " tick " << k;
}

// Collects the FMU's log messages (thread-safe).
struct LogCapture {
  std::mutex m;
  std::vector<LogRecord> records;
  LogHandler handler() {
    return [this](const LogRecord& r) {
      std::lock_guard<std::mutex> lock(m);
      records.push_back(r);
    };
  }
  bool contains(const std::string& text, int status = -1) {
    std::lock_guard<std::mutex> lock(m);
    for (const auto& r : records) {
      if (r.message.find(text) != std::string::npos && (status < 0 || r.status == status)) return true;
    }
    return false;
  }
  std::string all() {
    std::lock_guard<std::mutex> lock(m);
    std::string s;
    for (const auto& r : records) {
      s.push_back('[');
      s.append(std::to_string(r.status));
      s.push_back(' ');
      s.append(r.category);
      s.append("] ");
      s.append(r.message);
      s.push_back('\n');
    }
    return s;
  }
  void clear() {
    std::lock_guard<std::mutex> lock(m);
    records.clear();
  }
};

}  // namespace footfall::fmu::test
